// `mrmp render`: a plan as an HTML animation or an SVG picture, or a map's roadmap.

#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/problem_options.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/plan_io.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/error.hpp"
#include "mrmp/viz/html_animation.hpp"
#include "mrmp/viz/scene_builder.hpp"
#include "mrmp/viz/svg_scene.hpp"

namespace mrmp::cli {
namespace {

// Roadmaps with more undirected edges than this are left out of pictures (about 50 MB of SVG).
constexpr std::size_t kMaxDrawnEdges = 2'000'000;
// Conflict episodes listed on the page at most; more are counted as "+".
constexpr std::size_t kMaxConflicts = 10000;
// Conflicts printed by the command.
constexpr std::size_t kPrintedConflicts = 10;

struct RenderOptions {
  ProblemOptions problem;
  std::string plan;
  std::string out;
  std::string svg;
  double time = 0.0;
  double speed = 0.0;
  bool roadmap_only = false;
  CLI::Option* time_option = nullptr;
  CLI::Option* speed_option = nullptr;
};

void writeFile(const std::string& file, const std::string& what,
               const std::function<void(std::ostream&)>& write) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file + ": cannot write the " + what);
  write(out);
  out.flush();
  if (!out) throw InputError(file + ": cannot write the " + what);
}

// The scene of `solution` on `problem`; a plan that does not fit names the plan file.
viz::Scene planScene(const Problem& problem, const Solution& solution,
                     const std::string& plan_file) {
  viz::SceneInput input = viz::sceneInput(problem);
  input.solution = &solution;
  input.max_conflicts = kMaxConflicts;
  input.max_roadmap_edges = kMaxDrawnEdges;
  try {
    return viz::buildScene(input);
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(plan_file + ": " + e.what());
  }
}

viz::Scene roadmapScene(const RenderOptions& o) {
  const GridOptions& g = o.problem.grid;
  auto given = [](const CLI::Option* option) { return option != nullptr && option->count() > 0; };
  if (!o.plan.empty()) throw InputError("--plan does not apply to --roadmap-only");
  if (given(o.time_option)) throw InputError("--time needs a plan (not --roadmap-only)");
  viz::SceneInput input;
  if (!o.problem.problem.empty()) {
    // The roadmaps only: the setting, without the conflict tables a whole problem builds.
    for (const CLI::Option* option :
         {g.map_option, g.scen_option, g.agents_option, g.resolution_option, g.footprint_option}) {
      if (given(option)) {
        throw InputError(option->get_name() +
                         " does not apply to --problem (the problem file "
                         "decides it)");
      }
    }
    std::shared_ptr<const ProblemSetting> setting;
    try {
      BuildOptions build;
      build.budget = BuildBudget::forVertices(g.max_vertices);
      setting = buildSetting(parseProblemFile(o.problem.problem), build);
    } catch (const BudgetError& e) {
      throw InputError(budgetMessage(e));
    }
    input = viz::sceneInput(*setting);
    input.max_roadmap_edges = kMaxDrawnEdges;
    return viz::buildScene(input);
  }
  if (g.map.empty()) throw InputError("give --map FILE (or --problem FILE) to draw a roadmap");
  if (given(g.scen_option) || given(g.agents_option)) {
    throw InputError("--scen and --agents do not apply to --roadmap-only");
  }
  std::shared_ptr<const ProblemSetting> setting;
  try {
    auto map = std::make_shared<const GridMap>(loadMovingAiMap(g.map));
    BuildOptions build;
    build.budget = g.settings().budget;
    setting = buildSetting(movingAiSpec(std::move(map), g.map, Scenario{}, 0, g.settings()), build);
  } catch (const BudgetError& e) {
    throw InputError(budgetMessage(e));
  }
  input = viz::sceneInput(*setting);
  input.max_roadmap_edges = kMaxDrawnEdges;
  return viz::buildScene(input);
}

void writeOutputs(const RenderOptions& o, const viz::Scene& scene) {
  if (!o.out.empty()) {
    viz::HtmlOptions html;
    html.speed = o.speed;
    writeFile(o.out, "animation",
              [&](std::ostream& out) { viz::writeHtmlAnimation(out, scene, html); });
  }
  if (!o.svg.empty()) {
    viz::SvgOptions svg;
    svg.time = o.time;
    writeFile(o.svg, "picture", [&](std::ostream& out) { viz::writeSvg(out, scene, svg); });
  }
}

int run(const RenderOptions& o) {
  if (o.out.empty() && o.svg.empty()) {
    throw InputError("render: give --out FILE.html (animation) and/or --svg FILE.svg (picture)");
  }
  if (o.time_option->count() > 0 && o.svg.empty()) {
    throw InputError("--time applies to --svg (the picture at that time)");
  }
  const std::string files = o.out + (!o.out.empty() && !o.svg.empty() ? " and " : "") + o.svg;
  if (o.roadmap_only) {
    const viz::Scene scene = roadmapScene(o);
    writeOutputs(o, scene);
    std::size_t edges = 0;
    for (const viz::RoadmapDrawing& r : scene.roadmaps) edges += r.edges;
    std::cout << "wrote " << files << ": " << scene.roadmaps.size()
              << (scene.roadmaps.size() == 1 ? " roadmap, " : " roadmaps, ") << edges << " edges\n";
    return kExitOk;
  }
  if (o.plan.empty()) throw InputError("render: --plan is required (or --roadmap-only)");
  const Problem problem = loadProblem(o.problem);
  const Solution solution = loadPlan(problem.instance, o.plan);
  const viz::Scene scene = planScene(problem, solution, o.plan);
  if (o.time_option->count() > 0 && o.time > scene.horizon) {
    std::ostringstream s;
    s << "--time " << o.time << " is beyond the plan's last timestep " << scene.horizon
      << " (give 0 to " << scene.horizon << ")";
    throw InputError(s.str());
  }
  writeOutputs(o, scene);
  const std::size_t c = scene.conflicts.size();
  std::cout << "wrote " << files << ": " << scene.agents.size() << " agents, " << scene.horizon
            << " timesteps, " << c << (scene.conflicts_truncated ? "+" : "")
            << (c == 1 ? " conflict\n" : " conflicts\n");
  for (std::size_t i = 0; i < c && i < kPrintedConflicts; ++i) {
    std::cout << "conflict: " << viz::describe(scene, scene.conflicts[i]) << "\n";
  }
  if (c > kPrintedConflicts) std::cout << "... and " << c - kPrintedConflicts << " more\n";
  return kExitOk;
}

}  // namespace

void writePlanAnimation(const Problem& problem, const Solution& solution,
                        const std::string& html_file) {
  const viz::Scene scene = planScene(problem, solution, "the plan");
  writeFile(html_file, "animation",
            [&](std::ostream& out) { viz::writeHtmlAnimation(out, scene); });
}

Command addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Draw a plan (HTML animation, SVG picture) or a roadmap on its map or workspace");
  addProblemOptions(*sub, o->problem);
  sub->add_option("--plan", o->plan, "Plan file (JSON, as written by solve --plan-out)")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", o->out,
                  "Write the animation here: one HTML file, no network or other files needed");
  sub->add_option("--svg", o->svg, "Write a picture (SVG) at --time here");
  o->time_option =
      sub->add_option("--time", o->time, "Time of the --svg picture, in timesteps (default 0)")
          ->check(numberIn(0.0, 1e9));
  o->speed_option =
      sub->add_option("--speed", o->speed,
                      "Playback speed, timesteps per second (default: the plan in about 15 s)")
          ->check(numberIn(0.0, 1e6, true));
  sub->add_flag("--roadmap-only", o->roadmap_only,
                "Draw the map and its roadmap (no plan): --map with --resolution, or --problem");
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
