#include "mrmp/solvers/solver_common.hpp"

#include <algorithm>

#include "mrmp/error.hpp"

namespace mrmp {

SolveStatus statusFor(StopReason reason) noexcept {
  switch (reason) {
    case StopReason::Deadline:
      return SolveStatus::Timeout;
    case StopReason::NodeLimit:
      return SolveStatus::NodeLimit;
    case StopReason::Interrupted:
      return SolveStatus::Interrupted;
    case StopReason::None:
      break;
  }
  return SolveStatus::Timeout;
}

SolveSession::SolveSession(const SolveInput& input, const LowLevelParams& low_level)
    : input_(input),
      kind_(low_level.kind),
      astar_(low_level),
      sipp_(low_level),
      start_(std::chrono::steady_clock::now()) {
  DistanceCache& cache = input.distances ? *input.distances : own_cache_;
  distances_.reserve(input.instance.size());
  try {
    for (const Agent& a : input.instance.agents) {
      distances_.push_back(cache.get(*a.roadmap, a.goal, &input.termination));
    }
  } catch (const Interrupted& e) {
    stopped_ = e.reason();
  }
}

bool SolveSession::goalsReachable(std::string* unreachable) const {
  for (AgentId a = 0; a < distances_.size(); ++a) {
    if (!distances_[a]->reachable(input_.instance.agents[a].start)) {
      if (unreachable) *unreachable = input_.instance.describe(a);
      return false;
    }
  }
  return true;
}

LowLevelResult SolveSession::plan(AgentId a, const ConstraintTable& table,
                                  const ConflictAvoidanceTable* avoid) {
  if (stopped_ != StopReason::None) {
    LowLevelResult stopped;
    stopped.status = LowLevelStatus::Stopped;
    return stopped;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Roadmap& roadmap = input_.instance.roadmap(a);
  const VertexId start = input_.instance.agents[a].start;
  LowLevelResult r =
      resolveLowLevel(kind_, roadmap) == LowLevelKind::Sipp
          ? sipp_.search(roadmap, start, *distances_[a], table, input_.termination, avoid)
          : astar_.search(roadmap, start, *distances_[a], table, input_.termination, avoid);
  stats_.low_level_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++stats_.ll_searches;
  stats_.ll_expanded += r.expanded;
  stats_.ll_generated += r.generated;
  return r;
}

SolveResult SolveSession::finish(SolveStatus status, Solution solution) {
  SolveResult r;
  r.status = status;
  if (status == SolveStatus::Solved) {
    for (Path& p : solution) trimTrailingWaits(p);
    r.solution = std::move(solution);
  }
  stats_.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  r.stats = stats_;
  return r;
}

LowLevelKind parseLowLevel(const std::string& key, const std::string& value) {
  if (value == "astar") return LowLevelKind::AStar;
  if (value == "sipp") return LowLevelKind::Sipp;
  if (value == "auto") return LowLevelKind::Auto;
  throw InputError("parameter '" + key + "': expected astar, sipp or auto, got '" + value + "'");
}

const char* lowLevelName(LowLevelKind kind) noexcept {
  switch (kind) {
    case LowLevelKind::Sipp:
      return "sipp";
    case LowLevelKind::Auto:
      return "auto";
    case LowLevelKind::AStar:
      break;
  }
  return "astar";
}

std::uint64_t parseUnsigned(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    if (!value.empty() && value[0] == '-') throw std::invalid_argument("negative");
    v = std::stoull(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) {
    throw InputError("parameter '" + key + "': expected a non-negative integer, got '" + value +
                     "'");
  }
  return v;
}

bool parseBool(const std::string& key, const std::string& value) {
  std::string v = value;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  throw InputError("parameter '" + key +
                   "': expected true or false (or 1/0, yes/no, on/off), got '" + value + "'");
}

void rejectUnknown(const std::string& solver, const ParamList& params,
                   const std::vector<std::string>& known) {
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string& k = it->first;
    const auto again =
        std::find_if(params.begin(), it, [&](const auto& p) { return p.first == k; });
    if (again != it) {
      throw InputError("solver " + solver + ": parameter '" + k + "' given twice ('" +
                       again->second + "' and '" + it->second + "')");
    }
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InputError("solver " + solver + ": unknown parameter '" + k +
                       "' (known: " + (list.empty() ? "none" : list) + ")");
    }
  }
}

}  // namespace mrmp
