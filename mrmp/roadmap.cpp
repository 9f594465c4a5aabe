#include "mrmp/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "mrmp/error.hpp"

namespace mrmp {

int configDimension(ConfigSpace space) { return space == ConfigSpace::SE2 ? 3 : 2; }

EdgeId Roadmap::findEdge(VertexId u, VertexId v) const noexcept {
  if (u >= numVertices()) return kNoEdge;
  const auto first = targets_.begin() + offsets_[u];
  const auto last = targets_.begin() + offsets_[u + 1];
  const auto it = std::lower_bound(first, last, v);
  if (it == last || *it != v) return kNoEdge;
  return static_cast<EdgeId>(it - targets_.begin());
}

void Roadmap::interpolate(const double* a, const double* b, double s, double* out) const noexcept {
  out[0] = a[0] + s * (b[0] - a[0]);
  out[1] = a[1] + s * (b[1] - a[1]);
  if (space_ == ConfigSpace::SE2) {
    constexpr double kPi = 3.14159265358979323846;
    double d = std::remainder(b[2] - a[2], 2.0 * kPi);
    out[2] = std::remainder(a[2] + s * d, 2.0 * kPi);
  }
}

void Roadmap::interpolate(EdgeId e, double s, double* out) const noexcept {
  interpolate(config(sources_[e]), config(targets_[e]), s, out);
}

VertexId Roadmap::latticeVertex(std::int32_t ix, std::int32_t iy) const noexcept {
  if (!lattice_ || iy < 0 || iy >= lattice_->height || ix < 0 || ix >= lattice_->width) {
    return kNoVertex;
  }
  const auto first = lattice_x_.begin() + row_begin_[iy];
  const auto last = lattice_x_.begin() + row_begin_[iy + 1];
  const auto it = std::lower_bound(first, last, ix);
  if (it == last || *it != ix) return kNoVertex;
  return static_cast<VertexId>(it - lattice_x_.begin());
}

std::size_t Roadmap::memoryBytes() const noexcept {
  return offsets_.capacity() * sizeof(EdgeId) + sources_.capacity() * sizeof(VertexId) +
         targets_.capacity() * sizeof(VertexId) + durations_.capacity() * sizeof(std::uint16_t) +
         configs_.capacity() * sizeof(double) + lattice_x_.capacity() * sizeof(std::int32_t) +
         lattice_y_.capacity() * sizeof(std::int32_t) + row_begin_.capacity() * sizeof(VertexId);
}

namespace {

constexpr std::size_t kCheckEvery = 65536;  // vertices or edges between termination checks

}  // namespace

std::vector<std::uint32_t> connectedComponents(const Roadmap& roadmap,
                                               const Termination* termination) {
  constexpr auto kNone = std::uint32_t(-1);
  std::vector<std::uint32_t> component(roadmap.numVertices(), kNone);
  std::vector<VertexId> queue;
  queue.reserve(roadmap.numVertices());  // no reallocation copies between termination checks
  std::uint32_t next = 0;
  for (VertexId s = 0; s < roadmap.numVertices(); ++s) {
    if (s % kCheckEvery == 0) throwIfStopped(termination, "connected components");
    if (component[s] != kNone) continue;
    component[s] = next;
    queue.assign(1, s);
    for (std::size_t i = 0; i < queue.size(); ++i) {
      if (i % kCheckEvery == kCheckEvery - 1) throwIfStopped(termination, "connected components");
      for (EdgeId e = roadmap.edgesBegin(queue[i]); e < roadmap.edgesEnd(queue[i]); ++e) {
        const VertexId u = roadmap.target(e);
        if (component[u] == kNone) {
          component[u] = next;
          queue.push_back(u);
        }
      }
    }
    ++next;
  }
  return component;
}

RoadmapBuilder::RoadmapBuilder(ConfigSpace space) : space_(space), dim_(configDimension(space)) {}

void RoadmapBuilder::reserve(std::size_t vertices, std::size_t edges) {
  configs_.reserve(vertices * dim_);
  edges_.reserve(edges);
  if (lattice_) {
    lattice_x_.reserve(vertices);
    lattice_y_.reserve(vertices);
  }
}

VertexId RoadmapBuilder::addVertex(const double* config) {
  if (lattice_) throw std::logic_error("RoadmapBuilder: lattice roadmaps take addLatticeVertex");
  const auto id = static_cast<VertexId>(numVertices());
  configs_.insert(configs_.end(), config, config + dim_);
  return id;
}

VertexId RoadmapBuilder::addLatticeVertex(std::int32_t ix, std::int32_t iy, const double* config) {
  if (!lattice_) throw std::logic_error("RoadmapBuilder: call setLattice before addLatticeVertex");
  if (ix < 0 || iy < 0 || ix >= lattice_->width || iy >= lattice_->height) {
    throw std::invalid_argument("RoadmapBuilder: lattice point outside the lattice");
  }
  if (!lattice_x_.empty() &&
      (iy < lattice_y_.back() || (iy == lattice_y_.back() && ix <= lattice_x_.back()))) {
    throw std::invalid_argument("RoadmapBuilder: lattice vertices must come in row-major order");
  }
  const auto id = static_cast<VertexId>(numVertices());
  configs_.insert(configs_.end(), config, config + dim_);
  lattice_x_.push_back(ix);
  lattice_y_.push_back(iy);
  return id;
}

void RoadmapBuilder::addEdge(VertexId u, VertexId v, Timestep duration) {
  const auto n = numVertices();
  if (u >= n || v >= n) throw std::invalid_argument("RoadmapBuilder: edge to an unknown vertex");
  if (u == v) throw std::invalid_argument("RoadmapBuilder: self-loop (waits are implicit)");
  if (duration < 1 || duration > 65535) {
    throw std::invalid_argument("RoadmapBuilder: edge duration must be in [1, 65535], got " +
                                std::to_string(duration));
  }
  edges_.push_back({u, v, duration});
}

void RoadmapBuilder::setLattice(const LatticeInfo& info) {
  if (numVertices() != 0) throw std::logic_error("RoadmapBuilder: setLattice before any vertex");
  if (info.width <= 0 || info.height <= 0 || !(info.spacing > 0.0)) {
    throw std::invalid_argument("RoadmapBuilder: bad lattice dimensions");
  }
  lattice_ = info;
}

Roadmap RoadmapBuilder::build(const Termination* termination) && {
  constexpr const char* kStep = "roadmap";
  Roadmap r;
  r.space_ = space_;
  r.dim_ = dim_;
  const std::size_t n = numVertices();

  // Counting sort of both directions by source, then sort each row by target.
  std::vector<EdgeId> offsets(n + 1, 0);
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    if (i % kCheckEvery == 0) throwIfStopped(termination, kStep);
    const PendingEdge& e = edges_[i];
    ++offsets[e.u + 1];
    ++offsets[e.v + 1];
  }
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  // Not value-initialized: the loop below writes every slot, so large roadmaps touch this memory
  // (seconds of page faults) between termination checks rather than all at once.
  const std::unique_ptr<VertexId[]> targets(new VertexId[offsets[n]]);
  const std::unique_ptr<Timestep[]> durations(new Timestep[offsets[n]]);
  {
    std::vector<EdgeId> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      if (i % kCheckEvery == 0) throwIfStopped(termination, kStep);
      const PendingEdge& e = edges_[i];
      targets[fill[e.u]] = e.v;
      durations[fill[e.u]++] = e.duration;
      targets[fill[e.v]] = e.u;
      durations[fill[e.v]++] = e.duration;
    }
  }
  edges_.clear();
  edges_.shrink_to_fit();

  // Sort each row by target and merge duplicates (keep the shortest duration).
  r.offsets_.assign(n + 1, 0);
  r.targets_.reserve(offsets[n]);
  r.sources_.reserve(offsets[n]);
  std::vector<std::uint16_t> merged_durations;
  merged_durations.reserve(offsets[n]);
  std::vector<std::pair<VertexId, Timestep>> row;
  bool unit = true;
  Timestep max_duration = 1;
  for (std::size_t v = 0; v < n; ++v) {
    if (v % kCheckEvery == 0) throwIfStopped(termination, kStep);
    row.clear();
    for (EdgeId e = offsets[v]; e < offsets[v + 1]; ++e) row.emplace_back(targets[e], durations[e]);
    std::sort(row.begin(), row.end());
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0 && row[i].first == row[i - 1].first) continue;  // shortest duplicate came first
      r.targets_.push_back(row[i].first);
      r.sources_.push_back(static_cast<VertexId>(v));
      merged_durations.push_back(static_cast<std::uint16_t>(row[i].second));
      unit = unit && row[i].second == 1;
      max_duration = std::max(max_duration, row[i].second);
    }
    r.offsets_[v + 1] = static_cast<EdgeId>(r.targets_.size());
  }
  if (!unit) r.durations_ = std::move(merged_durations);
  r.max_duration_ = max_duration;
  r.targets_.shrink_to_fit();
  r.sources_.shrink_to_fit();
  r.configs_ = std::move(configs_);

  if (lattice_) {
    r.lattice_ = lattice_;
    r.lattice_x_ = std::move(lattice_x_);
    r.lattice_y_ = std::move(lattice_y_);
    r.row_begin_.assign(lattice_->height + 1, 0);
    for (auto iy : r.lattice_y_) ++r.row_begin_[iy + 1];
    for (int y = 0; y < lattice_->height; ++y) r.row_begin_[y + 1] += r.row_begin_[y];
  }
  return r;
}

}  // namespace mrmp
