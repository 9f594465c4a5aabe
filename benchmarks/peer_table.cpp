// The peer-comparison table (issue 13): on MovingAI maps, for each scenario, the first k agents
// for k = 4, 8, ..., 100, then 120, 140, ..., 300, then 350, 400, ..., stopping at the first k
// that is not solved within the time limit (or whose solution the independent validator
// rejects); a cell is the median over the scenarios of the largest k solved. One row per solver
// configuration, one column per map, next to the public peers' figures given in the issue
// (printed as reference rows, not measured here).
//
// Usage: peer_table [--movingai DIR] [--maps a,b,...] [--scenarios 1-3] [--solvers "cbs;pbs"]
//                   [--resolution R] [--time-limit S] [--max-k K] [--jobs N] [--csv FILE]
//                   [--clock wall|cpu] [--berlin]
// See benchmarks/README.md. Progress goes to stderr, the table to stdout. Exit code 0, 1 when a
// solution was invalid or the run was interrupted, 2 for bad options or input files.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/instance_runner.hpp"
#include "mrmp/experiments/provenance.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/termination.hpp"
#include "option_number.hpp"

namespace fs = std::filesystem;

namespace {

const char* const kHelp =
    "usage: peer_table [--movingai DIR] [--maps a,b,...] [--scenarios 1-3] [--solvers "
    "\"cbs;pbs:key=value\"]\n"
    "                  [--resolution R] [--time-limit S] [--max-k K] [--jobs N] [--csv FILE] "
    "[--clock wall|cpu] [--berlin]\n";

const std::vector<std::string> kDefaultMaps = {"random-32-32-10", "room-32-32-4", "maze-32-32-2",
                                               "den312d", "empty-32-32"};

// The peers' figures of issue 13 (median largest k, r = 1, 30 s), per default map in order.
struct Reference {
  const char* label;
  int k[5];
};
const Reference kReferences[] = {
    {"CBSH2-RTC vanilla (issue 13 figures)", {48, 20, 16, 28, 48}},
    {"CBSH2-RTC default (issue 13 figures)", {80, 32, 24, 56, 100}},
    {"PBS, public code (issue 13 figures)", {280, 120, 88, 220, 300}},
};

struct Options {
  fs::path movingai;
  std::vector<std::string> maps;
  std::string scenarios_text;
  std::set<int> scenarios;
  std::string solvers = "cbs;pbs";
  int resolution = 1;
  double time_limit = 30;
  int max_k = 0;  // 0: up to the scenario's agents
  int jobs = 1;
  std::string csv;
  bool berlin = false;
  bool cpu_clock = false;  // --clock cpu: the limit counts the instance thread's CPU time
};

// A solver configuration: "name" or "name:key=value,key=value".
struct Config {
  std::string label, name;
  mrmp::ParamList params;
};

// The first k agents of one scenario, one solver configuration, k increasing.
struct SeriesRun {
  std::size_t config = 0, map = 0;
  int scenario = 0;
  mrmp::Scenario scen;
  int largest = 0;        // largest k solved (and valid)
  bool capped = false;    // every k tried was solved (--max-k or the scenario's agents)
  bool finished = false;  // ended (by a failure or the cap), not interrupted
  std::string failure;    // "k=28: timeout"
};

std::atomic<bool> g_stop{false};
void onSigint(int) { g_stop.store(true); }

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Parses and checks every configuration against the registry (unknown solver or parameter:
// InputError naming it).
std::vector<Config> parseConfigs(const std::string& text) {
  std::vector<Config> out;
  for (const std::string& item : split(text, ';')) {
    Config c;
    c.label = item;
    const std::size_t colon = item.find(':');
    c.name = item.substr(0, colon);
    if (colon != std::string::npos) {
      for (const std::string& kv : split(item.substr(colon + 1), ',')) {
        const std::size_t eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) {
          throw mrmp::InputError("--solvers: '" + kv + "' in '" + item + "' is not key=value");
        }
        c.params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      }
    }
    try {
      mrmp::makeSolver(c.name, c.params);
    } catch (const mrmp::InputError& e) {
      throw mrmp::InputError("--solvers: '" + item + "': " + e.what());
    }
    out.push_back(std::move(c));
  }
  if (out.empty()) throw mrmp::InputError("--solvers: no solver given");
  return out;
}

Options parseOptions(int argc, char** argv, const fs::path& repo) {
  Options o;
  o.movingai = repo.parent_path() / "shared" / "benchmarks" / "movingai";
  std::set<std::string> given;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--berlin") {
      o.berlin = true;
      continue;
    }
    if (i + 1 >= argc) throw mrmp::InputError(k + ": needs a value");
    const std::string v = argv[++i];
    given.insert(k);
    if (k == "--movingai") {
      o.movingai = v;
    } else if (k == "--maps") {
      o.maps = split(v, ',');
      if (o.maps.empty()) throw mrmp::InputError("--maps: no map given");
    } else if (k == "--scenarios") {
      o.scenarios_text = v;
    } else if (k == "--solvers") {
      o.solvers = v;
    } else if (k == "--resolution") {
      o.resolution = int(mrmp::bench::optionNumber(k, v, 1, 64, true));
    } else if (k == "--time-limit") {
      o.time_limit = mrmp::bench::optionNumber(k, v, 1e-3, 1e7, false);
    } else if (k == "--max-k") {
      o.max_k = int(mrmp::bench::optionNumber(k, v, 1, 1e6, true));
    } else if (k == "--jobs") {
      o.jobs = int(mrmp::bench::optionNumber(k, v, 1, 256, true));
    } else if (k == "--csv") {
      o.csv = v;
    } else if (k == "--clock") {
      if (v != "wall" && v != "cpu") {
        throw mrmp::InputError("--clock: '" + v + "' is not wall or cpu");
      }
      o.cpu_clock = v == "cpu";
    } else {
      throw mrmp::InputError("unknown option " + k);
    }
  }
  if (o.berlin) {
    if (!given.count("--maps")) o.maps = {"Berlin_1_256"};
    if (!given.count("--resolution")) o.resolution = 4;
    if (!given.count("--time-limit")) o.time_limit = 60;
    if (o.scenarios_text.empty()) o.scenarios_text = "1";
  }
  if (o.maps.empty()) o.maps = kDefaultMaps;
  if (o.scenarios_text.empty()) o.scenarios_text = "1-25";
  o.scenarios = mrmp::parseScenarioSet(o.scenarios_text);
  return o;
}

// The k after `k`: 4..100 by 4, 120..300 by 20, then by 50; --berlin: by 10.
int nextK(int k, bool berlin) {
  if (berlin) return k + 10;
  if (k < 100) return k + 4;
  if (k < 300) return k + 20;
  return k + 50;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string loadAverage() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) != 3) return "unknown";
  return fixed(load[0], 2) + " " + fixed(load[1], 2) + " " + fixed(load[2], 2) + " (" +
         std::to_string(std::thread::hardware_concurrency()) + " cores)";
}

std::string columnLabel(const std::string& map) {
  static const char* const kShort[] = {"random", "room", "maze", "den312d", "empty"};
  for (std::size_t i = 0; i < kDefaultMaps.size(); ++i) {
    if (map == kDefaultMaps[i]) return kShort[i];
  }
  return map;
}

double median(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string figure(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct Shared {
  const Options& options;
  const std::vector<Config>& configs;
  std::vector<std::shared_ptr<const mrmp::ProblemSetting>> settings;  // per map
  std::mutex mutex;                                                   // stderr, csv, counters
  std::ofstream csv;
  int invalid = 0, instances = 0;
  double cpu_s = 0;
};

void runSeries(SeriesRun& s, Shared& shared) {
  const Options& o = shared.options;
  const Config& c = shared.configs[s.config];
  mrmp::Series series;
  series.map_name = o.maps[s.map];
  series.resolution = o.resolution;
  series.scenario = s.scenario;
  series.solver = c.name;
  series.params = c.params;
  series.params_text = mrmp::formatParams(c.params);
  const std::string name = c.label + " " + series.map_name + " scen " + std::to_string(s.scenario);
  const int first = o.berlin ? 10 : 4;
  for (int k = first;; k = nextK(k, o.berlin)) {
    if ((o.max_k > 0 && k > o.max_k) || k > int(s.scen.entries.size())) {
      s.capped = true;
      break;
    }
    if (g_stop.load()) return;
    mrmp::InstanceTask task;
    task.series = &series;
    task.agents = k;
    task.time_limit_s = o.time_limit;
    task.cpu_time_limit = o.cpu_clock;
    task.stop = &g_stop;
    const double cpu0 = mrmp::Termination::threadCpuSeconds();
    const mrmp::InstanceOutcome out =
        mrmp::runInstance(task, shared.settings[s.map], s.scen, nullptr);
    const double cpu = mrmp::Termination::threadCpuSeconds() - cpu0;
    const mrmp::ResultRow& r = out.row;
    const bool invalid = r.valid.has_value() && !*r.valid;
    const bool ok = r.solved() && !invalid;
    if (r.status == "interrupted") return;
    {
      const std::lock_guard<std::mutex> lock(shared.mutex);
      ++shared.instances;
      shared.cpu_s += cpu;
      if (invalid) {
        ++shared.invalid;
        std::cerr << "peer_table: INVALID SOLUTION: " << name << " k=" << k << ": " << out.message
                  << "\n";
      }
      std::cerr << name << " k=" << k << ": " << (invalid ? "INVALID" : r.status) << ", "
                << fixed(r.time_s, 3) << " s (cpu " << fixed(cpu, 3) << " s)";
      if (r.cost) std::cerr << ", cost " << figure(*r.cost);
      if (!out.message.empty() && !invalid) std::cerr << " (" << out.message << ")";
      std::cerr << "\n";
      if (shared.csv.is_open()) {
        shared.csv << mrmp::csvLine(
            {c.label, c.name, series.params_text, series.map_name, std::to_string(o.resolution),
             std::to_string(s.scenario), std::to_string(k), invalid ? "invalid" : r.status,
             r.valid ? (*r.valid ? "true" : "false") : "", r.cost ? figure(*r.cost) : "",
             r.soc_steps ? std::to_string(*r.soc_steps) : "",
             r.makespan ? std::to_string(*r.makespan) : "", fixed(r.time_s, 6), fixed(cpu, 6),
             std::to_string(r.evaluated_nodes), std::to_string(r.total_nodes),
             std::to_string(r.ll_expanded), figure(o.time_limit), out.message});
        shared.csv.flush();
      }
    }
    if (!ok) {
      s.failure = "k=" + std::to_string(k) + ": " + (invalid ? "invalid solution" : r.status);
      if (r.status == mrmp::row_status::kError) s.failure += " (" + out.message + ")";
      break;
    }
    s.largest = k;
  }
  s.finished = true;
  const std::lock_guard<std::mutex> lock(shared.mutex);
  std::cerr << name << ": largest k solved " << s.largest
            << (s.capped ? " (every k tried solved)" : " (failed at " + s.failure + ")") << "\n";
}

// The figures are for the five maps at r = 1.
bool referenceRows(const Options& o) {
  if (o.resolution != 1 || o.berlin) return false;
  for (const std::string& m : o.maps) {
    if (std::find(kDefaultMaps.begin(), kDefaultMaps.end(), m) != kDefaultMaps.end()) return true;
  }
  return false;
}

void printTable(const Options& o, const std::vector<Config>& configs,
                const std::vector<SeriesRun>& runs) {
  std::cout << "| solver |";
  for (const std::string& m : o.maps) std::cout << " " << columnLabel(m) << " |";
  std::cout << "\n|---|";
  for (std::size_t m = 0; m < o.maps.size(); ++m) std::cout << "---|";
  std::cout << "\n";
  for (std::size_t c = 0; c < configs.size(); ++c) {
    std::cout << "| " << configs[c].label << " |";
    for (std::size_t m = 0; m < o.maps.size(); ++m) {
      std::vector<int> largest;
      bool capped = false;
      for (const SeriesRun& s : runs) {
        if (s.config != c || s.map != m || !s.finished) continue;
        largest.push_back(s.largest);
        capped = capped || s.capped;
      }
      std::cout << " " << (largest.empty() ? "-" : figure(median(largest)) + (capped ? "+" : ""))
                << " |";
    }
    std::cout << "\n";
  }
  if (!referenceRows(o)) return;
  for (const Reference& ref : kReferences) {
    std::cout << "| " << ref.label << " |";
    for (const std::string& m : o.maps) {
      const auto it = std::find(kDefaultMaps.begin(), kDefaultMaps.end(), m);
      std::cout << " "
                << (it == kDefaultMaps.end() ? "-"
                                             : std::to_string(ref.k[it - kDefaultMaps.begin()]))
                << " |";
    }
    std::cout << "\n";
  }
}

// Loads every map (building its roadmap, outside any limit, as sweeps do) and scenario before
// anything runs, so a missing or malformed file is an error up front.
std::vector<SeriesRun> loadInputs(const Options& o, const std::vector<Config>& configs,
                                  Shared& shared) {
  std::vector<SeriesRun> runs;
  for (std::size_t m = 0; m < o.maps.size(); ++m) {
    const fs::path map_file = o.movingai / "maps" / (o.maps[m] + ".map");
    const mrmp::GridMap map = mrmp::loadMovingAiMap(map_file.string());
    for (const int id : o.scenarios) {
      const fs::path scen_file =
          o.movingai / "scen-random" / (o.maps[m] + "-random-" + std::to_string(id) + ".scen");
      const mrmp::Scenario scen = mrmp::loadMovingAiScenario(scen_file.string());
      mrmp::checkScenarioMap(scen, o.maps[m]);
      for (std::size_t c = 0; c < configs.size(); ++c) {
        SeriesRun run;
        run.config = c;
        run.map = m;
        run.scenario = id;
        run.scen = scen;
        runs.push_back(std::move(run));
      }
    }
    std::cerr << "building the roadmap of " << o.maps[m] << " at r = " << o.resolution << "\n";
    mrmp::GridSettings settings;
    settings.resolution = o.resolution;
    shared.settings.push_back(mrmp::buildGridSetting(map, settings));
  }
  return runs;
}

int run(const Options& o, const std::vector<Config>& configs) {
  const auto t0 = std::chrono::steady_clock::now();
  Shared shared{o, configs, {}, {}, {}, 0, 0, 0};
  std::vector<SeriesRun> runs = loadInputs(o, configs, shared);
  if (!o.csv.empty()) {
    shared.csv.open(o.csv);
    if (!shared.csv) throw mrmp::InputError(o.csv + ": cannot be written");
    shared.csv << mrmp::csvLine({"config", "solver", "params", "map", "resolution", "scenario",
                                 "agents", "status", "valid", "cost", "soc_steps", "makespan",
                                 "time_s", "cpu_s", "hl_expanded", "hl_generated", "ll_expanded",
                                 "time_limit", "message"});
  }
  std::cout << "peer_table: " << mrmp::utcTimestamp() << ", load average " << loadAverage()
            << ", git " << mrmp::detectGitRevision() << "\n";
  std::cout << "protocol: " << o.movingai.string() << ", r = " << o.resolution << ", scenarios "
            << o.scenarios_text << ", the first k agents for k = "
            << (o.berlin ? "10, 20, 30, ..." : "4, 8, ..., 100, 120, ..., 300, 350, 400, ...")
            << (o.max_k > 0 ? " up to " + std::to_string(o.max_k) : std::string())
            << ", stopping at the first k not solved (or not valid); " << figure(o.time_limit)
            << (o.cpu_clock ? " s of CPU time" : " s")
            << " per instance (its conflict checker, heuristic tables and search), one thread "
               "per instance, "
            << o.jobs
            << " instance(s) at a time; a cell is the median over the scenarios of the "
               "largest k solved\n\n";
  std::cout.flush();

  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < runs.size() && !g_stop.load(); i = next++) {
      runSeries(runs[i], shared);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < o.jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();

  printTable(o, configs, runs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "\nCells: median over the scenarios of the largest k solved within the limit and "
               "valid (0: not even the first k); '+': some scenario solved every k tried (--max-k "
               "or all its agents), so the figure is a lower bound.\n";
  if (referenceRows(o)) {
    std::cout << "Rows marked (issue 13 figures) are NOT measured by this program: they are the "
                 "public peers' figures given in issue 13 (measured earlier on this machine with "
                 "the peers' own programs), printed for comparison.\n";
  }
  std::cout << "\nPer scenario (largest k solved, first failure):\n";
  for (const SeriesRun& s : runs) {
    std::cout << "  " << configs[s.config].label << " " << o.maps[s.map] << " scen " << s.scenario
              << ": "
              << (!s.finished ? "not finished (interrupted)"
                              : std::to_string(s.largest) +
                                    (s.capped ? " (every k tried solved)" : ", " + s.failure))
              << "\n";
  }
  std::cout << "\n"
            << shared.instances << " instances, " << fixed(wall, 1) << " s wall, "
            << fixed(shared.cpu_s, 1)
            << " s CPU in the instances; invalid solutions: " << shared.invalid
            << "; load average at the end " << loadAverage() << "\n";
  if (g_stop.load()) std::cout << "INTERRUPTED: the table is incomplete\n";
  if (shared.invalid > 0) {
    std::cout << "FAILED: " << shared.invalid << " invalid solution(s), see stderr\n";
  }
  return shared.invalid > 0 || g_stop.load() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help") {
      std::cout << kHelp;
      return 0;
    }
  }
  try {
    const Options options = parseOptions(argc, argv, fs::path(MRMP_SOURCE_DIR));
    const std::vector<Config> configs = parseConfigs(options.solvers);
    std::signal(SIGINT, onSigint);
    return run(options, configs);
  } catch (const mrmp::InputError& e) {
    std::cerr << "peer_table: " << e.what() << "\n";
    return 2;
  } catch (const mrmp::Interrupted& e) {
    std::cerr << "peer_table: interrupted: " << e.what() << "\n";
    return 1;
  }
}
