#include "mrmp/roadmaps/ompl_lattice_roadmap.hpp"
#include "mrmp/roadmaps/detail/quiet_ompl.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

namespace mrmp {
namespace {

namespace ob = ompl::base;
using R2State = ob::RealVectorStateSpace::StateType;

// OMPL state validity through the caller's predicate.
class PredicateValidityChecker : public ob::StateValidityChecker {
 public:
  PredicateValidityChecker(ob::SpaceInformation* si, const StateValidity& valid)
      : ob::StateValidityChecker(si), valid_(valid) {}

  bool isValid(const ob::State* state) const override {
    return valid_(state->as<R2State>()->values);
  }

 private:
  const StateValidity& valid_;
};

// Decides lattice points and edges through an OMPL SpaceInformation.
class LatticeChecker {
 public:
  LatticeChecker(const LatticeRoadmapParams& params, const StateValidity& valid,
                 const MotionValidity* motion)
      : params_(params), motion_(motion) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, params.origin_x - params.spacing);
    bounds.setHigh(0, params.origin_x + params.points_x * params.spacing);
    bounds.setLow(1, params.origin_y - params.spacing);
    bounds.setHigh(1, params.origin_y + params.points_y * params.spacing);
    space->setBounds(bounds);
    space_ = space;
    si_ = std::make_shared<ob::SpaceInformation>(space_);
    si_->setStateValidityChecker(std::make_shared<PredicateValidityChecker>(si_.get(), valid));
    si_->setup();
    a_ = si_->allocState();
    b_ = si_->allocState();
    mid_ = si_->allocState();
  }

  ~LatticeChecker() {
    si_->freeState(a_);
    si_->freeState(b_);
    si_->freeState(mid_);
  }

  LatticeChecker(const LatticeChecker&) = delete;
  LatticeChecker& operator=(const LatticeChecker&) = delete;

  double worldX(int ix) const { return params_.origin_x + ix * params_.spacing; }
  double worldY(int iy) const { return params_.origin_y + iy * params_.spacing; }

  bool point(int ix, int iy) {
    set(a_, ix, iy);
    return si_->isValid(a_);
  }

  // The edge between two valid points: midpoint (and, if given, motion) validity.
  bool edge(int ax, int ay, int bx, int by) {
    set(a_, ax, ay);
    set(b_, bx, by);
    space_->interpolate(a_, b_, 0.5, mid_);
    if (!si_->isValid(mid_)) return false;
    return motion_ == nullptr || (*motion_)(a_->as<R2State>()->values, b_->as<R2State>()->values);
  }

 private:
  void set(ob::State* state, int ix, int iy) const {
    double* v = state->as<R2State>()->values;
    v[0] = worldX(ix);
    v[1] = worldY(iy);
  }

  const LatticeRoadmapParams& params_;
  const MotionValidity* motion_;
  ob::StateSpacePtr space_;
  ob::SpaceInformationPtr si_;
  ob::State* a_ = nullptr;
  ob::State* b_ = nullptr;
  ob::State* mid_ = nullptr;
};

void checkParams(const LatticeRoadmapParams& p, const StateValidity& valid) {
  if (p.points_x < 1 || p.points_y < 1) {
    throw InputError("lattice roadmap: need at least one point along each axis, got " +
                     std::to_string(p.points_x) + " x " + std::to_string(p.points_y));
  }
  if (std::int64_t(p.points_x) * p.points_y >= std::int64_t(std::numeric_limits<VertexId>::max())) {
    throw InputError("lattice roadmap: too many lattice points");
  }
  const auto points = std::uint64_t(p.points_x) * std::uint64_t(p.points_y);
  if (points > p.budget.max_vertices) {
    throw BudgetError("lattice roadmap: " + groupThousands(points) +
                      " lattice points, over the budget of " +
                      groupThousands(p.budget.max_vertices));
  }
  if (!(p.spacing > 0.0) || !std::isfinite(p.spacing)) {
    throw InputError("lattice roadmap: spacing must be positive and finite");
  }
  if (!std::isfinite(p.origin_x) || !std::isfinite(p.origin_y) ||
      !std::isfinite(p.origin_x + p.points_x * p.spacing) ||
      !std::isfinite(p.origin_y + p.points_y * p.spacing)) {
    throw InputError("lattice roadmap: lattice extent is not finite");
  }
  if (!valid) throw InputError("lattice roadmap: missing state validity predicate");
}

// Builds row by row, holding the flags of two lattice rows at a time.
Roadmap build(const LatticeRoadmapParams& p, LatticeChecker& check) {
  const int w = p.points_x, h = p.points_y;
  LatticeInfo info;
  info.width = w;
  info.height = h;
  info.origin_x = p.origin_x;
  info.origin_y = p.origin_y;
  info.spacing = p.spacing;
  RoadmapBuilder builder(ConfigSpace::R2);
  builder.setLattice(info);

  using Flags = std::vector<std::uint8_t>;
  // Edges of row iy: right (ix -> ix+1); to row iy+1: down, down-right, down-left. The "up"
  // flags are the previous row's "down" flags.
  Flags pts_cur(w, 0), pts_next(w, 0), right(w, 0);
  Flags down(w, 0), down_right(w, 0), down_left(w, 0);
  Flags up(w, 0), up_right(w, 0), up_left(w, 0);  // indexed by the column in the row above
  std::vector<VertexId> ids_prev(w, kNoVertex), ids_cur(w, kNoVertex);
  for (int ix = 0; ix < w; ++ix) pts_cur[ix] = check.point(ix, 0) ? 1 : 0;

  for (int iy = 0; iy < h; ++iy) {
    throwIfStopped(p.termination, "lattice roadmap");
    const bool has_next = iy + 1 < h;
    for (int ix = 0; ix < w; ++ix) pts_next[ix] = has_next && check.point(ix, iy + 1) ? 1 : 0;
    for (int ix = 0; ix < w; ++ix) {
      const bool here = pts_cur[ix] != 0;
      right[ix] = here && ix + 1 < w && pts_cur[ix + 1] && check.edge(ix, iy, ix + 1, iy);
      down[ix] = here && pts_next[ix] && check.edge(ix, iy, ix, iy + 1);
      down_right[ix] = p.eight_connected && here && ix + 1 < w && pts_next[ix + 1] &&
                       check.edge(ix, iy, ix + 1, iy + 1);
      down_left[ix] = p.eight_connected && here && ix > 0 && pts_next[ix - 1] &&
                      check.edge(ix, iy, ix - 1, iy + 1);
    }
    double config[2];
    for (int ix = 0; ix < w; ++ix) {
      const bool has_edge = right[ix] || (ix > 0 && right[ix - 1]) || up[ix] || down[ix] ||
                            down_right[ix] || down_left[ix] || (ix > 0 && up_right[ix - 1]) ||
                            (ix + 1 < w && up_left[ix + 1]);
      if (!pts_cur[ix] || !has_edge) {
        ids_cur[ix] = kNoVertex;
        continue;
      }
      config[0] = check.worldX(ix);
      config[1] = check.worldY(iy);
      ids_cur[ix] = builder.addLatticeVertex(ix, iy, config);
    }
    for (int ix = 0; ix < w; ++ix) {
      if (right[ix]) builder.addEdge(ids_cur[ix], ids_cur[ix + 1]);
      if (up[ix]) builder.addEdge(ids_prev[ix], ids_cur[ix]);
      if (up_right[ix]) builder.addEdge(ids_prev[ix], ids_cur[ix + 1]);
      if (up_left[ix]) builder.addEdge(ids_prev[ix], ids_cur[ix - 1]);
    }
    std::swap(ids_prev, ids_cur);
    std::swap(pts_cur, pts_next);
    std::swap(up, down);
    std::swap(up_right, down_right);
    std::swap(up_left, down_left);
  }
  return std::move(builder).build(p.termination);
}

}  // namespace

Roadmap buildOmplLatticeRoadmap(const LatticeRoadmapParams& params, const StateValidity& valid,
                                const MotionValidity* motion_valid) {
  checkParams(params, valid);
  const detail::QuietOmpl quiet;
  try {
    LatticeChecker check(params, valid, motion_valid);
    return build(params, check);
  } catch (const ompl::Exception& e) {
    throw InputError(std::string("lattice roadmap: OMPL failed: ") + e.what());
  }
}

}  // namespace mrmp
