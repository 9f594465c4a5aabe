#include "mrmp/viz/scene_builder.hpp"

#include <algorithm>
#include <unordered_map>

#include "mrmp/error.hpp"
#include "mrmp/viz/footprint.hpp"
#include "mrmp/viz/obstacles.hpp"
#include "mrmp/viz/plan_conflicts.hpp"
#include "mrmp/viz/roadmap_drawing.hpp"

namespace mrmp::viz {
namespace {

// The typical edge length of a roadmap too large to draw.
double spacingOf(const Roadmap& r) {
  if (r.lattice()) return r.lattice()->spacing;
  std::vector<double> lengths;
  for (VertexId u = 0; u < r.numVertices() && lengths.size() < 1000; ++u) {
    for (EdgeId e = r.edgesBegin(u); e < r.edgesEnd(u); ++e) {
      const double* a = r.config(u);
      const double* b = r.config(r.target(e));
      lengths.push_back(std::hypot(b[0] - a[0], b[1] - a[1]));
    }
  }
  if (lengths.empty()) return 1.0;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

void checkPath(const Instance& instance, AgentId a, const Path& p) {
  const Agent& ag = instance.agents[a];
  const std::string who = instance.describe(a);
  auto at = [&](std::size_t i) { return who + " at time " + std::to_string(p[i].time); };
  if (p.empty()) throw InputError(who + " has no steps");
  if (p.front().time != 0) throw InputError(who + "'s path does not start at time 0");
  const auto n = ag.roadmap->numVertices();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].vertex >= n) {
      throw InputError(at(i) + ": vertex " + std::to_string(p[i].vertex) + " is not on its " +
                       "roadmap of " + std::to_string(n) + " vertices");
    }
  }
  if (p.front().vertex != ag.start) {
    throw InputError(who + " starts at vertex " + std::to_string(p.front().vertex) +
                     ", not at its start (vertex " + std::to_string(ag.start) + ")");
  }
  if (p.back().vertex != ag.goal) {
    throw InputError(who + " ends at vertex " + std::to_string(p.back().vertex) +
                     ", not at its goal (vertex " + std::to_string(ag.goal) + ")");
  }
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Timestep dt = p[i].time - p[i - 1].time;
    if (p[i].vertex == p[i - 1].vertex) {
      if (dt != 1) {
        throw InputError(at(i - 1) + ": waits " + std::to_string(dt) + " timesteps in one step");
      }
      continue;
    }
    const EdgeId e = ag.roadmap->findEdge(p[i - 1].vertex, p[i].vertex);
    if (e == kNoEdge) {
      throw InputError(at(i - 1) + ": moves from vertex " + std::to_string(p[i - 1].vertex) +
                       " to vertex " + std::to_string(p[i].vertex) +
                       ", which is not an edge of its roadmap");
    }
    if (ag.roadmap->duration(e) != dt) {
      throw InputError(at(i - 1) + ": traverses an edge of duration " +
                       std::to_string(ag.roadmap->duration(e)) + " in " + std::to_string(dt) +
                       " timesteps");
    }
  }
}

class ConfigTable {
 public:
  ConfigTable(const Frame& frame, std::vector<Pose>& configs) : frame_(frame), configs_(configs) {}

  std::uint32_t index(std::uint32_t type, const Roadmap& r, VertexId v) {
    const std::uint64_t key = (std::uint64_t(type) << 32) | v;
    const auto [it, added] = index_.emplace(key, std::uint32_t(configs_.size()));
    if (added) {
      const double* c = r.config(v);
      const Point p = frame_.map(c[0], c[1]);
      configs_.push_back({p.x, p.y, frame_.mapYaw(r.dimension() > 2 ? c[2] : 0.0)});
    }
    return it->second;
  }

 private:
  Frame frame_;
  std::vector<Pose>& configs_;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
};

}  // namespace

SceneInput sceneInput(const ProblemSetting& setting) {
  SceneInput in;
  const ProblemSpec& spec = setting.spec;
  in.title = setting.map && spec.name.empty() ? setting.map->name() : spec.name;
  if (setting.grid) in.title += " (r = " + std::to_string(spec.roadmap.resolution) + ")";
  WorkspaceDrawing ws = workspaceDrawing(setting);
  in.frame = ws.frame;
  in.obstacles = std::move(ws.obstacles);
  for (const RobotType& type : setting.types) {
    in.types.push_back(
        {type.roadmap, type.body, setting.types.size() > 1 ? type.body->name() : std::string()});
  }
  in.edge_check = spec.edge_check;
  return in;
}

SceneInput sceneInput(const Problem& problem) {
  SceneInput in = sceneInput(*problem.setting);
  if (!problem.name.empty() && !problem.setting->grid) in.title = problem.name;
  std::unordered_map<const Roadmap*, std::uint32_t> type_of;
  for (std::uint32_t j = 0; j < in.types.size(); ++j) type_of[in.types[j].roadmap.get()] = j;
  for (const Agent& agent : problem.instance.agents) {
    const auto it = type_of.find(agent.roadmap.get());
    if (it != type_of.end()) {
      in.agent_types.push_back(it->second);
      continue;
    }
    // A roadmap of its own (not one of the setting's types): draw it as a type too.
    type_of[agent.roadmap.get()] = std::uint32_t(in.types.size());
    in.agent_types.push_back(std::uint32_t(in.types.size()));
    in.types.push_back({agent.roadmap, problem.bodies.at(in.agent_types.size() - 1), ""});
  }
  in.instance = &problem.instance;
  in.geometry = problem.geometry.get();
  in.edge_check = problem.edge_check;
  return in;
}

Scene buildScene(const SceneInput& in) {
  Scene scene;
  scene.title = in.title;
  scene.frame = in.frame;
  scene.obstacles = in.obstacles;
  for (const DrawnType& type : in.types) {
    const std::size_t edges = type.roadmap->numEdges() / 2;
    if (edges <= in.max_roadmap_edges) {
      scene.roadmaps.push_back(drawRoadmap(*type.roadmap, in.frame, type.name));
    } else {
      RoadmapDrawing d;
      d.label = type.name;
      d.edges = edges;
      d.spacing = spacingOf(*type.roadmap);
      scene.roadmaps.push_back(std::move(d));
    }
    scene.footprints.push_back(footprintOf(*type.body, in.frame));
  }
  if (in.instance == nullptr || in.solution == nullptr) return scene;

  const Instance& instance = *in.instance;
  const Solution& solution = *in.solution;
  if (solution.size() != instance.size()) {
    throw InputError("the plan has " + std::to_string(solution.size()) + " agents, the problem " +
                     std::to_string(instance.size()));
  }
  ConfigTable table(in.frame, scene.configs);
  for (AgentId a = 0; a < instance.size(); ++a) {
    const Path& p = solution[a];
    checkPath(instance, a, p);
    const std::uint32_t type = in.agent_types.at(a);
    const Roadmap& r = instance.roadmap(a);
    AgentTrack track;
    track.name = instance.describe(a);
    track.footprint = type;
    track.roadmap = type;
    track.start = table.index(type, r, instance.agents[a].start);
    track.goal = table.index(type, r, instance.agents[a].goal);
    for (std::size_t i = 0; i < p.size(); ++i) {
      // Inside a run of waits only its first and last steps are needed.
      const bool first = i == 0 || p[i - 1].vertex != p[i].vertex;
      const bool last = i + 1 == p.size() || p[i + 1].vertex != p[i].vertex;
      if (first || last) track.keys.push_back({table.index(type, r, p[i].vertex), p[i].time});
    }
    scene.horizon = std::max(scene.horizon, p.back().time);
    scene.agents.push_back(std::move(track));
  }
  if (in.geometry != nullptr) {
    ConflictList conflicts =
        listConflicts(instance, solution, *in.geometry, in.edge_check, in.frame, in.max_conflicts);
    scene.conflicts = std::move(conflicts.episodes);
    scene.conflicts_truncated = conflicts.truncated;
  }
  return scene;
}

}  // namespace mrmp::viz
