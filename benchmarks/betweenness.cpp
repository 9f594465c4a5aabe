// Speed of betweenness centrality on the study's maps (issue 11's targets, 2 cores):
//   exact BC of each 64x64 map at r = 1                      < 1 s
//   exact BC of a 256x256 city map at r = 1 (~48,000 vertices) < 60 s
//   sampled BC (512 pivots) of the same map at r = 4 (~700,000 vertices) < 30 s, with a Spearman
//   rank correlation >= 0.9 to exact at r = 1 (r = 4 values at cell centres against r = 1)
// It also prints the Spearman correlation of sampled (512 pivots) against exact at r = 1 and the
// peak memory of the process.
//
// Usage: betweenness_bench [--maps DIR] [--city NAME] [--threads N] [--samples K] [--seed S]
// Defaults: ../shared/benchmarks/movingai/maps next to the repository ($MRMP_MOVINGAI_DIR/maps
// when set), Berlin_1_256, 2 threads, 512 pivots, seed 1. Exit code 1 if a target is missed.

#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "mrmp/analysis/betweenness.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

namespace fs = std::filesystem;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of the whole process (all threads) so far.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The BC of `rm` with its wall and CPU time (the CPU time tells what the wall time would be on
// idle cores when the machine is shared).
struct Timed {
  mrmp::BetweennessResult bc;
  double cpu = 0;
};

Timed timedBetweenness(const mrmp::Roadmap& rm, const mrmp::BetweennessParams& p) {
  const double c0 = cpuSeconds();
  Timed t{mrmp::betweenness(rm, p), 0.0};
  t.cpu = cpuSeconds() - c0;
  return t;
}

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

mrmp::HybridGridRoadmap build(const mrmp::GridMap& map, int r, double* secs) {
  const auto t0 = std::chrono::steady_clock::now();
  mrmp::HybridGridParams p;
  p.resolution = r;
  mrmp::HybridGridRoadmap g = mrmp::buildHybridGridRoadmap(map, p);
  *secs = seconds(t0);
  return g;
}

bool verdict(bool ok) {
  std::cout << (ok ? "  ok\n" : "  MISSED\n");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path maps = fs::path(MRMP_SOURCE_DIR).parent_path() / "shared" / "benchmarks" / "movingai";
  if (const char* env = std::getenv("MRMP_MOVINGAI_DIR"); env && *env) maps = env;
  maps /= "maps";
  std::string city = "Berlin_1_256";
  unsigned threads = 2;
  std::size_t samples = 512;
  std::uint64_t seed = 1;
  const char* help =
      "usage: betweenness_bench [--maps DIR] [--city NAME] [--threads N] [--samples K] "
      "[--seed S]\n";
  try {
    for (int i = 1; i < argc; i += 2) {
      const std::string k = argv[i];
      if (k == "-h" || k == "--help") {
        std::cout << help;
        return 0;
      }
      if (i + 1 >= argc) throw mrmp::InputError(k + " needs a value");
      const std::string v = argv[i + 1];
      if (k == "--maps") {
        maps = v;
      } else if (k == "--city") {
        city = v;
      } else if (k == "--threads") {
        threads = unsigned(std::stoul(v));
      } else if (k == "--samples") {
        samples = std::stoul(v);
      } else if (k == "--seed") {
        seed = std::stoull(v);
      } else {
        throw mrmp::InputError("unknown option " + k);
      }
    }
    if (threads < 1 || samples < 1) throw mrmp::InputError("--threads and --samples must be >= 1");
  } catch (const std::exception& e) {
    std::cerr << "betweenness_bench: " << e.what() << "\n" << help;
    return 2;
  }
  if (!fs::is_directory(maps)) {
    std::cerr << "betweenness_bench: maps folder " << maps << " not found (use --maps DIR)\n";
    return 2;
  }

  bool all_ok = true;
  try {
    std::string load;
    std::getline(std::ifstream("/proc/loadavg"), load);
    std::cout << std::fixed << std::setprecision(3) << "threads " << threads << ", maps " << maps
              << ", load average " << load << "\n"
              << "(cpu: CPU seconds of all threads; on idle cores the wall time is about cpu / "
              << threads << ")\n";
    auto line = [&](const char* what, const std::string& name, const std::string& detail,
                    const Timed& t) {
      std::cout << std::left << std::setw(8) << what << std::setw(16) << name << std::right << ' '
                << detail << "  wall " << t.bc.seconds << " s, cpu " << t.cpu << " s";
    };
    double build_s = 0;
    for (const char* name :
         {"random-64-64-10", "random-64-64-20", "room-64-64-8", "room-64-64-16"}) {
      const fs::path file = maps / (std::string(name) + ".map");
      if (!fs::exists(file)) continue;
      const auto g = build(mrmp::loadMovingAiMap(file.string()), 1, &build_s);
      const Timed r = timedBetweenness(*g.roadmap, {threads, 0, seed});
      line("exact", name, "r=1, " + std::to_string(g.roadmap->numVertices()) + " vertices", r);
      std::cout << " (target < 1 s)";
      all_ok &= verdict(r.bc.seconds < 1.0);
    }

    const mrmp::GridMap map = mrmp::loadMovingAiMap((maps / (city + ".map")).string());
    const auto g1 = build(map, 1, &build_s);
    const Timed exact_t = timedBetweenness(*g1.roadmap, {threads, 0, seed});
    const mrmp::BetweennessResult& exact = exact_t.bc;
    line("exact", city, "r=1, " + std::to_string(g1.roadmap->numVertices()) + " vertices", exact_t);
    std::cout << " (target < 60 s)";
    all_ok &= verdict(exact.seconds < 60.0);

    for (mrmp::SampleScaling scaling :
         {mrmp::SampleScaling::Linear, mrmp::SampleScaling::Uniform}) {
      mrmp::BetweennessParams p{threads, samples, seed};
      p.scaling = scaling;
      const Timed t = timedBetweenness(*g1.roadmap, p);
      line("sampled", city,
           std::string("r=1, ") + std::to_string(samples) + " pivots, " +
               (scaling == mrmp::SampleScaling::Linear ? "linear " : "uniform") + " scaling",
           t);
      std::cout << ", Spearman vs exact r=1 " << mrmp::spearmanCorrelation(t.bc.raw, exact.raw)
                << "\n";
    }

    const auto g4 = build(map, 4, &build_s);
    const Timed sampled4_t = timedBetweenness(*g4.roadmap, {threads, samples, seed});
    const mrmp::BetweennessResult& sampled4 = sampled4_t.bc;
    line("sampled", city,
         "r=4, " + std::to_string(g4.roadmap->numVertices()) + " vertices, " +
             std::to_string(samples) + " pivots",
         sampled4_t);
    std::cout << " (roadmap built in " << build_s << " s; target < 30 s)";
    all_ok &= verdict(sampled4.seconds < 30.0);

    // Cells whose centre is a vertex at both resolutions.
    std::vector<double> at4, at1;
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const mrmp::VertexId v1 = g1.cellVertex(x, y), v4 = g4.cellVertex(x, y);
        if (v1 == mrmp::kNoVertex || v4 == mrmp::kNoVertex) continue;
        at1.push_back(exact.raw[v1]);
        at4.push_back(sampled4.raw[v4]);
      }
    }
    const double rho4 = mrmp::spearmanCorrelation(at4, at1);
    std::cout << "Spearman sampled r=4 (cell centres, " << at1.size() << " cells) vs exact r=1 "
              << rho4 << " (target >= 0.9)";
    all_ok &= verdict(rho4 >= 0.9);
    std::cout << "peak memory " << std::setprecision(1) << peakMiB() << " MiB\n";
  } catch (const std::exception& e) {
    std::cerr << "betweenness_bench: " << e.what() << "\n";
    return 2;
  }
  return all_ok ? 0 : 1;
}
