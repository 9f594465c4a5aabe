#pragma once
/// \file
/// Roadmap: the graph every solver plans on.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "mrmp/ids.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// How a roadmap's configurations are read and interpolated.
enum class ConfigSpace : std::uint8_t {
  R2,   ///< (x, y); linear interpolation.
  SE2,  ///< (x, y, yaw); linear in x, y and along the shorter arc in yaw.
};

/// Number of doubles in one configuration of `space`.
int configDimension(ConfigSpace space);

/// Describes a roadmap whose vertices sit on a regular axis-aligned lattice.
///
/// Lattice point (ix, iy) has world position (origin_x + ix * spacing, origin_y + iy * spacing).
/// Lattice-aware code (stencil conflict checkers) uses it; everything else ignores it.
struct LatticeInfo {
  int width = 0;          ///< lattice points along x
  int height = 0;         ///< lattice points along y
  double origin_x = 0.0;  ///< world x of lattice column 0
  double origin_y = 0.0;  ///< world y of lattice row 0
  double spacing = 1.0;   ///< distance between neighbouring lattice points
};

/// A symmetric directed graph with integer edge durations and a configuration per vertex.
///
/// Vertices are 0..numVertices()-1; the out-edges of v are the contiguous ids
/// edgesBegin(v)..edgesEnd(v)-1 (compressed sparse rows). Every edge u->v has a twin v->u
/// of the same duration. Waiting at a vertex is always allowed and is not an edge.
/// Build one with RoadmapBuilder; a Roadmap is immutable afterwards.
class Roadmap {
 public:
  Roadmap() = default;

  /// Configuration space of the vertices.
  ConfigSpace space() const noexcept { return space_; }
  /// Doubles per configuration.
  int dimension() const noexcept { return dim_; }
  /// Number of vertices.
  std::size_t numVertices() const noexcept { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  /// Number of directed edges (twice the number of undirected ones).
  std::size_t numEdges() const noexcept { return targets_.size(); }

  /// First out-edge of v.
  EdgeId edgesBegin(VertexId v) const noexcept { return offsets_[v]; }
  /// One past the last out-edge of v.
  EdgeId edgesEnd(VertexId v) const noexcept { return offsets_[v + 1]; }
  /// Out-degree of v.
  std::size_t degree(VertexId v) const noexcept { return offsets_[v + 1] - offsets_[v]; }
  /// Tail of edge e.
  VertexId source(EdgeId e) const noexcept { return sources_[e]; }
  /// Head of edge e.
  VertexId target(EdgeId e) const noexcept { return targets_[e]; }
  /// Duration of edge e in timesteps (>= 1).
  Timestep duration(EdgeId e) const noexcept {
    return durations_.empty() ? 1 : static_cast<Timestep>(durations_[e]);
  }
  /// Whether every edge lasts one timestep.
  bool unitDurations() const noexcept { return durations_.empty(); }
  /// Longest edge duration (1 for an empty roadmap).
  Timestep maxDuration() const noexcept { return max_duration_; }
  /// The edge from u to v, or kNoEdge.
  EdgeId findEdge(VertexId u, VertexId v) const noexcept;
  /// The twin v->u of edge u->v.
  EdgeId reverse(EdgeId e) const noexcept { return findEdge(targets_[e], sources_[e]); }

  /// Configuration of v (dimension() doubles).
  const double* config(VertexId v) const noexcept { return &configs_[std::size_t(v) * dim_]; }
  /// Writes the configuration at fraction s in [0, 1] along edge e into out (dimension() doubles).
  void interpolate(EdgeId e, double s, double* out) const noexcept;
  /// Writes the configuration at fraction s between configurations a and b.
  void interpolate(const double* a, const double* b, double s, double* out) const noexcept;

  /// Lattice description, when the vertices lie on a lattice.
  const std::optional<LatticeInfo>& lattice() const noexcept { return lattice_; }
  /// Lattice column of v (lattice roadmaps only).
  std::int32_t latticeX(VertexId v) const noexcept { return lattice_x_[v]; }
  /// Lattice row of v (lattice roadmaps only).
  std::int32_t latticeY(VertexId v) const noexcept { return lattice_y_[v]; }
  /// The vertex at lattice point (ix, iy), or kNoVertex (lattice roadmaps only).
  VertexId latticeVertex(std::int32_t ix, std::int32_t iy) const noexcept;

  /// Bytes held by this roadmap.
  std::size_t memoryBytes() const noexcept;

 private:
  friend class RoadmapBuilder;

  ConfigSpace space_ = ConfigSpace::R2;
  int dim_ = 2;
  Timestep max_duration_ = 1;
  std::vector<EdgeId> offsets_;
  std::vector<VertexId> sources_;
  std::vector<VertexId> targets_;
  std::vector<std::uint16_t> durations_;  // empty: every edge lasts 1
  std::vector<double> configs_;
  std::optional<LatticeInfo> lattice_;
  std::vector<std::int32_t> lattice_x_;
  std::vector<std::int32_t> lattice_y_;
  std::vector<VertexId> row_begin_;  // lattice rows: first vertex of each row (vertices row-major)
};

/// The connected component of every vertex of `roadmap` (components numbered from 0 in order of
/// their smallest vertex). Throws Interrupted (mrmp/error.hpp) when `termination` (may be null;
/// checked every 65536 vertices) says stop.
std::vector<std::uint32_t> connectedComponents(const Roadmap& roadmap,
                                               const Termination* termination = nullptr);

/// Collects vertices and undirected edges, then produces an immutable Roadmap.
class RoadmapBuilder {
 public:
  /// Starts an empty roadmap in `space`.
  explicit RoadmapBuilder(ConfigSpace space);

  /// Reserves room for `vertices` vertices and `edges` undirected edges.
  void reserve(std::size_t vertices, std::size_t edges);
  /// Adds a vertex with configuration `config` (configDimension(space) doubles).
  VertexId addVertex(const double* config);
  /// Adds a vertex of a lattice roadmap at lattice point (ix, iy) with configuration `config`.
  /// Lattice vertices must be added in row-major order (iy, then ix, increasing).
  VertexId addLatticeVertex(std::int32_t ix, std::int32_t iy, const double* config);
  /// Adds the undirected edge {u, v} of `duration` >= 1 timesteps (both directions).
  /// Throws std::invalid_argument for a self-loop, an unknown vertex or a bad duration.
  void addEdge(VertexId u, VertexId v, Timestep duration = 1);
  /// Declares the roadmap a lattice roadmap; vertices must then come from addLatticeVertex.
  void setLattice(const LatticeInfo& info);
  /// Number of vertices added so far.
  std::size_t numVertices() const noexcept { return configs_.size() / dim_; }

  /// Builds the roadmap. Duplicate edges are merged (keeping the shortest duration). Throws
  /// Interrupted (mrmp/error.hpp) when `termination` (may be null; checked every 65536 vertices
  /// or edges) says stop: on large roadmaps this takes seconds.
  Roadmap build(const Termination* termination = nullptr) &&;

 private:
  struct PendingEdge {
    VertexId u, v;
    Timestep duration;
  };
  ConfigSpace space_;
  int dim_;
  std::vector<double> configs_;
  std::vector<PendingEdge> edges_;
  std::optional<LatticeInfo> lattice_;
  std::vector<std::int32_t> lattice_x_;
  std::vector<std::int32_t> lattice_y_;
};

}  // namespace mrmp
