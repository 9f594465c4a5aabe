// `mrmp experiment`: runs a sweep file (the study's protocol) in parallel child processes.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/series_schedule.hpp"
#include "mrmp/experiments/sweep_config.hpp"
#include "mrmp/experiments/sweep_runner.hpp"

namespace mrmp::cli {
namespace {

// Set by SIGINT/SIGTERM: the sweep stops scheduling, kills its children and returns.
std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int) { g_stop.store(true); }

struct ExperimentOptions {
  std::string sweep;
  int jobs = 0;
  std::string out;
  std::string shard = "1/1";
  std::vector<std::string> set;
  bool dry_run = false;
};

std::string clock(double seconds) {
  if (seconds < 0) return "?";
  const long s = long(seconds + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

std::string progressLine(const SweepProgress& p) {
  return std::to_string(p.done) + "/" + std::to_string(p.planned) + " instances, " +
         std::to_string(p.solved) + " solved, " + std::to_string(p.failed) + " failed, " +
         std::to_string(p.running) + " running (" + std::to_string(p.skipped) +
         " already done), elapsed " + clock(p.elapsed_s) + ", ETA " + clock(p.etaSeconds());
}

/// Prints progress to stderr: one live line on a terminal, a line every 10 s otherwise.
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(STDERR_FILENO) == 1) {}

  void progress(const SweepProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const double interval = tty_ ? 0.2 : 10.0;
    if (std::chrono::duration<double>(now - last_).count() < interval) return;
    last_ = now;
    last_line_ = progressLine(p);
    if (tty_) {
      std::cerr << "\r\033[K" << last_line_ << std::flush;
    } else {
      std::cerr << "progress: " << last_line_ << "\n";
    }
  }

  void note(const std::string& text) {
    if (tty_) {
      std::cerr << "\r\033[K"
                << "note: " << text << "\n"
                << last_line_ << std::flush;
    } else {
      std::cerr << "note: " << text << "\n";
    }
  }

  void done() {
    if (tty_ && !last_line_.empty()) std::cerr << "\r\033[K";
  }

 private:
  bool tty_;
  std::chrono::steady_clock::time_point last_{};
  std::string last_line_;
};

int run(const ExperimentOptions& o) {
  const Shard shard = parseShard(o.shard);
  std::map<std::string, std::string> defined;
  for (const std::string& item : o.set) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set expects NAME=VALUE, got '" + item + "'");
    }
    defined[item.substr(0, eq)] = item.substr(eq + 1);
  }
  const VariableLookup environment = environmentVariables();
  const SweepConfig config =
      loadSweepConfig(o.sweep, [&](const std::string& name) -> std::optional<std::string> {
        if (const auto it = defined.find(name); it != defined.end()) return it->second;
        return environment(name);
      });
  for (const auto& [name, value] : defined) {
    if (config.variables.count(name) == 0) {
      throw InputError("--set " + name + ": " + o.sweep + " does not use ${" + name + "}");
    }
  }
  if (o.dry_run) {
    const std::size_t all = planSeries(config).size();
    const std::size_t mine = shardSeries(planSeries(config), shard).size();
    std::cout << config.name << ": " << all << " series (";
    if (!config.maps.empty()) {
      std::cout << "maps x resolutions x scenarios x solvers x seeds = " << config.maps.size()
                << " x " << config.resolutions.size() << " x " << config.scenario_ids.size()
                << " x " << config.solvers.size() << " x " << config.seeds.size();
    }
    if (!config.problems.empty()) {
      std::cout << (config.maps.empty() ? "" : "; ")
                << "problems x roadmaps x solvers x seeds = " << config.problems.size() << " x "
                << config.roadmaps.size() << " x " << config.solvers.size() << " x "
                << config.seeds.size();
    }
    std::cout << "), " << mine << " in shard " << shard.index << "/" << shard.count << "\n";
    return kExitOk;
  }
  SweepOptions options;
  options.jobs = o.jobs > 0 ? o.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  options.out_dir = o.out.empty() ? (std::filesystem::path("out") / config.name).string() : o.out;
  options.shard = shard;
  options.stop = &g_stop;
  options.provenance = detectProvenance();
  ProgressPrinter printer;
  options.on_progress = [&](const SweepProgress& p) { printer.progress(p); };
  options.on_note = [&](const std::string& text) { printer.note(text); };

  std::cerr << "experiment " << config.name << ": " << config.maps.size() << " maps, "
            << config.resolutions.size() << " resolutions, " << config.scenario_ids.size()
            << " scenarios, " << config.problems.size() << " problems, " << config.roadmaps.size()
            << " roadmaps, " << config.solvers.size() << " solvers, shard " << options.shard.index
            << "/" << options.shard.count << ", " << options.jobs << " jobs -> " << options.out_dir
            << "\n";
  g_stop.store(false);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const SweepOutcome outcome = runSweep(config, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  printer.done();

  const SweepProgress& p = outcome.progress;
  std::cout << (outcome.interrupted ? "interrupted" : "done") << ": " << p.series << " series, "
            << p.done << " instances run (" << p.solved << " solved, " << p.failed
            << " not solved), " << p.skipped << " already in the results, " << clock(p.elapsed_s)
            << " elapsed\n";
  if (p.conflict_tables > 0) {
    std::cout << p.conflict_tables << " conflict tables built (one per problem and roadmap, "
              << "shared by its instances)\n";
  }
  if (p.capped > 0) {
    std::cout << p.capped << " series stopped early: their scenario has fewer agents than the "
              << "sweep asks for (see the notes)\n";
  }
  std::cout << "results: " << outcome.results_file << "\n";
  if (outcome.interrupted) {
    std::cout << "rerun the same command to resume\n";
    return kExitNotOk;
  }
  return kExitOk;
}

}  // namespace

Command addExperimentCommand(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  CLI::App* sub = app.add_subcommand(
      "experiment", "Run a sweep file: every instance in its own process, resumable, shardable");
  sub->add_option("sweep", o->sweep, "Sweep file (YAML, see experiments/README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-j,--jobs", o->jobs, "Instances run at once (default: number of cores)")
      ->check(integerIn(1, 1024));
  sub->add_option("-o,--out", o->out, "Output folder (default: out/<sweep name>)");
  sub->add_option("--shard", o->shard, "Run slice I of N of the series (1-based), e.g. 2/8")
      ->capture_default_str();
  sub->add_option("--set", o->set, "Define ${NAME} for the sweep file: NAME=VALUE (repeatable)");
  sub->add_flag("--dry-run", o->dry_run, "Check the sweep file, print its series count and exit");
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
