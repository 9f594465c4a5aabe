#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/roadmaps/detail/planar_neighbours.hpp"
#include "mrmp/roadmaps/detail/quiet_ompl.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

namespace mrmp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kPi = 3.14159265358979323846;

// Yaw in [-pi, pi).
double normalizeYaw(double yaw) {
  double v = std::remainder(yaw, 2.0 * kPi);
  if (v >= kPi) v -= 2.0 * kPi;
  return v;
}

void readState(ConfigSpace space, const ob::State* state, double* out) {
  if (space == ConfigSpace::SE2) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    out[0] = s->getX();
    out[1] = s->getY();
    out[2] = s->getYaw();
  } else {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    out[0] = s->values[0];
    out[1] = s->values[1];
  }
}

void writeState(ConfigSpace space, const double* config, ob::State* state) {
  if (space == ConfigSpace::SE2) {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(config[0], config[1]);
    s->setYaw(config[2]);
  } else {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    s->values[0] = config[0];
    s->values[1] = config[1];
  }
}

// OMPL state validity through the caller's predicate.
class PredicateValidityChecker : public ob::StateValidityChecker {
 public:
  PredicateValidityChecker(ob::SpaceInformation* si, ConfigSpace space, const StateValidity& valid)
      : ob::StateValidityChecker(si), space_(space), valid_(valid) {}

  bool isValid(const ob::State* state) const override {
    double config[3];
    readState(space_, state, config);
    return valid_(config);
  }

 private:
  ConfigSpace space_;
  const StateValidity& valid_;
};

// OMPL motion validity through the caller's predicate (the whole motion at once).
class PredicateMotionValidator : public ob::MotionValidator {
 public:
  PredicateMotionValidator(ob::SpaceInformation* si, ConfigSpace space,
                           const MotionValidity& motion)
      : ob::MotionValidator(si), space_(space), motion_(motion) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    double from[3], to[3];
    readState(space_, s1, from);
    readState(space_, s2, to);
    const bool ok = motion_(from, to);
    ++(ok ? valid_ : invalid_);
    return ok;
  }

  // The predicate gives no contact point, so a failed motion reports s1 (time 0) as the last
  // valid state: conservative, as OMPL allows.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;
    return false;
  }

 private:
  ConfigSpace space_;
  const MotionValidity& motion_;
};

// Everything the sampler draws from: the required configurations first, then uniform samples
// from a generator whose raw output alone decides them (identical with any standard library).
struct SampleSource {
  std::mt19937_64 engine;
  std::vector<std::vector<double>> required;
  std::size_t next_required = 0;

  double uniform01() { return double(engine() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + uniform01() * (hi - lo); }
};

// PRM's valid state sampler: required configurations, then rejection sampling.
class SeededValidStateSampler : public ob::ValidStateSampler {
 public:
  SeededValidStateSampler(const ob::SpaceInformation* si, ConfigSpace space,
                          const ConfigBounds& bounds, SampleSource& source)
      : ob::ValidStateSampler(si), space_(space), bounds_(bounds), source_(source) {
    name_ = "mrmp_seeded_uniform";
  }

  bool sample(ob::State* state) override {
    if (source_.next_required < source_.required.size()) {
      writeState(space_, source_.required[source_.next_required++].data(), state);
      return true;
    }
    return drawValid(state, bounds_, -kPi, kPi);
  }

  bool sampleNear(ob::State* state, const ob::State* near, double distance) override {
    double c[3] = {0.0, 0.0, 0.0};
    readState(space_, near, c);
    const ConfigBounds box{
        std::max(bounds_.min_x, c[0] - distance), std::min(bounds_.max_x, c[0] + distance),
        std::max(bounds_.min_y, c[1] - distance), std::min(bounds_.max_y, c[1] + distance)};
    const double turn = space_ == ConfigSpace::SE2 ? std::min(distance, kPi) : 0.0;
    return drawValid(state, box, c[2] - turn, c[2] + turn);
  }

 private:
  bool drawValid(ob::State* state, const ConfigBounds& box, double yaw_lo, double yaw_hi) {
    double config[3];
    for (unsigned attempt = 0; attempt < attempts_; ++attempt) {
      config[0] = source_.uniform(box.min_x, box.max_x);
      config[1] = source_.uniform(box.min_y, box.max_y);
      if (space_ == ConfigSpace::SE2) config[2] = normalizeYaw(source_.uniform(yaw_lo, yaw_hi));
      writeState(space_, config, state);
      if (si_->isValid(state)) return true;
    }
    return false;
  }

  ConfigSpace space_;
  ConfigBounds bounds_;
  SampleSource& source_;
};

void checkInputs(ConfigSpace space, const ConfigBounds& b, const StateValidity& state_valid,
                 const MotionValidity& motion_valid, const PrmParams& params,
                 const EdgeTiming& timing, std::size_t required) {
  const bool finite = std::isfinite(b.min_x) && std::isfinite(b.max_x) && std::isfinite(b.min_y) &&
                      std::isfinite(b.max_y);
  if (!finite || !(b.min_x < b.max_x) || !(b.min_y < b.max_y)) {
    throw InputError("PRM: bounds must be finite with min < max on both axes");
  }
  if (!state_valid || !motion_valid) throw InputError("PRM: missing validity predicate");
  if (!params.star && params.k < 1) throw InputError("PRM: k must be at least 1");
  if (!(params.max_edge_length >= 0.0) || !std::isfinite(params.max_edge_length)) {
    throw InputError("PRM: max_edge_length must be finite and >= 0");
  }
  if (!(params.time_limit_s > 0.0)) throw InputError("PRM: time_limit_s must be positive");
  if (params.vertices > std::size_t(std::numeric_limits<VertexId>::max() - 1)) {
    throw InputError("PRM: too many vertices requested");
  }
  if (params.vertices > params.budget.max_vertices) {
    throw BudgetError("PRM: " + groupThousands(params.vertices) + " vertices, over the budget of " +
                      groupThousands(params.budget.max_vertices));
  }
  // Each new milestone tries k neighbours; PRM* k = ceil(e (1 + 1/d) log n).
  const double d = configDimension(space);
  const std::uint64_t k =
      params.star ? std::uint64_t(std::ceil(2.718281828459045 * (1.0 + 1.0 / d) *
                                            std::log(std::max<double>(double(params.vertices), 1))))
                  : params.k;
  const std::uint64_t edges = saturatingMultiply(params.vertices, k);
  if (edges > params.budget.max_edges) {
    throw BudgetError("PRM: " + groupThousands(params.vertices) + " vertices with k " +
                      std::to_string(k) + " give " + aboutCount(edges) +
                      " edges, over the budget of " + groupThousands(params.budget.max_edges));
  }
  if (params.vertices < required) {
    throw InputError("PRM: " + std::to_string(required) +
                     " required configurations do not fit in a roadmap of " +
                     std::to_string(params.vertices) + " vertices");
  }
  const double origin[3] = {0.0, 0.0, 0.0};
  edgeDuration(space, origin, origin, timing);  // throws for a bad timing
}

// Validates the required configurations and returns them with yaws normalised.
std::vector<std::vector<double>> prepareRequired(ConfigSpace space, const ConfigBounds& b,
                                                 const StateValidity& state_valid,
                                                 const std::vector<std::vector<double>>& required) {
  const auto dim = std::size_t(configDimension(space));
  std::vector<std::vector<double>> out;
  out.reserve(required.size());
  for (std::size_t i = 0; i < required.size(); ++i) {
    const std::string which = "PRM: required configuration " + std::to_string(i);
    if (required[i].size() != dim) {
      throw InputError(which + " has " + std::to_string(required[i].size()) + " values, expected " +
                       std::to_string(dim));
    }
    std::vector<double> c = required[i];
    for (double v : c) {
      if (!std::isfinite(v)) throw InputError(which + " is not finite");
    }
    if (c[0] < b.min_x || c[0] > b.max_x || c[1] < b.min_y || c[1] > b.max_y) {
      throw InputError(which + " lies outside the bounds");
    }
    if (space == ConfigSpace::SE2) c[2] = normalizeYaw(c[2]);
    if (!state_valid(c.data())) throw InputError(which + " is invalid (in collision)");
    out.push_back(std::move(c));
  }
  return out;
}

ob::StateSpacePtr makeStateSpace(ConfigSpace space, const ConfigBounds& b) {
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, b.min_x);
  bounds.setHigh(0, b.max_x);
  bounds.setLow(1, b.min_y);
  bounds.setHigh(1, b.max_y);
  if (space == ConfigSpace::SE2) {
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    se2->setBounds(bounds);
    return se2;
  }
  auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
  r2->setBounds(bounds);
  return r2;
}

Roadmap toRoadmap(ConfigSpace space, const og::PRM::Graph& graph, const EdgeTiming& timing) {
  const auto dim = std::size_t(configDimension(space));
  const std::size_t n = boost::num_vertices(graph);
  const auto states = boost::get(og::PRM::vertex_state_t(), graph);
  std::vector<double> configs(n * dim);
  RoadmapBuilder builder(space);
  builder.reserve(n, boost::num_edges(graph));
  for (std::size_t v = 0; v < n; ++v) {
    readState(space, states[v], &configs[v * dim]);
    builder.addVertex(&configs[v * dim]);
  }
  for (auto [it, end] = boost::edges(graph); it != end; ++it) {
    const std::size_t u = boost::source(*it, graph), v = boost::target(*it, graph);
    builder.addEdge(VertexId(u), VertexId(v),
                    edgeDuration(space, &configs[u * dim], &configs[v * dim], timing));
  }
  return std::move(builder).build();
}

}  // namespace

Roadmap buildPrmRoadmapWith(ConfigSpace space, const ConfigBounds& bounds,
                            const StateValidity& state_valid, const MotionValidity& motion_valid,
                            const PrmParams& params, const EdgeTiming& timing,
                            const std::vector<std::vector<double>>& required) {
  checkInputs(space, bounds, state_valid, motion_valid, params, timing, required.size());
  SampleSource source{std::mt19937_64(params.seed),
                      prepareRequired(space, bounds, state_valid, required), 0};

  const detail::QuietOmpl quiet;
  auto si = std::make_shared<ob::SpaceInformation>(makeStateSpace(space, bounds));
  si->setStateValidityChecker(
      std::make_shared<PredicateValidityChecker>(si.get(), space, state_valid));
  si->setMotionValidator(std::make_shared<PredicateMotionValidator>(si.get(), space, motion_valid));
  si->setValidStateSamplerAllocator([&source, space, bounds](const ob::SpaceInformation* s) {
    return std::make_shared<SeededValidStateSampler>(s, space, bounds, source);
  });

  try {
    si->setup();
    std::unique_ptr<og::PRM> prm;
    if (params.star) {
      prm = std::make_unique<og::PRMstar>(si);
    } else {
      prm = std::make_unique<og::PRM>(si);
    }
    // Neighbours from our own exact index (ties by vertex id), so a seed gives one roadmap.
    // OMPL's own index is then only ever added to, never queried: the linear one (a list) instead
    // of its default tree keeps that free.
    prm->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    {
      const auto states = boost::get(og::PRM::vertex_state_t(), prm->getRoadmap());
      const og::PRM& planner = *prm;
      auto index = std::make_shared<detail::PlanarNeighbours>(bounds, params.vertices);
      auto found = std::make_shared<std::vector<std::uint32_t>>();
      auto neighbours = std::make_shared<std::vector<og::PRM::Vertex>>();
      const bool star = params.star;
      const std::size_t k = params.k;
      const double star_constant = std::exp(1.0) * (1.0 + 1.0 / double(configDimension(space)));
      prm->setConnectionStrategy(
          [=, &planner](const og::PRM::Vertex m) -> const std::vector<og::PRM::Vertex>& {
            double c[3];
            readState(space, states[m], c);
            const std::size_t want =
                star ? std::size_t(
                           std::ceil(star_constant * std::log(double(planner.milestoneCount()))))
                     : k;
            const ob::State* q = states[m];
            index->nearest(
                c[0], c[1], want, [&](std::uint32_t id) { return si->distance(q, states[id]); },
                *found);
            neighbours->assign(found->begin(), found->end());
            index->add(std::uint32_t(m), c[0], c[1]);
            return *neighbours;
          });
    }
    prm->setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si));
    if (params.max_edge_length > 0.0) {
      const auto states = boost::get(og::PRM::vertex_state_t(), prm->getRoadmap());
      const double max_length = params.max_edge_length;
      prm->setConnectionFilter(
          [states, space, max_length](const og::PRM::Vertex& a, const og::PRM::Vertex& b) {
            double ca[3], cb[3];
            readState(space, states[a], ca);
            readState(space, states[b], cb);
            return std::hypot(cb[0] - ca[0], cb[1] - ca[1]) <= max_length;
          });
    }
    prm->setup();

    // Only growRoadmap: sampling and connection, never the random-walk expansion (which draws
    // from OMPL's own generator).
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    const og::PRM& planner = *prm;
    const std::size_t wanted = params.vertices;
    const double limit = params.time_limit_s;
    const Termination* termination = params.termination;
    const ob::PlannerTerminationCondition done([&planner, wanted, start, limit, termination] {
      return planner.milestoneCount() >= wanted ||
             std::chrono::duration<double>(Clock::now() - start).count() >= limit ||
             (termination && termination->check() != StopReason::None);
    });
    prm->growRoadmap(done);
    if (prm->milestoneCount() < wanted) {
      throwIfStopped(termination, "PRM");
      throw InputError("PRM: time limit of " + std::to_string(limit) + " s reached with " +
                       std::to_string(prm->milestoneCount()) + " of " + std::to_string(wanted) +
                       " vertices");
    }
    return toRoadmap(space, prm->getRoadmap(), timing);
  } catch (const ompl::Exception& e) {
    throw InputError(std::string("PRM: OMPL failed: ") + e.what());
  }
}

Roadmap buildPrmRoadmap(ConfigSpace space, const ConfigBounds& bounds,
                        const StateValidity& state_valid, const MotionValidity& motion_valid,
                        const PrmParams& params, const EdgeTiming& timing) {
  return buildPrmRoadmapWith(space, bounds, state_valid, motion_valid, params, timing, {});
}

}  // namespace mrmp
