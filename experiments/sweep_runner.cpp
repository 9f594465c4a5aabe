#include "mrmp/experiments/sweep_runner.hpp"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <new>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/advice_data.hpp"
#include "mrmp/experiments/child_process.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/instance_runner.hpp"
#include "mrmp/experiments/results_file.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// A child still running this long after its time limit is killed.
double killAfter(double time_limit_s) { return 2.0 * time_limit_s + 5.0; }

/// A series and what is known about it.
struct SeriesState {
  const Series* series = nullptr;
  SeriesOutcomes outcomes;
  std::set<int> running;
  int available = INT_MAX;  ///< scenario agents, known once loaded
  bool loaded = false;
  bool finished = false;
};

/// An instance running in a child.
struct RunningInstance {
  std::size_t series = 0;
  InstanceTask task;
  std::unique_ptr<ChildProcess> child;
};

/// The shared, per-(map, resolution, scenario) distance tables and their size.
struct CacheEntry {
  DistanceCache cache;
  std::size_t bytes = 0;
};

/// The shared setting and conflict tables of a (problem, representation), or why it failed.
struct SharedEntry {
  SharedProblem shared;
  std::string error;  ///< non-empty: every instance is an `error` row with this message
};

/// A problem's spec, or why it could not be read or generated.
struct SpecEntry {
  ProblemSpec spec;
  std::string error;
};

/// "map r=R scenario S" or "problem roadmap(params)": where a series runs.
std::string where(const Series& s) {
  if (s.problem >= 0)
    return s.map_name + " " + s.roadmap.kindName() + "(" + s.roadmap.paramsText() + ")";
  return s.map_name + " r=" + std::to_string(s.resolution) + " scenario " +
         std::to_string(s.scenario);
}

std::string describe(const Series& s, int agents) {
  return where(s) + " " + s.solver + " (" + s.params_text + ") " + std::to_string(agents) +
         " agents";
}

/// Writes DIR/maps.csv: the map files of this sweep and of earlier runs into the same folder.
void writeMapList(const SweepConfig& config, const fs::path& dir) {
  const std::string path = (dir / "maps.csv").string();
  CsvTable table;
  table.header = {"map_name", "map_file", "footprint"};
  std::map<std::string, std::vector<std::string>> rows;
  if (fs::exists(path)) {
    const CsvTable old = readCsv(path);
    if (old.header == table.header) {
      for (const auto& row : old.rows) rows[row[0]] = row;
    }
  }
  char footprint[32];
  std::snprintf(footprint, sizeof footprint, "%g", config.footprint);
  for (const std::string& map : config.maps) {
    const std::string name = fs::path(map).stem().string();
    rows[name] = {name, fs::absolute(map).string(), footprint};
  }
  for (auto& [name, row] : rows) table.rows.push_back(row);
  writeCsv(table, path);
}

/// Runs `body` in a child under the address-space `limit`: its outcome as text, out_of_memory
/// for std::bad_alloc.
template <class Body>
std::string runInChild(const InstanceTask& task, std::size_t limit, const Body& body) {
  const auto t0 = Clock::now();
  InstanceOutcome out;
  AddressSpaceLimit memory(limit);
  try {
    out = body();
  } catch (const std::bad_alloc&) {
    memory.release();
    out = InstanceOutcome{instanceRow(task, row_status::kOutOfMemory),
                          "out of memory (limit " + std::to_string(limit >> 20) + " MB)"};
    out.row.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  memory.release();
  return encodeOutcome(out);
}

class SweepRun {
 public:
  SweepRun(const SweepConfig& config, const SweepOptions& options)
      : config_(config), options_(options), start_(Clock::now()) {
    MapAdviceOptions advice;
    advice.footprint = config.footprint;
    advice_maps_ = MapAdviceCache(advice);
  }

  SweepOutcome run() {
    if (options_.jobs < 1) throw InputError("jobs must be at least 1");
    std::error_code ec;
    fs::create_directories(options_.out_dir, ec);
    if (ec) throw InputError(options_.out_dir + ": cannot create folder (" + ec.message() + ")");
    writeMapList(config_, options_.out_dir);
    ResultsFile file((fs::path(options_.out_dir) / "results.csv").string());
    file_ = &file;
    series_ = shardSeries(planSeries(config_), options_.shard);
    initStates();
    progress_.series = series_.size();
    while (true) {
      if (stopRequested()) {
        stopAll();
        break;
      }
      schedule();
      if (stopRequested()) continue;
      if (running_.empty()) break;
      report();
      waitForChildren();
      collect();
    }
    report();
    SweepOutcome out;
    out.progress = progress_;
    out.interrupted = interrupted_;
    out.results_file = file.path();
    return out;
  }

 private:
  bool stopRequested() const { return options_.stop && options_.stop->load(); }

  void initStates() {
    std::map<std::string, std::size_t> index;
    states_.resize(series_.size());
    for (std::size_t i = 0; i < series_.size(); ++i) {
      states_[i].series = &series_[i];
      index[series_[i].key()] = i;
      ++users_[settingKey(series_[i])];
      ++users_[series_[i].scenario_file];
      ++users_[cacheKey(series_[i])];
    }
    for (const ResultRow& row : file_->existing()) {
      // An auto row's params also name the solver that ran; its series has them without.
      ResultRow series_row = row;
      if (row.algorithm == kAutoSolver) series_row.params = withoutAutoChoice(row.params);
      const auto it = index.find(rowSeriesKey(series_row));
      if (it == index.end()) continue;
      states_[it->second].outcomes[row.agents] = row.solved();
      ++progress_.skipped;
    }
  }

  static std::string settingKey(const Series& s) {
    if (s.problem >= 0) {
      return "problem|" + std::to_string(s.problem) + "|" + s.roadmap.kindName() + "|" +
             s.roadmap.paramsText();
    }
    return s.map_file + "|" + std::to_string(s.resolution);
  }

  /// The spec of problem `index`: its file read, or generated into DIR/problems first.
  const SpecEntry& problemSpec(int index) {
    auto& entry = specs_[index];
    if (entry) return *entry;
    entry = std::make_unique<SpecEntry>();
    const ProblemEntry& p = config_.problems[std::size_t(index)];
    try {
      entry->spec = loadSweepProblem(config_, p, options_.out_dir);
    } catch (const InputError& e) {
      entry->error = e.what();
    }
    return *entry;
  }

  /// Builds the shared setting and tables of a problem series (once per problem and
  /// representation); false when stopped meanwhile.
  bool loadProblem(SeriesState& st) {
    const Series& s = *st.series;
    auto& shared = shared_[settingKey(s)];
    if (!shared) {
      auto entry = std::make_shared<SharedEntry>();
      const SpecEntry& base = problemSpec(s.problem);
      entry->error = base.error;
      if (entry->error.empty()) {
        ProblemSpec spec = base.spec;
        spec.roadmap = s.roadmap.apply(base.spec.roadmap);
        Termination termination;
        termination.setStopFlag(options_.stop);
        try {
          entry->shared = buildSharedProblem(spec, &termination);
          ++progress_.conflict_tables;
        } catch (const Interrupted&) {
          shared_.erase(settingKey(s));
          return false;
        } catch (const InputError& e) {
          entry->error = e.what();
        }
      }
      shared = std::move(entry);
    }
    auto& cache = caches_[cacheKey(s)];
    if (!cache) cache = std::make_unique<CacheEntry>();
    st.available = config_.problems[std::size_t(s.problem)].robots;
    st.loaded = true;
    return true;
  }

  /// Records an `error` row for `agents` agents of series `i` without running it.
  void recordError(std::size_t i, int agents, const std::string& message) {
    SeriesState& st = states_[i];
    InstanceTask task;
    task.series = st.series;
    task.agents = agents;
    task.time_limit_s = config_.time_limit_s;
    task.edge_check = problemSpec(st.series->problem).spec.edge_check;
    InstanceOutcome out{instanceRow(task, row_status::kError), message};
    out.row.git_revision = options_.provenance.git_revision;
    out.row.host = options_.provenance.host;
    out.row.timestamp = utcTimestamp();
    file_->append(out.row);
    st.outcomes[agents] = false;
    ++progress_.done;
    ++progress_.failed;
    if (options_.on_note) options_.on_note(describe(*st.series, agents) + ": error: " + message);
  }
  static std::string cacheKey(const Series& s) { return settingKey(s) + "|" + s.scenario_file; }

  /// Loads the scenario and roadmap of a series (shared with the other series using them);
  /// false when stopped meanwhile.
  bool load(SeriesState& st) {
    const Series& s = *st.series;
    if (s.problem >= 0) return loadProblem(st);
    auto& scenario = scenarios_[s.scenario_file];
    if (!scenario) {
      scenario = std::make_shared<const Scenario>(loadMovingAiScenario(s.scenario_file));
    }
    auto& setting = settings_[settingKey(s)];
    if (!setting) {
      GridSettings gs;
      gs.resolution = s.resolution;
      gs.footprint = config_.footprint;
      gs.edge_check = config_.edge_check;
      auto map = std::make_shared<const GridMap>(loadMovingAiMap(s.map_file));
      setting = buildSetting(movingAiSpec(std::move(map), s.map_file, Scenario{}, 0, gs));
    }
    auto& cache = caches_[cacheKey(s)];
    if (!cache) cache = std::make_unique<CacheEntry>();
    st.available = int(scenario->entries.size());
    st.loaded = true;
    return true;
  }

  /// The advice for `agents` agents of an auto series: the map's topology is measured once per
  /// map (MapAdviceCache) in this process, before forking.
  SolverChoice advise(const Series& s, const ProblemSetting& setting, int agents) {
    std::string prefer = "complete", model;
    for (const auto& [k, v] : s.params) {
      if (k == "prefer") prefer = v;
      if (k == "model") model = v;
    }
    const MapAdviceFacts& facts = advice_maps_.facts(s.map_file, *setting.map, s.resolution);
    const AdviceInput input = gridAdviceInput(facts, agents, s.resolution);
    if (!model.empty()) {
      auto& m = models_[model];
      if (!m) m = std::make_unique<AdviceModel>(loadAdviceModel(model));
      return m->advise(input).choice;
    }
    AdviceParams p;
    p.prefer = parsePreference(prefer);
    return adviseByFlowchart(input, p).choice;
  }

  /// Drops what only finished series used.
  void release(const Series& s) {
    if (--users_[settingKey(s)] == 0) {
      settings_.erase(settingKey(s));
      shared_.erase(settingKey(s));
    }
    if (--users_[s.scenario_file] == 0) scenarios_.erase(s.scenario_file);
    if (--users_[cacheKey(s)] == 0) {
      const auto it = caches_.find(cacheKey(s));
      if (it != caches_.end()) {
        cache_bytes_ -= it->second->bytes;
        caches_.erase(it);
      }
    }
  }

  /// Starts instances, earliest series first, until every job slot is busy.
  void schedule() {
    for (std::size_t i = first_open_; i < states_.size(); ++i) {
      if (running_.size() >= std::size_t(options_.jobs)) return;
      SeriesState& st = states_[i];
      if (st.finished) {
        if (i == first_open_) ++first_open_;
        continue;
      }
      if (!st.loaded && seriesFinished(config_.agents, st.outcomes, st.running, st.available)) {
        finish(st, i);
        continue;
      }
      if (!st.loaded && !load(st)) return;
      auto counts = runnableCounts(config_.agents, st.outcomes, st.running, st.available);
      if (st.series->problem >= 0) {
        const std::string& error = shared_.at(settingKey(*st.series))->error;
        while (!error.empty() && !counts.empty()) {
          for (const int k : counts) recordError(i, k, error);
          counts = runnableCounts(config_.agents, st.outcomes, st.running, st.available);
        }
      }
      if (counts.empty() && st.running.empty()) {
        finish(st, i);
        continue;
      }
      for (const int k : counts) {
        if (running_.size() >= std::size_t(options_.jobs)) return;
        launch(i, k);
      }
    }
  }

  void finish(SeriesState& st, std::size_t i) {
    st.finished = true;
    if (st.loaded) noteScenarioLimit(st);
    release(*st.series);
    if (i == first_open_) ++first_open_;
  }

  /// Says so when a series ends because its scenario has fewer agents than the schedule asks.
  void noteScenarioLimit(const SeriesState& st) {
    const std::vector<int> beyond = countsBeyondScenario(config_.agents, st.outcomes, st.available);
    if (beyond.empty()) return;
    ++progress_.capped;
    if (!options_.on_note) return;
    const Series& s = *st.series;
    std::string counts;
    for (const int k : beyond) counts += (counts.empty() ? "" : ", ") + std::to_string(k);
    const std::string source = s.problem >= 0 ? s.map_name : s.scenario_file;
    options_.on_note(where(s) + " " + s.solver + " (" + s.params_text + "): not run with " +
                     counts + " agents: " + source + " has only " + std::to_string(st.available) +
                     (s.problem >= 0 ? " robots" : ""));
  }

  /// Computes the goals' distance tables in the parent, so every child inherits them.
  void precomputeDistances(const Series& s, int agents) {
    if (s.problem >= 0) return;  // children compute their own tables
    const ProblemSetting& setting = *settings_.at(settingKey(s));
    CacheEntry& entry = *caches_.at(cacheKey(s));
    const Scenario& scenario = *scenarios_.at(s.scenario_file);
    const std::size_t table_bytes = setting.types.front().roadmap->numVertices() * sizeof(Timestep);
    const std::size_t budget = config_.memory_limit_mb * (std::size_t(1) << 20) / 4;
    for (int a = 0; a < agents && a < int(scenario.entries.size()); ++a) {
      if (cache_bytes_ + table_bytes > budget) return;
      const ScenarioEntry& e = scenario.entries[std::size_t(a)];
      if (!setting.map->passable(e.goal_x, e.goal_y)) continue;
      const VertexId goal = setting.grid->cellVertex(e.goal_x, e.goal_y);
      if (goal == kNoVertex) continue;
      const std::size_t before = entry.cache.size();
      entry.cache.get(*setting.types.front().roadmap, goal);
      if (entry.cache.size() != before) {
        entry.bytes += table_bytes;
        cache_bytes_ += table_bytes;
      }
    }
  }

  void launch(std::size_t i, int agents) {
    SeriesState& st = states_[i];
    const Series& s = *st.series;
    precomputeDistances(s, agents);
    RunningInstance r;
    r.series = i;
    r.task.series = &s;
    r.task.agents = agents;
    r.task.time_limit_s = config_.time_limit_s;
    r.task.edge_check = config_.edge_check;
    const std::size_t limit = config_.memory_limit_mb * (std::size_t(1) << 20);
    if (s.problem >= 0) {
      const std::shared_ptr<const SharedEntry> shared = shared_.at(settingKey(s));
      r.task.edge_check = shared->shared.setting->spec.edge_check;
      DistanceCache* cache = &caches_.at(cacheKey(s))->cache;
      const InstanceTask task = r.task;
      r.child = std::make_unique<ChildProcess>([task, shared, cache, limit]() {
        return runInChild(task, limit,
                          [&]() { return runProblemInstance(task, shared->shared, cache); });
      });
      st.running.insert(agents);
      running_.push_back(std::move(r));
      return;
    }
    const auto setting = settings_.at(settingKey(s));
    if (s.solver == kAutoSolver) r.task.chosen = solverChoiceName(advise(s, *setting, agents));
    const Scenario* scenario = scenarios_.at(s.scenario_file).get();
    DistanceCache* cache = &caches_.at(cacheKey(s))->cache;
    const InstanceTask task = r.task;
    r.child = std::make_unique<ChildProcess>([task, setting, scenario, cache, limit]() {
      return runInChild(task, limit,
                        [&]() { return runInstance(task, setting, *scenario, cache); });
    });
    st.running.insert(agents);
    running_.push_back(std::move(r));
  }

  void waitForChildren() {
    std::vector<pollfd> fds;
    double next_deadline = 0.25;
    for (const RunningInstance& r : running_) {
      if (r.child->fd() >= 0) fds.push_back(pollfd{r.child->fd(), POLLIN, 0});
      next_deadline = std::min(next_deadline, killAfter(r.task.time_limit_s) - r.child->elapsed());
    }
    const int timeout_ms = int(std::max(0.0, next_deadline) * 1000.0) + 1;
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) {
      throw InputError(std::string("poll failed: ") + std::strerror(errno));
    }
  }

  /// Reaps finished children, kills overrunning ones, records their rows.
  void collect() {
    for (auto it = running_.begin(); it != running_.end();) {
      ChildProcess& child = *it->child;
      if (child.elapsed() > killAfter(it->task.time_limit_s)) child.kill();
      if (!child.pump()) {
        ++it;
        continue;
      }
      record(*it);
      it = running_.erase(it);
    }
  }

  void record(const RunningInstance& r) {
    const ChildExit& e = r.child->result();
    const Series& s = *r.task.series;
    InstanceOutcome out = childOutcome(r.task, e);
    ResultRow& row = out.row;
    row.git_revision = options_.provenance.git_revision;
    row.host = options_.provenance.host;
    row.timestamp = utcTimestamp();
    file_->append(row);

    SeriesState& st = states_[r.series];
    st.running.erase(r.task.agents);
    st.outcomes[r.task.agents] = row.solved();
    ++progress_.done;
    ++(row.solved() ? progress_.solved : progress_.failed);
    if (!out.message.empty() && options_.on_note) {
      options_.on_note(describe(s, r.task.agents) + ": " + row.status + ": " + out.message);
    }
  }

  /// Kills every child; their instances stay unrecorded.
  void stopAll() {
    interrupted_ = true;
    for (RunningInstance& r : running_) r.child->kill();
    for (RunningInstance& r : running_) {
      while (!r.child->pump()) {
      }
      states_[r.series].running.erase(r.task.agents);
    }
    running_.clear();
  }

  void report() {
    progress_.running = running_.size();
    progress_.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
    std::size_t pending = 0;
    for (std::size_t i = first_open_; i < states_.size(); ++i) {
      const SeriesState& st = states_[i];
      if (st.finished) continue;
      pending += runnableCounts(config_.agents, st.outcomes, st.running, st.available).size();
    }
    progress_.planned = progress_.done + progress_.running + pending;
    if (options_.on_progress) options_.on_progress(progress_);
  }

  const SweepConfig& config_;
  const SweepOptions& options_;
  Clock::time_point start_;
  ResultsFile* file_ = nullptr;
  std::vector<Series> series_;
  std::vector<SeriesState> states_;
  std::size_t first_open_ = 0;
  std::vector<RunningInstance> running_;
  std::map<std::string, int> users_;
  std::map<std::string, std::shared_ptr<const ProblemSetting>> settings_;
  MapAdviceCache advice_maps_;
  std::map<std::string, std::unique_ptr<AdviceModel>> models_;
  std::map<std::string, std::shared_ptr<const Scenario>> scenarios_;
  std::map<std::string, std::unique_ptr<CacheEntry>> caches_;
  std::map<int, std::unique_ptr<SpecEntry>> specs_;
  std::map<std::string, std::shared_ptr<const SharedEntry>> shared_;
  std::size_t cache_bytes_ = 0;
  SweepProgress progress_;
  bool interrupted_ = false;
};

}  // namespace

double SweepProgress::etaSeconds() const {
  if (done == 0) return -1.0;
  return elapsed_s / double(done) * double(planned - done);
}

SweepOutcome runSweep(const SweepConfig& config, const SweepOptions& options) {
  return SweepRun(config, options).run();
}

}  // namespace mrmp
