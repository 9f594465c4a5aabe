// Speed against the founding study: every instance of the study's published results sample
// (paper-results-sample.csv), solved single-threaded by our CBS and CBSw/P, compared with the
// study's reported time and cost.
//
// Usage: study_sample [--reference DIR] [--movingai DIR] [--time-limit S] [--filter TEXT]
//                     [--csv OUT.csv] [--params KEY=VALUE,...] [--repeat N]
// Defaults: ../shared/reference and ../shared/benchmarks/movingai next to the repository,
// 60 s. `--filter` keeps rows whose "map,resolution,algorithm" contains TEXT, the algorithm
// named as in the registry (e.g. "room-32-32-4,2," or ",4,cbswp"). Prints the median time ratio
// (study / ours) per algorithm and overall, the worst instance, instances not solved within the
// limit, any cost mismatch (CBS must equal the study's optimum; CBSw/P must not be below it), and
// the peak memory of the process, and how many solved instances took longer than the study did.
// `--params` passes solver parameters to every solver (e.g. "low_level=sipp").
//
// Times: each instance's wall time (SolveStats::runtime_s) and the solving thread's CPU time
// over the same solve; on a shared machine a solve of a few milliseconds can lose more than
// its own length to other processes, so instances slower than the study are counted by both.
// `--repeat N` (default 1) solves each instance N times and keeps the least wall time and the
// least CPU time (the searches are deterministic: every run finds the same solution).

#include <sys/resource.h>

#include <ctime>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>

#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"
#include "option_number.hpp"

namespace fs = std::filesystem;

namespace {

struct Row {
  std::string map, algorithm;
  int r = 0, scenario = 0, agents = 0;
  double time = 0, cost = 0;
};

// The study's rows, read by the report's loader (algorithms as registry names: cbs, cbswp).
std::vector<Row> readRows(const fs::path& file) {
  const mrmp::ReportData data = mrmp::loadReportData(file.string());
  std::vector<Row> rows;
  for (const mrmp::ReportRecord& r : data.records) {
    rows.push_back({r.map, r.solver, r.resolution, std::stoi(r.unit), r.agents, r.time_s,
                    r.cost.value_or(0.0)});
  }
  return rows;
}

// CPU time of the calling thread, in seconds.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path repo = fs::path(MRMP_SOURCE_DIR);
  fs::path reference = repo.parent_path() / "shared" / "reference";
  fs::path movingai = repo.parent_path() / "shared" / "benchmarks" / "movingai";
  double limit = 60;
  int repeat = 1;
  std::string filter, csv;
  mrmp::ParamList params;
  const char* help =
      "usage: study_sample [--reference DIR] [--movingai DIR] [--time-limit S] [--filter TEXT] "
      "[--csv OUT.csv] [--params KEY=VALUE,...] [--repeat N]\n";
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      std::cout << help;
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "study_sample: " << k << " needs a value\n" << help;
      return 2;
    }
    const std::string v = argv[i + 1];
    if (k == "--reference")
      reference = v;
    else if (k == "--movingai")
      movingai = v;
    else if (k == "--time-limit" || k == "--repeat") {
      try {
        if (k == "--time-limit") {
          limit = mrmp::bench::optionNumber(k, v, 1e-3, 1e7, false);
        } else {
          repeat = int(mrmp::bench::optionNumber(k, v, 1, 1000, true));
        }
      } catch (const mrmp::InputError& e) {
        std::cerr << "study_sample: " << e.what() << "\n";
        return 2;
      }
    } else if (k == "--filter")
      filter = v;
    else if (k == "--csv")
      csv = v;
    else if (k == "--params") {
      std::size_t from = 0;
      while (from <= v.size()) {
        const std::size_t comma = std::min(v.find(',', from), v.size());
        const std::string item = v.substr(from, comma - from);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0) {
          std::cerr << "study_sample: --params: expected KEY=VALUE, got '" << item << "'\n";
          return 2;
        }
        params.emplace_back(item.substr(0, eq), item.substr(eq + 1));
        from = comma + 1;
      }
    } else {
      std::cerr << "study_sample: unknown option " << k << "\n" << help;
      return 2;
    }
  }
  try {
    const auto rows = readRows(reference / "paper-results-sample.csv");
    std::map<std::tuple<std::string, int, int, int>, double> optimum;
    for (const Row& r : rows) {
      if (r.algorithm == "cbs") optimum[{r.map, r.r, r.scenario, r.agents}] = r.cost;
    }
    std::ofstream out;
    if (!csv.empty()) {
      out.open(csv);
      out << "map_name,resolution,scenario,algorithm,agents,study_time,study_cost,status,time,"
             "cost,ratio,hl_expanded,cpu_time,ll_expanded\n";
    }
    std::map<std::pair<std::string, int>, std::shared_ptr<const mrmp::ProblemSetting>> settings;
    std::map<std::string, std::vector<double>> ratios;
    std::vector<double> all;
    std::vector<std::string> unsolved, mismatched;
    double worst_time = 0;
    std::string worst;
    int runs = 0, slower = 0, slower_cpu = 0;
    for (const Row& row : rows) {
      const std::string key = row.map + "," + std::to_string(row.r) + "," + row.algorithm;
      if (!filter.empty() && key.find(filter) == std::string::npos) continue;
      auto& setting = settings[{row.map, row.r}];
      if (!setting) {
        mrmp::GridSettings s;
        s.resolution = row.r;
        setting = mrmp::buildGridSetting(
            mrmp::loadMovingAiMap((movingai / "maps" / (row.map + ".map")).string()), s);
      }
      const auto scen = mrmp::loadMovingAiScenario(
          (movingai / "scen-random" /
           (row.map + "-random-" + std::to_string(row.scenario) + ".scen"))
              .string());
      const mrmp::Problem p = mrmp::buildGridProblem(setting, scen, row.agents);
      auto solver = mrmp::makeSolver(row.algorithm, params);
      mrmp::SolveResult res;
      double cpu = 0;
      for (int k = 0; k < repeat; ++k) {
        const mrmp::Termination term = mrmp::Termination::after(limit);
        const double cpu0 = threadCpuSeconds();
        mrmp::SolveResult again = solver->solve({p.instance, *p.conflicts, term, nullptr});
        const double used = threadCpuSeconds() - cpu0;
        if (k == 0 || used < cpu) cpu = used;
        if (k > 0) again.stats.runtime_s = std::min(again.stats.runtime_s, res.stats.runtime_s);
        res = std::move(again);
        if (!res.solved()) break;  // a limit reached once is not retried
      }
      ++runs;
      const std::string name = key + ", scenario " + std::to_string(row.scenario) + ", " +
                               std::to_string(row.agents) + " agents (study " +
                               std::to_string(row.time) + " s)";
      double cost = 0, ratio = 0;
      if (!res.solved()) {
        unsolved.push_back(name + ": " + mrmp::toString(res.status));
      } else {
        const auto v = mrmp::validateSolution(p.instance, res.solution, *p.geometry);
        if (!v.valid) mismatched.push_back(name + ": INVALID " + v.violation);
        cost = double(mrmp::sumOfCosts(res.solution)) / row.r;
        const auto opt = optimum.find({row.map, row.r, row.scenario, row.agents});
        if (row.algorithm == "cbs" && cost != row.cost) {
          mismatched.push_back(name + ": cost " + std::to_string(cost) + " vs " +
                               std::to_string(row.cost));
        }
        if (opt != optimum.end() && cost < opt->second) {
          mismatched.push_back(name + ": cost below the optimum");
        }
        ratio = row.time / std::max(res.stats.runtime_s, 1e-6);
        if (res.stats.runtime_s > row.time) ++slower;
        if (cpu > row.time) ++slower_cpu;
        ratios[row.algorithm].push_back(ratio);
        all.push_back(ratio);
      }
      if (res.stats.runtime_s > worst_time) {
        worst_time = res.stats.runtime_s;
        worst = name;
      }
      if (out) {
        out << row.map << "," << row.r << "," << row.scenario << "," << row.algorithm << ","
            << row.agents << "," << row.time << "," << row.cost << "," << mrmp::toString(res.status)
            << "," << res.stats.runtime_s << "," << cost << "," << ratio << ","
            << res.stats.hl_expanded << "," << cpu << "," << res.stats.ll_expanded << "\n";
      }
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::cout << std::fixed << std::setprecision(1) << runs << " instances, time limit " << limit
              << " s" << (repeat > 1 ? ", best of " + std::to_string(repeat) + " runs each" : "")
              << "\n";
    for (const auto& [alg, v] : ratios) {
      std::cout << "  " << alg << ": " << v.size() << " solved, median speed-up over the study "
                << median(v) << "x\n";
    }
    std::cout << "  all: median speed-up " << median(all) << "x\n"
              << "  slowest instance: " << std::setprecision(3) << worst_time << " s, " << worst
              << "\n"
              << "  solved but slower than the study: " << slower << " (by CPU time: " << slower_cpu
              << ")\n"
              << "  not solved within the limit: " << unsolved.size() << "\n";
    for (const auto& u : unsolved) std::cout << "    " << u << "\n";
    std::cout << "  cost mismatches or invalid plans: " << mismatched.size() << "\n";
    for (const auto& m : mismatched) std::cout << "    " << m << "\n";
    std::cout << "  peak memory: " << std::setprecision(1) << usage.ru_maxrss / 1024.0 << " MiB\n";
    return mismatched.empty() ? 0 : 1;
  } catch (const mrmp::InputError& e) {
    std::cerr << "study_sample: " << e.what() << "\n";
    return 2;
  }
}
