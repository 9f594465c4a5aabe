#include "mrmp/experiments/series_schedule.hpp"

#include <algorithm>
#include <filesystem>

#include "mrmp/error.hpp"
#include "mrmp/solvers/solver_registry.hpp"

namespace mrmp {

std::string seriesKey(const std::string& map_name, int resolution, int scenario,
                      const std::string& algorithm, const std::string& params_text,
                      std::uint64_t seed, const std::string& roadmap,
                      const std::string& roadmap_params) {
  std::string key = map_name + "|" + std::to_string(resolution) + "|" + std::to_string(scenario) +
                    "|" + algorithm + "|" + params_text + "|" + std::to_string(seed);
  if (!roadmap.empty() && roadmap != "grid") key += "|" + roadmap + "|" + roadmap_params;
  return key;
}

std::string Series::key() const {
  return seriesKey(map_name, resolution, scenario, solver, params_text, seed, roadmap.kindName(),
                   roadmap.paramsText());
}

std::string formatParams(const ParamList& params) {
  std::string out;
  for (const auto& [k, v] : params) out += (out.empty() ? "" : ";") + k + "=" + v;
  return out;
}

std::vector<Series> planSeries(const SweepConfig& config) {
  std::vector<Series> out;
  for (const std::string& map : config.maps) {
    const std::string name = std::filesystem::path(map).stem().string();
    for (const int r : config.resolutions) {
      for (const int id : config.scenario_ids) {
        for (const SolverSpec& spec : config.solvers) {
          for (const std::uint64_t seed : config.seeds) {
            Series s;
            s.map_name = name;
            s.map_file = map;
            s.resolution = r;
            s.scenario = id;
            s.scenario_file = config.scenarioFile(name, id);
            s.solver = spec.name;
            s.seed = seed;
            ParamList given = spec.params;
            if (spec.takes_seed) given.emplace_back("seed", std::to_string(seed));
            s.params = spec.name == kAutoSolver ? given : makeSolver(spec.name, given)->params();
            s.params_text = formatParams(s.params);
            s.roadmap.resolution = r;
            out.push_back(std::move(s));
          }
        }
      }
    }
  }
  for (std::size_t p = 0; p < config.problems.size(); ++p) {
    const ProblemEntry& problem = config.problems[p];
    for (const RoadmapVariant& roadmap : config.roadmaps) {
      for (const SolverSpec& spec : config.solvers) {
        for (const std::uint64_t seed : config.seeds) {
          Series s;
          s.map_name = problem.name;
          s.map_file = problem.file;
          s.resolution = roadmap.kind == RoadmapKind::Lattice ? roadmap.resolution : 1;
          s.scenario = problem.id;
          s.scenario_file = problem.file;
          s.solver = spec.name;
          s.seed = seed;
          ParamList given = spec.params;
          if (spec.takes_seed) given.emplace_back("seed", std::to_string(seed));
          s.params = spec.name == kAutoSolver ? given : makeSolver(spec.name, given)->params();
          s.params_text = formatParams(s.params);
          s.problem = int(p);
          s.roadmap = roadmap;
          out.push_back(std::move(s));
        }
      }
    }
  }
  return out;
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto bad = [&]() {
    return InputError("--shard expects I/N with 1 <= I <= N, got '" + text + "'");
  };
  if (slash == std::string::npos) throw bad();
  Shard s;
  try {
    std::size_t a = 0;
    std::size_t b = 0;
    const std::string left = text.substr(0, slash);
    const std::string right = text.substr(slash + 1);
    s.index = std::stoi(left, &a);
    s.count = std::stoi(right, &b);
    if (a != left.size() || b != right.size()) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw bad();
  return s;
}

std::vector<Series> shardSeries(const std::vector<Series>& series, const Shard& shard) {
  std::vector<Series> out;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (int(i % std::size_t(shard.count)) == shard.index - 1) out.push_back(series[i]);
  }
  return out;
}

std::vector<int> runnableCounts(const AgentSchedule& schedule, const SeriesOutcomes& outcomes,
                                const std::set<int>& running, int available) {
  std::vector<int> out;
  if (!schedule.until_failure) {
    for (const int k : schedule.counts) {
      if (k <= available && outcomes.count(k) == 0 && running.count(k) == 0) out.push_back(k);
    }
    return out;
  }
  if (!running.empty()) return out;
  for (long long k = schedule.start; k <= available; k += schedule.step) {
    if (schedule.max != 0 && k > schedule.max) break;
    const auto it = outcomes.find(int(k));
    if (it == outcomes.end()) {
      out.push_back(int(k));
      break;
    }
    if (!it->second) break;
  }
  return out;
}

std::vector<int> countsBeyondScenario(const AgentSchedule& schedule, const SeriesOutcomes& outcomes,
                                      int available) {
  std::vector<int> out;
  if (!schedule.until_failure) {
    for (const int k : schedule.counts) {
      if (k > available) out.push_back(k);
    }
    return out;
  }
  long long k = schedule.start;
  for (; k <= available; k += schedule.step) {
    if (schedule.max != 0 && k > schedule.max) return out;
    const auto it = outcomes.find(int(k));
    if (it == outcomes.end() || !it->second) return out;
  }
  if (schedule.max == 0 || k <= schedule.max) out.push_back(int(k));
  return out;
}

bool seriesFinished(const AgentSchedule& schedule, const SeriesOutcomes& outcomes,
                    const std::set<int>& running, int available) {
  return running.empty() && runnableCounts(schedule, outcomes, running, available).empty();
}

}  // namespace mrmp
