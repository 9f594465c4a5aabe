// `mrmp recommend`: which constraint style (CBS or CBSw/P) to use for a map or problem file, and
// how good that advice is on experiment results (analysis/advice.hpp).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/problem_options.hpp"
#include "mrmp/analysis/advice.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/advice_data.hpp"
#include "mrmp/experiments/report_data.hpp"

namespace mrmp::cli {
namespace {

using nlohmann::json;

struct RecommendOptions {
  std::string map;
  std::string problem;
  int resolution = 1;
  int agents = 0;
  std::string prefer = "complete";
  std::string model;
  std::string learn;
  std::string evaluate;
  std::string maps;
  std::string model_out;
  double time_limit = 0.0;
  int max_depth = AdviceFitParams{}.max_depth;
  int min_leaf_maps = int(AdviceFitParams{}.min_leaf_maps);
  double slower_loss = AdviceFitParams{}.slower_loss;
  bool json = false;

  CLI::Option* map_option = nullptr;
  CLI::Option* problem_option = nullptr;
  CLI::Option* resolution_option = nullptr;
  CLI::Option* agents_option = nullptr;
  CLI::Option* prefer_option = nullptr;
  CLI::Option* model_option = nullptr;
  CLI::Option* maps_option = nullptr;
  CLI::Option* model_out_option = nullptr;
  CLI::Option* time_limit_option = nullptr;
  CLI::Option* fit_options[3] = {nullptr, nullptr, nullptr};
  CLI::Option* json_option = nullptr;
};

bool given(const CLI::Option* o) { return o != nullptr && o->count() > 0; }

std::string num(double v, const char* fmt = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string percent(double share) { return num(100.0 * share, "%.1f") + " %"; }

/// What the advice sees of a built problem, and how it was measured.
struct ProblemFacts {
  AdviceInput input;
  TopologyReport topology;
  std::string measured;         ///< which roadmap the topology is of
  std::string free_area_basis;  ///< how the free space was measured
};

/// MovingAI instances (and problem files on a map's grid roadmap): the map's topology
/// (MapAdviceOptions) and passable cells. Other problem files: the first robot type's roadmap,
/// with the map's passable cells or the workspace's bounds as the free space.
ProblemFacts problemFacts(const ProblemSetting& setting, int agents) {
  ProblemFacts f;
  if (setting.map && setting.spec.roadmap.kind == RoadmapKind::Grid) {
    MapAdviceOptions mo;
    mo.footprint = setting.spec.roadmap.footprint;
    const int r = setting.spec.roadmap.resolution;
    const MapAdviceFacts facts = mapAdviceFacts(*setting.map, r, mo);
    f.input = gridAdviceInput(facts, agents, r);
    f.topology = facts.topology;
    f.measured = "hybrid grid roadmap of map " + setting.map->name() +
                 " at r = " + std::to_string(facts.topology_resolution);
    f.free_area_basis = "passable cells of the map";
    return f;
  }
  std::optional<double> area;
  if (setting.map) {
    area = double(setting.map->numPassable());
    f.free_area_basis = "passable cells of the map";
  } else {
    const Workspace& w = setting.workspace;
    area = (w.max_x - w.min_x) * (w.max_y - w.min_y);
    f.free_area_basis = "the workspace's bounds (obstacles inside count as free)";
  }
  if (!(*area > 0)) area.reset();
  const RoadmapAdviceFacts facts =
      roadmapAdviceFacts(*setting.types.at(0).roadmap, area, f.free_area_basis);
  f.input = roadmapAdviceInput(facts, agents);
  f.topology = facts.topology;
  f.free_area_basis = facts.free_area_basis;
  f.measured = "the first robot type's roadmap";
  return f;
}

/// The flowchart's or the model's advice on `input`.
Advice adviseInput(const AdviceInput& input, const std::string& prefer,
                   const std::string& model_file) {
  if (!model_file.empty()) return loadAdviceModel(model_file).advise(input);
  AdviceParams p;
  p.prefer = parsePreference(prefer);
  return adviseByFlowchart(input, p);
}

json adviceJson(const Advice& a) {
  json path = json::array();
  for (const AdviceStep& s : a.path) {
    path.push_back({{"question", s.question}, {"evidence", s.evidence}, {"answer", s.answer}});
  }
  return {{"choice", solverChoiceName(a.choice)},
          {"label", solverChoiceLabel(a.choice)},
          {"policy", a.policy},
          {"reason", a.reason},
          {"path", path},
          {"lines", adviceLines(a)}};
}

json topologyJson(const TopologyReport& t) {
  const TopologyStats& s = t.stats;
  return {{"class", topologyClassName(t.topology_class)},
          {"vertices", s.vertices},
          {"exact", s.exact},
          {"bc_variance", s.bc_variance},
          {"bc_cv", s.bc_cv},
          {"roughness", s.roughness},
          {"high_share", s.high_share},
          {"high_chains", s.high_chains},
          {"high_peaks", s.high_peaks},
          {"low_regions", s.low_regions},
          {"large_low_regions", s.large_low_regions},
          {"largest_low_region_cells", s.largest_low_region_cells},
          {"evidence", t.evidence}};
}

void checkOnlyWith(const CLI::Option* option, bool allowed, const std::string& message) {
  if (given(option) && !allowed) throw InputError(message);
}

int runAdvice(const RecommendOptions& o) {
  if (given(o.map_option) == given(o.problem_option)) {
    throw InputError("give --map FILE --agents K (or --problem FILE.yaml), --learn or --evaluate");
  }
  checkOnlyWith(o.maps_option, false, "--maps applies to --learn and --evaluate only");
  checkOnlyWith(o.time_limit_option, false, "--time-limit applies to --learn and --evaluate only");
  json out;
  AdviceInput input;
  TopologyReport topology;
  std::string measured;
  if (given(o.map_option)) {
    if (!given(o.agents_option)) throw InputError("--map needs --agents K");
    const GridMap map = loadMovingAiMap(o.map);
    MapAdviceOptions mo;
    const MapAdviceFacts facts = mapAdviceFacts(map, o.resolution, mo);
    input = gridAdviceInput(facts, o.agents, o.resolution);
    topology = facts.topology;
    measured = "map " + map.name() +
               ", hybrid grid roadmap at r = " + std::to_string(facts.topology_resolution);
    out["map"] = map.name();
    out["free_cells"] = facts.free_cells;
    out["topology_resolution"] = facts.topology_resolution;
  } else {
    checkOnlyWith(o.agents_option, false,
                  "--agents does not apply to --problem (the problem file lists its robots)");
    checkOnlyWith(o.resolution_option, false,
                  "--resolution does not apply to --problem (the problem file sets its roadmap)");
    // The roadmaps are enough: no conflict tables.
    const ProblemSpec spec = parseProblemFile(o.problem);
    const ProblemFacts facts = problemFacts(*buildSetting(spec), int(spec.agents.size()));
    input = facts.input;
    topology = facts.topology;
    measured = "problem " + spec.name + ", " + facts.measured;
    out["problem"] = spec.name;
    out["free_area_basis"] = facts.free_area_basis;
  }
  const Advice advice = adviseInput(input, o.prefer, o.model);
  out["agents"] = input.agents;
  out["resolution"] = input.resolution;
  out["free_area"] = input.free_area;
  out["agent_density"] = agentDensity(input);
  out["topology"] = topologyJson(topology);
  out["advice"] = adviceJson(advice);
  out["choice"] = solverChoiceName(advice.choice);
  if (o.json) {
    std::cout << out.dump() << "\n";
    return kExitOk;
  }
  std::cout << "topology   " << topologyClassName(topology.topology_class) << " (" << measured
            << ": " << topology.stats.vertices << " vertices, BC "
            << (topology.stats.exact ? "exact" : "sampled") << ")\n";
  for (const std::string& line : topology.evidence) std::cout << "           " << line << "\n";
  std::cout << "problem    " << input.agents << " agents, resolution " << num(input.resolution)
            << ", free space " << num(input.free_area, "%.6g") << ", density "
            << num(agentDensity(input)) << "\n"
            << "advice     " << solverChoiceLabel(advice.choice) << " (" << advice.policy
            << "; solve -s " << solverChoiceName(advice.choice) << ")\n";
  for (const std::string& line : adviceLines(advice)) std::cout << "           " << line << "\n";
  return kExitOk;
}

/// The cases of a results file with its maps, or an error naming what is missing.
AdviceCaseSet loadCases(const std::string& results, const RecommendOptions& o,
                        MapAdviceCache& cache) {
  const ReportData data = loadReportData(results);
  const MapFileLookup lookup = mapFileLookup(o.maps, results);
  std::optional<double> limit;
  if (given(o.time_limit_option)) limit = o.time_limit;
  AdviceCaseSet set = adviceCases(data, lookup, cache, limit);
  if (set.cases.empty()) {
    throw InputError(
        results + ": no case with a solved CBS or CBSw/P row" +
        (set.missing_maps.empty() ? std::string() : " on a map found (give --maps DIR)"));
  }
  return set;
}

AdviceFitParams fitParams(const RecommendOptions& o) {
  AdviceFitParams f;
  f.max_depth = o.max_depth;
  f.min_leaf_maps = std::size_t(o.min_leaf_maps);
  f.slower_loss = o.slower_loss;
  return f;
}

json scoreJson(const PolicyScore& s) {
  return {{"cases", s.cases},
          {"solved", s.solved},
          {"faster", s.faster},
          {"solved_rate", s.solvedRate()},
          {"faster_rate", s.fasterRate()}};
}

int runEvaluate(const RecommendOptions& o) {
  checkOnlyWith(o.map_option, false, "--map does not apply to --evaluate");
  checkOnlyWith(o.problem_option, false, "--problem does not apply to --evaluate");
  checkOnlyWith(o.agents_option, false, "--agents does not apply to --evaluate");
  checkOnlyWith(o.model_out_option, false, "--model-out applies to --learn only");
  MapAdviceCache cache;
  const AdviceCaseSet set = loadCases(o.evaluate, o, cache);
  AdviceParams params;
  params.prefer = parsePreference(o.prefer);
  std::optional<AdviceModel> model;
  if (!o.model.empty()) model = loadAdviceModel(o.model);
  const AdviceEvaluation ev =
      evaluateAdvice(set.cases, params, model ? &*model : nullptr, fitParams(o));
  const std::pair<const char*, const PolicyScore*> policies[] = {
      {"flowchart", &ev.all.flowchart},
      {"learned", &ev.all.learned},
      {"always_cbs", &ev.all.always_cbs},
      {"always_cbswp", &ev.all.always_cbswp}};
  if (o.json) {
    json j;
    j["results"] = o.evaluate;
    j["cases"] = ev.cases;
    j["maps"] = ev.per_map.size();
    j["unsolved_by_both"] = set.unsolved;
    j["missing_maps"] = set.missing_maps;
    j["prefer"] = o.prefer;
    j["learned_policy"] = model ? "model " + o.model : ev.learned_policy;
    j["learned_in_sample_cases"] = ev.learned_in_sample;
    j["definitions"] = {
        {"hit_rate", "share of the cases where the policy picked a solver that solved the case"},
        {"faster_rate",
         "share of the cases where the policy picked the faster solver (or the only one that "
         "solved the case)"}};
    for (const auto& [name, score] : policies) {
      j[std::string("hit_rate_") + name] = score->solvedRate();
      j[std::string("faster_rate_") + name] = score->fasterRate();
      j["policies"][name] = scoreJson(*score);
    }
    json per_map = json::object();
    for (const auto& [map, sc] : ev.per_map) {
      per_map[map] = {{"flowchart", scoreJson(sc.flowchart)},
                      {"learned", scoreJson(sc.learned)},
                      {"always_cbs", scoreJson(sc.always_cbs)},
                      {"always_cbswp", scoreJson(sc.always_cbswp)}};
    }
    j["per_map"] = per_map;
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::cout << ev.cases << " cases (map, resolution, scenario, agents solved by CBS or CBSw/P) on "
            << ev.per_map.size() << " maps" << (set.unsolved ? ", " : "")
            << (set.unsolved ? std::to_string(set.unsolved) + " solved by neither left out" : "")
            << "\nlearned: "
            << (model ? "model " + o.model +
                            (ev.learned_in_sample ? " (" + std::to_string(ev.learned_in_sample) +
                                                        " cases of maps it was fitted on)"
                                                  : "")
                      : "leave-one-map-out (each map predicted by a tree fitted on the others)")
            << "\n\n"
            << "policy         picked a solver that solved it   picked the faster one\n";
  for (const auto& [name, score] : policies) {
    char line[160];
    std::snprintf(line, sizeof line, "%-14s %8s (%6zu of %6zu)    %8s (%6zu)\n", name,
                  percent(score->solvedRate()).c_str(), score->solved, score->cases,
                  percent(score->fasterRate()).c_str(), score->faster);
    std::cout << line;
  }
  if (!set.missing_maps.empty()) {
    std::cout << "maps not found, left out:";
    for (const std::string& m : set.missing_maps) std::cout << " " << m;
    std::cout << "\n";
  }
  return kExitOk;
}

int runLearn(const RecommendOptions& o) {
  checkOnlyWith(o.map_option, false, "--map does not apply to --learn");
  checkOnlyWith(o.problem_option, false, "--problem does not apply to --learn");
  checkOnlyWith(o.agents_option, false, "--agents does not apply to --learn");
  checkOnlyWith(o.model_option, false, "--model does not apply to --learn (see --model-out)");
  checkOnlyWith(o.prefer_option, false, "--prefer does not apply to --learn");
  checkOnlyWith(o.json_option, false, "--json does not apply to --learn");
  if (o.model_out.empty()) throw InputError("--learn needs --model-out FILE");
  MapAdviceCache cache;
  const AdviceCaseSet set = loadCases(o.learn, o, cache);
  const AdviceFitParams fit = fitParams(o);
  AdviceModel model = fitAdviceModel(set.cases, fit);
  model.source = o.learn;
  const AdviceEvaluation ev = evaluateAdvice(set.cases, AdviceParams{}, nullptr, fit);
  std::string text = adviceModelText(model);
  const std::string lomo = "# leave-one-map-out on these cases: picked a solver that solved it " +
                           percent(ev.all.learned.solvedRate()) + ", the faster one " +
                           percent(ev.all.learned.fasterRate()) + " (flowchart " +
                           percent(ev.all.flowchart.solvedRate()) + ", " +
                           percent(ev.all.flowchart.fasterRate()) + ")\n";
  text.insert(text.find("mrmp-advice-model"), lomo);
  std::ofstream out(o.model_out, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text).flush()) throw InputError(o.model_out + ": cannot write file");
  std::cout << "model: " << o.model_out << " (" << model.rules.size() + 1 << " rules, fitted on "
            << set.cases.size() << " cases of " << model.maps.size() << " maps)\n"
            << lomo.substr(2);
  if (!set.missing_maps.empty()) {
    std::cout << "maps not found, left out:";
    for (const std::string& m : set.missing_maps) std::cout << " " << m;
    std::cout << "\n";
  }
  return kExitOk;
}

int run(const RecommendOptions& o) {
  if (!o.learn.empty() && !o.evaluate.empty()) {
    throw InputError("--learn and --evaluate are separate runs: give one");
  }
  if (!o.learn.empty()) return runLearn(o);
  if (!o.evaluate.empty()) return runEvaluate(o);
  checkOnlyWith(o.model_out_option, false, "--model-out applies to --learn only");
  checkOnlyWith(o.fit_options[0], false, "--max-depth applies to --learn and --evaluate only");
  checkOnlyWith(o.fit_options[1], false, "--min-leaf-maps applies to --learn and --evaluate only");
  checkOnlyWith(o.fit_options[2], false, "--slower-loss applies to --learn and --evaluate only");
  return runAdvice(o);
}

}  // namespace

Advice adviseProblem(const Problem& problem, Preference prefer, const AdviceModel* model) {
  const AdviceInput input = problemFacts(*problem.setting, int(problem.instance.size())).input;
  if (model) return model->advise(input);
  AdviceParams p;
  p.prefer = prefer;
  return adviseByFlowchart(input, p);
}

Command addRecommendCommand(CLI::App& app) {
  auto o = std::make_shared<RecommendOptions>();
  CLI::App* sub = app.add_subcommand(
      "recommend",
      "Which solver (CBS or CBSw/P) suits a map or problem, from its topology; or fit and evaluate "
      "the advice on results (--learn, --evaluate)");
  o->map_option =
      sub->add_option("-m,--map", o->map, "MovingAI map file")->check(CLI::ExistingFile);
  o->problem_option = sub->add_option("--problem", o->problem,
                                      "Problem file (YAML): its robots on its first robot type's "
                                      "roadmap")
                          ->check(CLI::ExistingFile);
  o->resolution_option =
      sub->add_option("-r,--resolution", o->resolution, "Lattice points per cell (with --map)")
          ->check(integerIn(1, 1024))
          ->capture_default_str();
  o->agents_option =
      sub->add_option("-k,--agents", o->agents, "Agents (with --map)")->check(integerAtLeast(1));
  o->prefer_option =
      sub->add_option("--prefer", o->prefer,
                      "Flowchart: what small problems in narrow spaces favour: complete (CBS) or "
                      "fast (CBSw/P)")
          ->check(CLI::IsMember({"complete", "fast"}))
          ->capture_default_str();
  o->model_option =
      sub->add_option("--model", o->model,
                      "Use this learned model (from --learn) instead of the flowchart")
          ->check(CLI::ExistingFile);
  sub->add_option("--learn", o->learn,
                  "Fit a decision tree on this results CSV (ours or the study's) and write it to "
                  "--model-out")
      ->check(CLI::ExistingFile);
  sub->add_option("--evaluate", o->evaluate,
                  "Hit rates of the flowchart, the learned model (leave-one-map-out, or --model) "
                  "and the constant policies on this results CSV")
      ->check(CLI::ExistingFile);
  o->maps_option =
      sub->add_option("--maps", o->maps,
                      "Folder of <map>.map files of the results (default: the maps.csv next to "
                      "them)")
          ->check(CLI::ExistingDirectory);
  o->model_out_option =
      sub->add_option("--model-out", o->model_out, "Where --learn writes the model");
  o->time_limit_option =
      sub->add_option("-t,--time-limit", o->time_limit,
                      "Count rows solved in more than this many seconds as unsolved")
          ->check(positiveSeconds(1e7));
  o->fit_options[0] = sub->add_option("--max-depth", o->max_depth, "Tree depth of --learn")
                          ->check(integerIn(0, 8))
                          ->capture_default_str();
  o->fit_options[1] =
      sub->add_option("--min-leaf-maps", o->min_leaf_maps, "Maps every leaf of --learn covers")
          ->check(integerIn(1, 1000))
          ->capture_default_str();
  o->fit_options[2] =
      sub->add_option("--slower-loss", o->slower_loss,
                      "Loss --learn gives a pick that solved a case more slowly than the other "
                      "solver (one that did not solve it: 1)")
          ->check(numberIn(0.0, 1.0))
          ->capture_default_str();
  o->json_option = sub->add_flag("--json", o->json, "Print one JSON object");
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
