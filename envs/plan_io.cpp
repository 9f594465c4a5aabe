#include "envs/plan_io.hpp"

#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrmp/error.hpp"

namespace mrmp {

void savePlan(const Instance& instance, const Solution& solution, const std::string& path) {
  using nlohmann::json;
  json agents = json::array();
  std::vector<Place> states, motions;
  for (AgentId a = 0; a < solution.size(); ++a) {
    const Roadmap& r = instance.roadmap(a);
    const Path& p = solution[a];
    const Timestep end = arrivalTime(p);
    expandPath(r, p, end, states, motions);
    json steps = json::array();
    std::vector<double> c(r.dimension());
    for (Timestep t = 0; t <= end; ++t) {
      const Place& s = states[t];
      if (s.atVertex()) {
        std::copy(r.config(s.vertex), r.config(s.vertex) + r.dimension(), c.begin());
      } else {
        r.interpolate(s.edge, double(s.step) / r.duration(s.edge), c.data());
      }
      json step = {{"t", t}, {"v", s.atVertex() ? long(s.vertex) : -1L}, {"x", c[0]}, {"y", c[1]}};
      if (r.dimension() > 2) step["yaw"] = c[2];
      steps.push_back(std::move(step));
    }
    const Agent& ag = instance.agents[a];
    agents.push_back({{"id", a},
                      {"start", ag.start},
                      {"goal", ag.goal},
                      {"cost", end},
                      {"steps", std::move(steps)}});
  }
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the plan");
  out << json{{"agents", std::move(agents)}}.dump(1) << "\n";
  if (!out) throw InputError(path + ": cannot write the plan");
}

Solution loadPlan(const Instance& instance, const std::string& path) {
  using nlohmann::json;
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ParseError(path, 0, std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("agents") || !doc["agents"].is_array()) {
    throw ParseError(path, 0, "no \"agents\" array");
  }
  const json& agents = doc["agents"];
  if (agents.size() != instance.size()) {
    throw ParseError(path, 0,
                     "plan has " + std::to_string(agents.size()) +
                         " agents, the "
                         "instance " +
                         std::to_string(instance.size()));
  }
  Solution solution(agents.size());
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const json& ag = agents[a];
    if (!ag.is_object() || !ag.contains("steps") || !ag["steps"].is_array()) {
      throw ParseError(path, 0, "agent " + std::to_string(a) + " has no \"steps\" array");
    }
    for (const json& s : ag["steps"]) {
      if (!s.is_object() || !s.contains("t") || !s.contains("v") || !s["t"].is_number_integer() ||
          !s["v"].is_number_integer()) {
        throw ParseError(path, 0, "agent " + std::to_string(a) + ": a step lacks integer t and v");
      }
      const long v = s["v"].get<long>();
      if (v < 0) continue;
      const long t = s["t"].get<long>();
      if (t < 0 || t > 100000000L)
        throw ParseError(path, 0, "agent " + std::to_string(a) + ": bad time");
      solution[a].push_back(PathStep{VertexId(v), Timestep(t)});
    }
  }
  return solution;
}

}  // namespace mrmp
