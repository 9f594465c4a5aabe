#pragma once
/// \file
/// Saving and loading roadmaps in mrmp's own exact text format and in GraphML.
///
/// The roadmap text format (version 1), one record per line, fields separated by one space:
///
///     mrmp-roadmap 1
///     space <R2|SE2> <dimension>
///     vertices <n>
///     edges <m>                          (undirected edges)
///     lattice none | lattice <width> <height> <origin_x> <origin_y> <spacing>
///     v <x> <y> [<yaw>] [<ix> <iy>]      (n lines, vertex 0 first; ix iy only with a lattice)
///     e <u> <v> <duration>               (m lines, each undirected edge once, u < v)
///
/// Doubles are written in the shortest form that reads back to the same value, so a saved
/// roadmap loads bit-for-bit equal (configurations, edges, durations, lattice description and
/// lattice coordinates).

#include <string>

#include "mrmp/roadmap.hpp"

namespace mrmp {

/// Writes `roadmap` to `path` in the format above. Throws InputError when the file cannot be
/// written.
void saveRoadmap(const Roadmap& roadmap, const std::string& path);

/// Reads a roadmap written by saveRoadmap. Throws ParseError(path, line, ...) for a missing or
/// unreadable file (line 0), a wrong header or version, bad or inconsistent counts, bad numbers,
/// vertices out of lattice order, edges to unknown vertices, self-loops, duplicate edges, bad
/// durations, a truncated file or trailing content.
Roadmap loadRoadmap(const std::string& path);

/// Writes `roadmap` as a GraphML undirected graph: graph data space (R2 or SE2) and, for lattice
/// roadmaps, lattice_width, lattice_height, lattice_origin_x, lattice_origin_y, lattice_spacing;
/// nodes "n<id>" in vertex order with data x, y (and yaw for SE2; ix, iy for lattice roadmaps);
/// each undirected edge once with data duration. Doubles are written exactly as in the text
/// format, so loadGraphMl reads back the same roadmap. Throws InputError for a non-finite
/// coordinate and when the file cannot be written.
void exportGraphMl(const Roadmap& roadmap, const std::string& path);

/// Reads a GraphML roadmap: the file exportGraphMl writes, or another tool's undirected GraphML
/// graph whose keys (matched by attr.name) give nodes x and y (and yaw: SE2) and edges a
/// duration (default 1, or the key's <default>); other data is ignored. Vertices are numbered in
/// node order. A lattice needs all five lattice_* graph values and ix, iy on every node, in
/// row-major order. Throws ParseError(path, line, ...) for malformed XML, a root other than
/// <graphml>, no or several <graph>s, a directed graph or edge, nested graphs, undeclared data
/// keys, duplicate node ids, missing or non-finite coordinates, edges to unknown nodes,
/// self-loops, duplicate edges and durations outside [1, 65535].
Roadmap loadGraphMl(const std::string& path);

/// Reads a roadmap file in either format, told apart by its first character ('<': GraphML).
Roadmap loadRoadmapFile(const std::string& path);

}  // namespace mrmp
