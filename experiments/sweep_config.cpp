#include "mrmp/experiments/sweep_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

#include "mrmp/analysis/advice.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/sweep_reader.hpp"
#include "mrmp/solvers/solver_registry.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;
using Reader = detail::SweepReader;

/// Why `name` cannot name a sweep's output folder (out/<name>), or empty when it can: letters,
/// digits, '-', '_' and '.', not starting with '.' or '-', at most 100 characters. No '/', so no
/// absolute path and no way out of the folder; no "..".
std::string unsafeNameReason(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > 100) return "is longer than 100 characters";
  if (name[0] == '.' || name[0] == '-') return "must not start with '" + name.substr(0, 1) + "'";
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') {
      return "may hold only letters, digits, '-', '_' and '.' (it is used as a folder name)";
    }
  }
  return {};
}

void readMaps(const Reader& r, const YAML::Node& node, SweepConfig& c) {
  std::map<std::string, std::string> by_name;
  const auto items = r.list(node, "maps");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string key = "maps[" + std::to_string(i) + "]";
    const fs::path p = r.path(items[i], key);
    std::vector<fs::path> files;
    if (fs::is_directory(p)) {
      for (const auto& e : fs::directory_iterator(p)) {
        if (e.is_regular_file() && e.path().extension() == ".map") files.push_back(e.path());
      }
      if (files.empty()) r.fail(items[i], key, "no .map files in " + p.string());
    } else if (fs::is_regular_file(p) && p.extension() == ".map") {
      files.push_back(p);
    } else {
      r.fail(items[i], key, "no such .map file or directory: " + p.string());
    }
    for (const auto& f : files) {
      const std::string name = f.stem().string();
      const auto [it, fresh] = by_name.emplace(name, f.string());
      if (!fresh && it->second != f.string()) {
        r.fail(items[i], key,
               "two maps named '" + name + "': " + it->second + " and " + f.string());
      }
    }
  }
  for (const auto& [name, file] : by_name) c.maps.push_back(file);
}

void readScenarios(const Reader& r, const YAML::Node& node, SweepConfig& c) {
  bool has_dir = false;
  for (const auto& [k, v] : r.entries(node, "scenarios", {"dir", "ids"})) {
    if (k == "dir") {
      c.scenario_dir = r.path(v, "scenarios.dir").string();
      has_dir = true;
      if (!fs::is_directory(c.scenario_dir)) {
        r.fail(v, "scenarios.dir", "no such directory: " + c.scenario_dir);
      }
    } else {
      for (const auto& item : r.list(v, "scenarios.ids")) {
        c.scenario_ids.push_back(int(r.integer(item, "scenarios.ids", 1, 1000000)));
      }
    }
  }
  if (!has_dir) r.fail(node, "scenarios.dir", "required");
  if (c.scenario_ids.empty()) r.fail(node, "scenarios.ids", "required");
  std::sort(c.scenario_ids.begin(), c.scenario_ids.end());
  if (std::adjacent_find(c.scenario_ids.begin(), c.scenario_ids.end()) != c.scenario_ids.end()) {
    r.fail(node, "scenarios.ids", "duplicate id");
  }
}

/// The parameters of `auto` (prefer, model), checked, in that order, prefer filled in; the model
/// file resolved against the sweep file's folder and read.
void readAutoParams(const Reader& r, const YAML::Node& item, const std::string& key,
                    SolverSpec& spec) {
  std::string prefer = "complete", model;
  for (const auto& [k, v] : spec.params) {
    const std::string full = key + ".params." + k;
    if (k == "prefer") {
      try {
        prefer = preferenceName(parsePreference(v));
      } catch (const InputError& e) {
        r.fail(item["params"][k], full, e.what());
      }
    } else if (k == "model") {
      const YAML::Node node = item["params"]["model"];
      model = fs::absolute(r.path(node, full)).lexically_normal().string();
      if (model.find_first_of(";=") != std::string::npos) {
        r.fail(node, full, "the path may not contain ';' or '=' (results record it in params)");
      }
      try {
        loadAdviceModel(model);
      } catch (const InputError& e) {
        r.fail(node, full, e.what());
      }
    } else {
      r.fail(item["params"][k], full, "unknown parameter of auto (known: prefer, model)");
    }
  }
  spec.params = {{"prefer", prefer}};
  if (!model.empty()) spec.params.emplace_back("model", model);
}

void readSolvers(const Reader& r, const YAML::Node& node, SweepConfig& c) {
  const auto items = r.list(node, "solvers");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string key = "solvers[" + std::to_string(i) + "]";
    SolverSpec spec;
    if (items[i].IsScalar()) {
      spec.name = r.text(items[i], key);
    } else {
      for (const auto& [k, v] : r.entries(items[i], key, {"name", "params"})) {
        if (k == "name") {
          spec.name = r.text(v, key + ".name");
        } else {
          for (const auto& [pk, pv] : r.entries(v, key + ".params", {})) {
            spec.params.emplace_back(pk, r.text(pv, key + ".params." + pk));
          }
        }
      }
      if (spec.name.empty()) r.fail(items[i], key + ".name", "required");
    }
    if (spec.name == kAutoSolver) {
      readAutoParams(r, items[i], key, spec);
    } else {
      try {
        const auto solver = makeSolver(spec.name, spec.params);
        for (const auto& [k, v] : solver->params()) {
          spec.takes_seed = spec.takes_seed || k == "seed";
        }
      } catch (const InputError& e) {
        r.fail(items[i], key, e.what());
      }
    }
    for (const auto& [k, v] : spec.params) {
      if (k == "seed") r.fail(items[i], key + ".params.seed", "set it with 'seeds:' instead");
    }
    for (const SolverSpec& other : c.solvers) {
      if (other.name == spec.name && other.params == spec.params) {
        r.fail(items[i], key, "the same solver and parameters are listed twice");
      }
    }
    c.solvers.push_back(std::move(spec));
  }
}

void readAgents(const Reader& r, const YAML::Node& node, AgentSchedule& a) {
  constexpr long long kMax = 1000000;
  if (node.IsSequence()) {
    a.until_failure = false;
    for (const auto& item : r.list(node, "agents")) {
      const int k = int(r.integer(item, "agents", 1, kMax));
      if (std::find(a.counts.begin(), a.counts.end(), k) != a.counts.end()) {
        r.fail(item, "agents", "count " + std::to_string(k) + " listed twice");
      }
      a.counts.push_back(k);
    }
    return;
  }
  if (!node.IsMap()) r.fail(node, "agents", "expected {start, step[, max]} or a list of counts");
  a.until_failure = true;
  for (const auto& [k, v] : r.entries(node, "agents", {"start", "step", "max"})) {
    const int value = int(r.integer(v, "agents." + k, 1, kMax));
    (k == "start" ? a.start : k == "step" ? a.step : a.max) = value;
  }
  if (a.max != 0 && a.max < a.start) r.fail(node, "agents.max", "smaller than agents.start");
}

}  // namespace

std::string SweepConfig::scenarioFile(const std::string& map_name, int id) const {
  return (fs::path(scenario_dir) / (map_name + "-random-" + std::to_string(id) + ".scen")).string();
}

VariableLookup environmentVariables() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* v = std::getenv(name.c_str());
    if (v == nullptr) return std::nullopt;
    return std::string(v);
  };
}

SweepConfig parseSweepConfig(const std::string& yaml, const std::string& source,
                             const std::string& base_dir, const VariableLookup& variables) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  SweepConfig c;
  c.source = source;
  c.name = fs::path(source).stem().string();
  const Reader r(source, fs::absolute(base_dir), variables, c.variables);
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map of keys");
  const auto top =
      r.entries(root, "",
                {"name", "maps", "scenarios", "resolutions", "problems", "roadmaps", "solvers",
                 "agents", "time_limit", "memory_limit_mb", "seeds", "edge_check", "footprint"});
  const auto present = [&](const std::string& key) {
    return std::any_of(top.begin(), top.end(), [&](const auto& kv) { return kv.first == key; });
  };
  if (!present("maps") && !present("problems")) r.fail(root, "maps", "required (or problems)");
  std::vector<std::string> required = {"solvers", "agents", "time_limit"};
  if (present("maps")) required.insert(required.begin(), "scenarios");
  for (const auto& need : required) {
    if (!present(need)) r.fail(root, need, "required");
  }
  if (present("resolutions") && present("roadmaps")) {
    for (const auto& item : r.list(root["roadmaps"], "roadmaps")) {
      if (item.IsMap() && item["kind"] && item["kind"].IsScalar() &&
          item["kind"].Scalar() == "grid") {
        r.fail(item, "roadmaps", "give grid resolutions in resolutions: or roadmaps:, not both");
      }
    }
  }
  for (const auto& [k, v] : top) {
    if (k == "name") {
      c.name = r.text(v, k);
      const std::string why = unsafeNameReason(c.name);
      if (!why.empty()) r.fail(v, k, "'" + c.name + "' " + why);
    } else if (k == "maps") {
      readMaps(r, v, c);
    } else if (k == "scenarios") {
      readScenarios(r, v, c);
    } else if (k == "resolutions") {
      for (const auto& item : r.list(v, k)) c.resolutions.push_back(int(r.integer(item, k, 1, 64)));
      std::sort(c.resolutions.begin(), c.resolutions.end());
      if (std::adjacent_find(c.resolutions.begin(), c.resolutions.end()) != c.resolutions.end()) {
        r.fail(v, k, "duplicate resolution");
      }
    } else if (k == "problems") {
      detail::readProblems(r, v, c);
    } else if (k == "roadmaps") {
      detail::readRoadmaps(r, v, c);
    } else if (k == "solvers") {
      readSolvers(r, v, c);
    } else if (k == "agents") {
      readAgents(r, v, c.agents);
    } else if (k == "time_limit") {
      c.time_limit_s = r.number(v, k);
      if (c.time_limit_s <= 0 || c.time_limit_s > 1e7) r.fail(v, k, "must be in (0, 1e7] seconds");
    } else if (k == "memory_limit_mb") {
      c.memory_limit_mb = std::size_t(r.integer(v, k, 1, 1LL << 30));
    } else if (k == "seeds") {
      c.seeds.clear();
      for (const auto& item : r.list(v, k)) {
        const auto s = std::uint64_t(r.integer(item, k, 0, std::numeric_limits<long long>::max()));
        if (std::find(c.seeds.begin(), c.seeds.end(), s) != c.seeds.end()) {
          r.fail(item, k, "seed " + std::to_string(s) + " listed twice");
        }
        c.seeds.push_back(s);
      }
    } else if (k == "edge_check") {
      const std::string e = r.text(v, k);
      if (e != "midpoint" && e != "swept")
        r.fail(v, k, "must be midpoint or swept, got '" + e + "'");
      c.edge_check = e == "swept" ? EdgeCheck::Swept : EdgeCheck::Midpoint;
    } else {
      c.footprint = r.number(v, k);
      const double milli = c.footprint * 1000.0;
      if (c.footprint <= 0 || c.footprint > 1 || std::abs(milli - std::round(milli)) > 1e-6) {
        r.fail(v, k, "must be in (0, 1] cells, a multiple of 0.001");
      }
    }
  }
  detail::checkProblemRoadmaps(r, root, c);
  for (const ProblemEntry& p : c.problems) {
    for (const std::string& map : c.maps) {
      if (fs::path(map).stem().string() == p.name) {
        r.fail(root["problems"], "problems",
               "a problem and a map are both named '" + p.name + "' (results name them alike)");
      }
    }
  }
  if (const std::string why = unsafeNameReason(c.name); !why.empty()) {
    throw ParseError(source, 0,
                     "name: the file name gives '" + c.name + "', which " + why + "; set 'name:'");
  }
  for (const auto& map : c.maps) {
    const std::string name = fs::path(map).stem().string();
    for (const int id : c.scenario_ids) {
      const std::string scen = c.scenarioFile(name, id);
      if (!fs::is_regular_file(scen)) {
        r.fail(root["scenarios"], "scenarios", "missing scenario file " + scen);
      }
      // Read now, so a malformed scenario or one made for another map stops the sweep before
      // it starts rather than as an error row per instance.
      checkScenarioMap(loadMovingAiScenario(scen), name);
    }
  }
  return c;
}

SweepConfig loadSweepConfig(const std::string& path, const VariableLookup& variables) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open sweep file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path base = fs::absolute(path).parent_path();
  return parseSweepConfig(text, path, base.string(), variables);
}

std::string autoChoiceParam(const std::string& solver) { return "chosen=" + solver; }

std::string withoutAutoChoice(const std::string& params_text) {
  std::string out;
  std::size_t begin = 0;
  while (begin <= params_text.size()) {
    const std::size_t end = std::min(params_text.find(';', begin), params_text.size());
    const std::string item = params_text.substr(begin, end - begin);
    if (item.rfind("chosen=", 0) != 0) out += (out.empty() ? "" : ";") + item;
    begin = end + 1;
  }
  return out;
}

}  // namespace mrmp
