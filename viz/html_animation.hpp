#pragma once
/// \file
/// A plan animation as one self-contained HTML page.

#include <cstddef>
#include <ostream>

#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// What writeHtmlAnimation draws.
struct HtmlOptions {
  /// Timesteps per second when playing; 0 picks a speed that plays the plan in about 15 s.
  double speed = 0.0;
  /// Roadmap vertices are drawn as dots up to this many per roadmap (edges always).
  std::size_t max_vertex_dots = 20000;
};

/// Writes an HTML page that animates `scene`, needing no network and no other file: the static
/// layers as inline SVG (obstacles, roadmaps, starts and goals), the plan as compact JSON (one
/// shared configuration table, per agent its keyframes' configuration indices and time steps)
/// and a script that draws the agents' outlines to scale (with a dot of a few pixels under each,
/// so that agents stay visible on large maps), one colour each, agent ids on hover, trails
/// (painted incrementally on a canvas: a frame costs the same however long they are), and every
/// conflict ringed in red while it happens (showsConflict), listed and marked on the time line.
/// Controls: play/pause, step, speed, a time slider, layers on and off; wheel to zoom, drag to pan.
/// Scripts can drive it through `window.mrmp` (seek, play, drawn, conflicts, errors, benchmark; see
/// viz/animation.js); script errors are collected in `window.mrmpErrors` and shown on the page.
void writeHtmlAnimation(std::ostream& out, const Scene& scene, const HtmlOptions& options = {});

}  // namespace mrmp::viz
