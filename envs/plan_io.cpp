#include "mrmp/envs/plan_io.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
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

namespace {

/// Checks one JSON plan and turns it into paths; every error names the file, agent and step.
class PlanReader {
 public:
  PlanReader(const Instance& instance, std::string path)
      : instance_(instance), path_(std::move(path)) {}

  Solution read(const nlohmann::json& doc) const {
    if (!doc.is_object() || !doc.contains("agents") || !doc["agents"].is_array()) {
      throw ParseError(path_, 0, "no \"agents\" array");
    }
    const nlohmann::json& agents = doc["agents"];
    if (agents.size() != instance_.size()) {
      throw ParseError(path_, 0,
                       "plan has " + std::to_string(agents.size()) + " agents, the instance " +
                           std::to_string(instance_.size()));
    }
    Solution solution(agents.size());
    for (std::size_t a = 0; a < agents.size(); ++a) solution[a] = readAgent(agents[a], a);
    return solution;
  }

 private:
  [[noreturn]] void fail(std::size_t agent, const std::string& what) const {
    throw ParseError(path_, 0, "agent " + std::to_string(agent) + ": " + what);
  }
  [[noreturn]] void fail(std::size_t agent, std::size_t step, const std::string& what) const {
    fail(agent, "step " + std::to_string(step) + ": " + what);
  }

  /// A JSON value as text for messages ("3.5", "\"7\"", "4294967297"), cut short when long.
  static std::string text(const nlohmann::json& v) {
    const std::string s = v.dump();
    return s.size() > 40 ? s.substr(0, 40) + "..." : s;
  }

  Path readAgent(const nlohmann::json& ag, std::size_t a) const {
    if (!ag.is_object()) fail(a, "expected an object");
    if (ag.contains("id")) {
      const nlohmann::json& id = ag["id"];
      if (!id.is_number_integer() || id.get<long long>() != (long long)a) {
        fail(a,
             "\"id\" is " + text(id) + ", expected " + std::to_string(a) + " (agents in id order)");
      }
    }
    if (!ag.contains("steps") || !ag["steps"].is_array()) fail(a, "no \"steps\" array");
    const nlohmann::json& steps = ag["steps"];
    if (steps.empty()) fail(a, "\"steps\" is empty");
    const std::size_t vertices = instance_.roadmap(AgentId(a)).numVertices();
    Path path;
    long long previous_t = -1;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const nlohmann::json& s = steps[i];
      if (!s.is_object()) fail(a, i, "expected an object with \"t\" and \"v\"");
      for (const char* key : {"t", "v"}) {
        if (!s.contains(key)) fail(a, i, std::string("no \"") + key + "\"");
      }
      const nlohmann::json& tj = s["t"];
      const nlohmann::json& vj = s["v"];
      // Integers only: 3.5, 3.0, "3" and numbers beyond 64 bits are not times or ids.
      if (!tj.is_number_integer()) fail(a, i, "time " + text(tj) + " is not an integer");
      if (!vj.is_number_integer()) fail(a, i, "vertex " + text(vj) + " is not an integer");
      if (tj.is_number_unsigned() && tj.get<std::uint64_t>() > std::uint64_t(kMaxTime)) {
        fail(a, i, "time " + text(tj) + " is beyond " + std::to_string(kMaxTime));
      }
      const long long t = tj.get<long long>();
      if (t < 0) fail(a, i, "time " + text(tj) + " is negative");
      if (t > kMaxTime) fail(a, i, "time " + text(tj) + " is beyond " + std::to_string(kMaxTime));
      if (i == 0 && t != 0) fail(a, i, "the first step must be at time 0, not " + text(tj));
      if (t <= previous_t) {
        fail(a, i,
             "time " + text(tj) + " does not follow time " + std::to_string(previous_t) +
                 " (times must increase)");
      }
      previous_t = t;
      // -1: inside a multi-timestep edge (savePlan); any other id must be a roadmap vertex.
      const bool in_edge = !vj.is_number_unsigned() && vj.get<long long>() == -1;
      if (in_edge) {
        if (i == 0 || i + 1 == steps.size()) {
          fail(a, i, "vertex -1 (inside an edge) cannot be the first or the last step");
        }
        continue;
      }
      const bool negative = !vj.is_number_unsigned() && vj.get<long long>() < 0;
      if (negative || vj.get<std::uint64_t>() >= vertices) {
        fail(a, i,
             "vertex " + text(vj) + " is not one of the roadmap's " + std::to_string(vertices) +
                 " vertices");
      }
      path.push_back(PathStep{VertexId(vj.get<std::uint64_t>()), Timestep(t)});
    }
    return path;
  }

  /// Latest time a step may have (well inside Timestep).
  static constexpr long long kMaxTime = 100000000;

  const Instance& instance_;
  std::string path_;
};

}  // namespace

Solution loadPlan(const Instance& instance, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double's range (1e3000).
    throw ParseError(path, 0, std::string("malformed JSON: ") + e.what());
  }
  return PlanReader(instance, path).read(doc);
}

}  // namespace mrmp
