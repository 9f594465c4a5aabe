#include "mrmp/analysis/advice.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void requirePositive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) {
    throw InputError(std::string("advice: ") + name + " must be positive and finite, got " +
                     num(v));
  }
}

}  // namespace

std::string solverChoiceName(SolverChoice c) { return c == SolverChoice::Cbs ? "cbs" : "cbswp"; }

std::string solverChoiceLabel(SolverChoice c) { return c == SolverChoice::Cbs ? "CBS" : "CBSw/P"; }

std::optional<SolverChoice> parseSolverChoice(const std::string& name) {
  std::string lower = name;
  for (char& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (lower == "cbs") return SolverChoice::Cbs;
  if (lower == "cbswp") return SolverChoice::Cbswp;
  return std::nullopt;
}

std::string preferenceName(Preference p) { return p == Preference::Complete ? "complete" : "fast"; }

Preference parsePreference(const std::string& text) {
  if (text == "complete") return Preference::Complete;
  if (text == "fast") return Preference::Fast;
  throw InputError("preference must be complete or fast, got '" + text + "'");
}

double agentDensity(const AdviceInput& input) {
  return input.free_area > 0 ? double(input.agents) / input.free_area : 0.0;
}

std::vector<std::string> adviceLines(const Advice& advice) {
  std::vector<std::string> out;
  for (const AdviceStep& s : advice.path) {
    out.push_back(s.question + " " + s.evidence + ": " + (s.answer ? "yes" : "no"));
  }
  out.push_back("-> " + solverChoiceLabel(advice.choice) + ": " + advice.reason);
  return out;
}

Advice adviseByFlowchart(const AdviceInput& in, const AdviceParams& p) {
  requirePositive(p.many_agents_density, "many_agents_density");
  requirePositive(p.high_resolution, "high_resolution");
  Advice a;
  a.policy = "flowchart";
  const TopologyStats& st = in.topology;
  const std::string cls = topologyClassName(in.topology_class);
  const std::string stats = "(class " + cls + ": BC cv " + num(st.bc_cv) + ", roughness " +
                            num(st.roughness) + ", high-centrality share " + num(st.high_share) +
                            ", largest low-centrality region " + num(st.largest_low_region_cells) +
                            " cells)";
  const bool open =
      in.topology_class == TopologyClass::Open || in.topology_class == TopologyClass::Random;
  a.path.push_back({"open or without distinct features?", stats, open});
  if (open) {
    a.choice = SolverChoice::Cbswp;
    a.reason = in.topology_class == TopologyClass::Open
                   ? "aggressive: open space, where priorities rarely cost solutions"
                   : "aggressive: scattered obstacles without distinct features";
    return a;
  }
  const bool narrow = in.topology_class == TopologyClass::Narrow;
  a.path.push_back({"narrow passages or bottlenecks with small open spaces?",
                    "(class " + cls + ": " + std::to_string(st.high_chains) + " chains, " +
                        std::to_string(st.high_peaks) + " peaks, " +
                        std::to_string(st.large_low_regions) + " large open spaces)",
                    narrow});
  if (!narrow) {
    a.choice = SolverChoice::Cbs;
    a.reason = "conservative: large open spaces joined by narrow passages (mixed)";
    return a;
  }
  const double density = agentDensity(in);
  const bool many = density > p.many_agents_density;
  a.path.push_back({"many agents for the free space?",
                    "density " + num(density) + " (" + std::to_string(in.agents) + " agents / " +
                        num(in.free_area) + " cells) > " + num(p.many_agents_density),
                    many});
  if (many) {
    a.choice = SolverChoice::Cbswp;
    a.reason = "aggressive: many agents in narrow passages";
    return a;
  }
  const bool fine = in.resolution >= p.high_resolution;
  a.path.push_back(
      {"high resolution?", "r " + num(in.resolution) + " >= " + num(p.high_resolution), fine});
  if (fine) {
    a.choice = SolverChoice::Cbswp;
    a.reason = "aggressive: a fine roadmap in narrow passages";
    return a;
  }
  const bool fast = p.prefer == Preference::Fast;
  a.path.push_back(
      {"speed preferred over completeness?", "(prefer " + preferenceName(p.prefer) + ")", fast});
  a.choice = fast ? SolverChoice::Cbswp : SolverChoice::Cbs;
  a.reason = fast ? "the user's preference: speed" : "the user's preference: completeness";
  return a;
}

const std::vector<std::string>& adviceFeatureNames() {
  static const std::vector<std::string> kNames = {"bc_cv",
                                                  "roughness",
                                                  "high_share",
                                                  "high_chain_share",
                                                  "high_mean_elongation",
                                                  "low_share",
                                                  "low_regions",
                                                  "large_low_share",
                                                  "largest_low_region_cells",
                                                  "median_low_region_cells",
                                                  "free_fraction",
                                                  "topology_vertices",
                                                  "class_open",
                                                  "class_random",
                                                  "class_narrow",
                                                  "class_mixed",
                                                  "agents",
                                                  "resolution",
                                                  "agent_density",
                                                  "free_area",
                                                  "roadmap_vertices"};
  return kNames;
}

std::vector<double> adviceFeatures(const AdviceInput& in) {
  const TopologyStats& s = in.topology;
  const auto is = [&](TopologyClass c) { return in.topology_class == c ? 1.0 : 0.0; };
  return {s.bc_cv,
          s.roughness,
          s.high_share,
          s.high_chain_share,
          s.high_mean_elongation,
          s.low_share,
          double(s.low_regions),
          s.large_low_share,
          s.largest_low_region_cells,
          s.median_low_region_cells,
          s.free_fraction ? *s.free_fraction : -1.0,
          double(s.vertices),
          is(TopologyClass::Open),
          is(TopologyClass::Random),
          is(TopologyClass::Narrow),
          is(TopologyClass::Mixed),
          double(in.agents),
          in.resolution,
          agentDensity(in),
          in.free_area,
          in.free_area * in.resolution * in.resolution};
}

bool AdviceCase::fastest(SolverChoice c) const {
  const auto& mine = solved_s[std::size_t(c)];
  const auto& other = solved_s[1 - std::size_t(c)];
  return mine && (!other || *mine <= *other);
}

double PolicyScore::solvedRate() const { return cases ? double(solved) / double(cases) : 0.0; }

double PolicyScore::fasterRate() const { return cases ? double(faster) / double(cases) : 0.0; }

void PolicyScore::add(const AdviceCase& c, SolverChoice pick) {
  ++cases;
  solved += c.solvedBy(pick) ? 1 : 0;
  faster += c.fastest(pick) ? 1 : 0;
}

std::vector<MapSplit> leaveOneMapOutSplits(const std::vector<AdviceCase>& cases) {
  std::map<std::string, MapSplit> by_map;
  for (const AdviceCase& c : cases) by_map[c.map].held_out = c.map;
  for (auto& [name, split] : by_map) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      (cases[i].map == name ? split.test : split.fit).push_back(i);
    }
  }
  std::vector<MapSplit> out;
  for (auto& [name, split] : by_map) out.push_back(std::move(split));
  return out;
}

AdviceEvaluation evaluateAdvice(const std::vector<AdviceCase>& cases, const AdviceParams& params,
                                const AdviceModel* model, const AdviceFitParams& fit) {
  AdviceEvaluation ev;
  ev.cases = cases.size();
  ev.learned_policy = model ? "model" : "leave-one-map-out";
  std::vector<SolverChoice> learned(cases.size(), SolverChoice::Cbswp);
  if (model) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      learned[i] = model->advise(cases[i].input).choice;
    for (const AdviceCase& c : cases) {
      if (std::find(model->maps.begin(), model->maps.end(), c.map) != model->maps.end()) {
        ++ev.learned_in_sample;
      }
    }
  } else {
    for (const MapSplit& split : leaveOneMapOutSplits(cases)) {
      std::vector<AdviceCase> train;
      train.reserve(split.fit.size());
      for (const std::size_t i : split.fit) train.push_back(cases[i]);
      const AdviceModel m = fitAdviceModel(train, fit);
      for (const std::size_t i : split.test) learned[i] = m.advise(cases[i].input).choice;
    }
  }
  std::map<std::string, AdviceScores> per_map;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const AdviceCase& c = cases[i];
    const SolverChoice flow = adviseByFlowchart(c.input, params).choice;
    for (AdviceScores* s : {&ev.all, &per_map[c.map]}) {
      s->flowchart.add(c, flow);
      s->learned.add(c, learned[i]);
      s->always_cbs.add(c, SolverChoice::Cbs);
      s->always_cbswp.add(c, SolverChoice::Cbswp);
    }
  }
  ev.per_map.assign(per_map.begin(), per_map.end());
  return ev;
}

}  // namespace mrmp
