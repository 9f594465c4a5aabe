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
    std::cout << std::fixed << std::setprecision(3) << "threads " << threads << ", maps " << maps
              << "\n";
    double build_s = 0;
    for (const char* name :
         {"random-64-64-10", "random-64-64-20", "room-64-64-8", "room-64-64-16"}) {
      const fs::path file = maps / (std::string(name) + ".map");
      if (!fs::exists(file)) continue;
      const auto g = build(mrmp::loadMovingAiMap(file.string()), 1, &build_s);
      const auto r = mrmp::betweenness(*g.roadmap, {threads, 0, seed});
      std::cout << "exact   " << std::left << std::setw(16) << name << std::right
                << " r=1 vertices " << std::setw(7) << g.roadmap->numVertices() << "  " << r.seconds
                << " s (target < 1 s)";
      all_ok &= verdict(r.seconds < 1.0);
    }

    const mrmp::GridMap map = mrmp::loadMovingAiMap((maps / (city + ".map")).string());
    const auto g1 = build(map, 1, &build_s);
    const auto exact = mrmp::betweenness(*g1.roadmap, {threads, 0, seed});
    std::cout << "exact   " << std::left << std::setw(16) << city << std::right << " r=1 vertices "
              << std::setw(7) << g1.roadmap->numVertices() << "  " << exact.seconds
              << " s (target < 60 s)";
    all_ok &= verdict(exact.seconds < 60.0);

    const auto sampled1 = mrmp::betweenness(*g1.roadmap, {threads, samples, seed});
    const double rho1 = mrmp::spearmanCorrelation(sampled1.raw, exact.raw);
    std::cout << "sampled " << std::left << std::setw(16) << city << std::right << " r=1 pivots "
              << samples << "  " << sampled1.seconds << " s, Spearman vs exact r=1 " << rho1
              << "\n";

    const auto g4 = build(map, 4, &build_s);
    const auto sampled4 = mrmp::betweenness(*g4.roadmap, {threads, samples, seed});
    std::cout << "sampled " << std::left << std::setw(16) << city << std::right << " r=4 vertices "
              << g4.roadmap->numVertices() << " pivots " << samples << "  " << sampled4.seconds
              << " s (roadmap built in " << build_s << " s; target < 30 s)";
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
