#include "mrmp/envs/plan_formats.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

#include "mrmp/envs/plan_io.hpp"
#include "mrmp/error.hpp"

namespace mrmp {
namespace {

/// A position in the formats' integer coordinates: column x and row y of the lattice.
struct Point {
  long long x = 0;
  long long y = 0;
};

/// Why the instance's roadmaps cannot be written in these formats, or empty when they can.
std::string notAGrid(const Instance& instance) {
  for (AgentId a = 0; a < instance.size(); ++a) {
    const Roadmap& r = instance.roadmap(a);
    if (!r.lattice() || !r.unitDurations()) {
      return "the paths and visualizer formats need grid roadmaps (a lattice with one-timestep "
             "edges, as MovingAI maps give); " +
             instance.describe(a) + "'s roadmap is not one";
    }
  }
  return {};
}

/// Each agent's vertex at every time 0..horizon(a).
std::vector<VertexId> vertexTimeline(const Roadmap& roadmap, const Path& path, Timestep horizon) {
  std::vector<Place> states, motions;
  expandPath(roadmap, path, horizon, states, motions);
  std::vector<VertexId> out(states.size());
  for (std::size_t t = 0; t < states.size(); ++t) out[t] = states[t].vertex;
  return out;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text).flush()) throw InputError(path + ": cannot write the plan");
}

std::string xy(const Roadmap& r, VertexId v) {
  return "(" + std::to_string(r.latticeX(v)) + "," + std::to_string(r.latticeY(v)) + "),";
}

/// Reads one line's tokens; every failure is a ParseError at that line.
class Scanner {
 public:
  Scanner(const std::string& file, int line, std::string_view text)
      : file_(file), line_(line), s_(text) {}

  void skipSpaces() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool done() {
    skipSpaces();
    return i_ == s_.size();
  }
  bool eat(std::string_view token) {
    skipSpaces();
    if (s_.substr(i_, token.size()) != token) return false;
    i_ += token.size();
    return true;
  }
  void expect(std::string_view token, const std::string& usage) {
    if (!eat(token)) fail("expected " + usage);
  }
  /// A plain decimal number: digits only (no sign, at most 9 of them).
  long long number(const char* what) {
    skipSpaces();
    std::size_t j = i_;
    while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
    if (j == i_)
      fail(std::string("expected ") + what + " (a non-negative integer) at '" + rest() + "'");
    if (j - i_ > 9)
      fail(std::string(what) + " " + std::string(s_.substr(i_, j - i_)) + " is too large");
    long long v = 0;
    for (; i_ < j; ++i_) v = v * 10 + (s_[i_] - '0');
    return v;
  }
  /// `(a,b)`, and with `orientation` an optional `,X_PLUS`-like third field that is skipped.
  Point pair(bool row_first, bool orientation) {
    expect("(", row_first ? "'(row,col)'" : "'(x,y)'");
    Point p;
    long long& first = row_first ? p.y : p.x;
    long long& second = row_first ? p.x : p.y;
    first = number(row_first ? "row" : "x");
    expect(",", row_first ? "',' in '(row,col)'" : "',' in '(x,y)'");
    second = number(row_first ? "column" : "y");
    if (orientation && eat(",")) {
      skipSpaces();
      while (i_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) {
        ++i_;
      }
    }
    expect(")", row_first ? "')' closing '(row,col)'" : "')' closing '(x,y)'");
    return p;
  }
  std::string rest() const {
    const std::string r(s_.substr(i_, 20));
    return i_ + 20 < s_.size() ? r + "..." : r;
  }
  [[noreturn]] void fail(const std::string& what) const { throw ParseError(file_, line_, what); }

 private:
  const std::string& file_;
  int line_;
  std::string_view s_;
  std::size_t i_ = 0;
};

/// The roadmap vertex at `p` for agent `a`, or a ParseError at the scanner's line.
VertexId vertexAt(const Instance& instance, AgentId a, const Point& p, const Scanner& sc,
                  bool row_first) {
  const Roadmap& r = instance.roadmap(a);
  const LatticeInfo& info = *r.lattice();
  const std::string shown = row_first ? "(" + std::to_string(p.y) + "," + std::to_string(p.x) + ")"
                                      : "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
  if (p.x >= info.width || p.y >= info.height) {
    sc.fail(instance.describe(a) + ": " + shown + " is off the grid (" +
            std::to_string(info.height) + " rows, " + std::to_string(info.width) + " columns)");
  }
  const VertexId v = r.latticeVertex(std::int32_t(p.x), std::int32_t(p.y));
  if (v == kNoVertex) {
    sc.fail(instance.describe(a) + ": " + shown +
            " is not a roadmap vertex (a blocked cell, or one without a free neighbour)");
  }
  return v;
}

/// Lines of a file, with '\r' removed; a ParseError when it cannot be opened.
std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  if (in.bad()) throw ParseError(path, 0, "read error");
  return lines;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

/// A path visiting `vertices` at times 0, 1, 2...
Path pathOf(const std::vector<VertexId>& vertices) {
  Path p;
  p.reserve(vertices.size());
  for (std::size_t t = 0; t < vertices.size(); ++t) p.push_back({vertices[t], Timestep(t)});
  return p;
}

std::string stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

/// The positions of a `starts=`/`goals=` value, checked against the instance.
void checkEnds(const Instance& instance, const std::string& file, int line, const std::string& key,
               std::string_view value) {
  Scanner sc(file, line, value);
  for (AgentId a = 0; a < instance.size(); ++a) {
    if (sc.done()) {
      sc.fail(key + "= lists " + std::to_string(a) + " positions, the instance has " +
              std::to_string(instance.size()) + " agents");
    }
    const VertexId v = vertexAt(instance, a, sc.pair(false, true), sc, false);
    sc.eat(",");
    const Agent& ag = instance.agents[a];
    const VertexId expected = key == "starts" ? ag.start : ag.goal;
    if (v != expected) {
      const Roadmap& r = instance.roadmap(a);
      sc.fail(key + "=: " + instance.describe(a) + " is at (" + std::to_string(r.latticeX(v)) +
              "," + std::to_string(r.latticeY(v)) + "), the instance's " +
              (key == "starts" ? "start" : "goal") + " is (" +
              std::to_string(r.latticeX(expected)) + "," + std::to_string(r.latticeY(expected)) +
              ")");
    }
  }
  if (!sc.done())
    sc.fail(key + "= lists more positions than the instance's " + std::to_string(instance.size()) +
            " agents");
}

}  // namespace

const char* toString(PlanFormat format) {
  switch (format) {
    case PlanFormat::Json:
      return "json";
    case PlanFormat::Paths:
      return "paths";
    case PlanFormat::Visualizer:
      return "visualizer";
  }
  return "json";
}

PlanFormat parsePlanFormat(const std::string& name) {
  for (const PlanFormat f : {PlanFormat::Json, PlanFormat::Paths, PlanFormat::Visualizer}) {
    if (name == toString(f)) return f;
  }
  throw InputError("unknown plan format '" + name + "' (expected json, paths or visualizer)");
}

PlanFormat detectPlanFormat(const std::string& path) {
  const std::vector<std::string> lines = readLines(path);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string_view s = lines[i];
    if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);  // a UTF-8 byte order mark
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;
    s.remove_prefix(first);
    if (s[0] == '{') return PlanFormat::Json;
    if (s.substr(0, 6) == "Agent ") return PlanFormat::Paths;
    std::size_t j = 0;
    while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
    if (j > 0 && j < s.size() && (s[j] == '=' || s.substr(j, 2) == ":(")) {
      return PlanFormat::Visualizer;
    }
    throw ParseError(path, int(i) + 1,
                     "unknown plan format: expected JSON ('{'), CBSH2-RTC/EECBS paths ('Agent 0: "
                     "(row,col)->...') or a mapf-visualizer result ('agents=...' or "
                     "'0:(x,y),...'); --plan-format names it");
  }
  throw ParseError(path, 0, "empty plan file");
}

void savePathsPlan(const Instance& instance, const Solution& solution, const std::string& path) {
  if (const std::string why = notAGrid(instance); !why.empty()) {
    throw InputError(path + ": " + why);
  }
  std::string out;
  for (AgentId a = 0; a < solution.size(); ++a) {
    const Roadmap& r = instance.roadmap(a);
    out += "Agent " + std::to_string(a) + ": ";
    for (const VertexId v : vertexTimeline(r, solution[a], arrivalTime(solution[a]))) {
      out += "(" + std::to_string(r.latticeY(v)) + "," + std::to_string(r.latticeX(v)) + ")->";
    }
    out += "\n";
  }
  writeFile(path, out);
}

void saveVisualizerPlan(const Instance& instance, const Solution& solution,
                        const PlanFileContext& context, const std::string& path) {
  if (const std::string why = notAGrid(instance); !why.empty()) {
    throw InputError(path + ": " + why);
  }
  const Timestep horizon = makespan(solution);
  std::vector<std::vector<VertexId>> at(solution.size());
  for (AgentId a = 0; a < solution.size(); ++a) {
    at[a] = vertexTimeline(instance.roadmap(a), solution[a], horizon);
  }
  char ms[32];
  std::snprintf(ms, sizeof ms, "%.3f", context.comp_time_ms);
  std::string out = "agents=" + std::to_string(solution.size()) + "\n";
  out += "map_file=" + std::filesystem::path(context.map_file).filename().string() + "\n";
  out += "solver=" + context.solver + "\nsolved=1\n";
  out += "soc=" + std::to_string(sumOfCosts(solution)) + "\n";
  out += "makespan=" + std::to_string(horizon) + "\n";
  out += "comp_time=" + std::string(ms) + "\n";
  if (context.resolution > 1) out += "resolution=" + std::to_string(context.resolution) + "\n";
  out += "starts=";
  for (AgentId a = 0; a < solution.size(); ++a) {
    out += xy(instance.roadmap(a), instance.agents[a].start);
  }
  out += "\ngoals=";
  for (AgentId a = 0; a < solution.size(); ++a) {
    out += xy(instance.roadmap(a), instance.agents[a].goal);
  }
  out += "\nsolution=\n";
  for (Timestep t = 0; t <= horizon; ++t) {
    out += std::to_string(t) + ":";
    for (AgentId a = 0; a < solution.size(); ++a) out += xy(instance.roadmap(a), at[a][t]);
    out += "\n";
  }
  writeFile(path, out);
}

Solution loadPathsPlan(const Instance& instance, const std::string& path) {
  if (const std::string why = notAGrid(instance); !why.empty()) throw ParseError(path, 0, why);
  const std::vector<std::string> lines = readLines(path);
  std::vector<int> line_of(instance.size(), 0);
  Solution solution(instance.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (blank(lines[i])) continue;
    const int line = int(i) + 1;
    Scanner sc(path, line, lines[i]);
    sc.expect("Agent", "'Agent <id>: (row,col)->(row,col)->...'");
    const long long id = sc.number("agent id");
    if (id >= (long long)instance.size()) {
      sc.fail("agent " + std::to_string(id) + " is not one of the instance's " +
              std::to_string(instance.size()) + " agents");
    }
    const AgentId a = AgentId(id);
    if (line_of[a] != 0) {
      sc.fail("a second line for agent " + std::to_string(a) + " (the first is line " +
              std::to_string(line_of[a]) + ")");
    }
    line_of[a] = line;
    sc.expect(":", "':' after 'Agent " + std::to_string(a) + "'");
    std::vector<VertexId> vertices;
    while (!sc.done()) {
      vertices.push_back(vertexAt(instance, a, sc.pair(true, false), sc, true));
      if (!sc.eat("->") && !sc.done())
        sc.fail("expected '->' between positions at '" + sc.rest() + "'");
    }
    if (vertices.empty()) sc.fail("agent " + std::to_string(a) + " has no positions");
    solution[a] = pathOf(vertices);
  }
  for (AgentId a = 0; a < instance.size(); ++a) {
    if (line_of[a] == 0) {
      throw ParseError(path, 0,
                       "no line for agent " + std::to_string(a) + " (the instance has " +
                           std::to_string(instance.size()) + " agents)");
    }
  }
  return solution;
}

Solution loadVisualizerPlan(const Instance& instance, const std::string& path,
                            const PlanFileContext& context) {
  if (const std::string why = notAGrid(instance); !why.empty()) throw ParseError(path, 0, why);
  const std::vector<std::string> lines = readLines(path);
  std::vector<std::vector<VertexId>> at(instance.size());
  long long next_t = 0;
  bool in_solution = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& text = lines[i];
    if (blank(text)) continue;
    const int line = int(i) + 1;
    Scanner sc(path, line, text);
    const std::size_t eq = text.find('=');
    const std::size_t colon = text.find(":(");
    if (!in_solution && eq != std::string::npos && (colon == std::string::npos || eq < colon)) {
      const std::string key = text.substr(0, eq);
      const std::string value = text.substr(eq + 1);
      if (key == "solution") {
        in_solution = true;
      } else if (key == "agents") {
        if (value != std::to_string(instance.size())) {
          sc.fail("agents=" + value + ", the instance has " + std::to_string(instance.size()) +
                  " agents");
        }
      } else if (key == "solved") {
        if (value != "1") sc.fail("solved=" + value + ": the file holds no plan");
      } else if (key == "map_file") {
        if (!context.map_file.empty() && !value.empty() && stem(value) != stem(context.map_file)) {
          sc.fail("map_file=" + value + " names another map than " + context.map_file);
        }
      } else if (key == "resolution") {
        if (value != std::to_string(context.resolution)) {
          sc.fail("resolution=" + value + ", the instance is at resolution " +
                  std::to_string(context.resolution));
        }
      } else if (key == "starts" || key == "goals") {
        checkEnds(instance, path, line, key, value);
      }
      continue;
    }
    if (colon == std::string::npos) sc.fail("expected '<timestep>:(x,y),(x,y),...'");
    in_solution = true;
    const long long t = sc.number("timestep");
    if (t != next_t) {
      sc.fail("timestep " + std::to_string(t) + " where " + std::to_string(next_t) +
              " was expected (timesteps go 0, 1, 2, ...)");
    }
    ++next_t;
    sc.expect(":", "':' after the timestep");
    for (AgentId a = 0; a < instance.size(); ++a) {
      if (sc.done()) {
        sc.fail("timestep " + std::to_string(t) + " has " + std::to_string(a) +
                " positions, the instance has " + std::to_string(instance.size()) + " agents");
      }
      at[a].push_back(vertexAt(instance, a, sc.pair(false, true), sc, false));
      if (!sc.eat(",") && !sc.done())
        sc.fail("expected ',' after a position at '" + sc.rest() + "'");
    }
    if (!sc.done()) {
      sc.fail("timestep " + std::to_string(t) + " has more positions than the instance's " +
              std::to_string(instance.size()) + " agents");
    }
  }
  if (next_t == 0) throw ParseError(path, 0, "no timestep lines ('0:(x,y),...')");
  Solution solution(instance.size());
  for (AgentId a = 0; a < instance.size(); ++a) solution[a] = pathOf(at[a]);
  return solution;
}

Solution loadPlanFile(const Instance& instance, const std::string& path,
                      std::optional<PlanFormat> format, const PlanFileContext& context) {
  switch (format ? *format : detectPlanFormat(path)) {
    case PlanFormat::Json:
      return loadPlan(instance, path);
    case PlanFormat::Paths:
      return loadPathsPlan(instance, path);
    case PlanFormat::Visualizer:
      return loadVisualizerPlan(instance, path, context);
  }
  return loadPlan(instance, path);
}

}  // namespace mrmp
