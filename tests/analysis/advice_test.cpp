#include "mrmp/analysis/advice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

AdviceInput input(TopologyClass c, int agents, double resolution, double free_area) {
  AdviceInput in;
  in.topology_class = c;
  in.topology.bc_cv = c == TopologyClass::Open ? 0.63 : 1.5;
  in.topology.roughness = 0.4;
  in.topology.high_share = 0.05;
  in.topology.largest_low_region_cells = c == TopologyClass::Mixed ? 3000 : 60;
  in.agents = agents;
  in.resolution = resolution;
  in.free_area = free_area;
  return in;
}

std::vector<bool> answers(const Advice& a) {
  std::vector<bool> out;
  for (const AdviceStep& s : a.path) out.push_back(s.answer);
  return out;
}

TEST(AdviceFlowchart, OpenAndRandomAreAggressiveAfterOneQuestion) {
  for (const TopologyClass c : {TopologyClass::Open, TopologyClass::Random}) {
    const Advice a = adviseByFlowchart(input(c, 4, 1, 256));
    EXPECT_EQ(a.choice, SolverChoice::Cbswp);
    EXPECT_EQ(a.policy, "flowchart");
    EXPECT_EQ(answers(a), std::vector<bool>{true});
    EXPECT_NE(a.path[0].evidence.find("class " + topologyClassName(c)), std::string::npos);
  }
}

TEST(AdviceFlowchart, MixedIsConservativeWhateverTheSize) {
  for (const int agents : {4, 400}) {
    for (const double r : {1.0, 4.0}) {
      const Advice a = adviseByFlowchart(input(TopologyClass::Mixed, agents, r, 1000));
      EXPECT_EQ(a.choice, SolverChoice::Cbs);
      EXPECT_EQ(answers(a), (std::vector<bool>{false, false}));
    }
  }
}

TEST(AdviceFlowchart, NarrowWithManyAgentsIsAggressiveAndShowsTheDensity) {
  // 150 agents on 1000 free cells: density 0.15 > 0.10.
  const Advice a = adviseByFlowchart(input(TopologyClass::Narrow, 150, 1, 1000));
  EXPECT_EQ(a.choice, SolverChoice::Cbswp);
  EXPECT_EQ(answers(a), (std::vector<bool>{false, true, true}));
  EXPECT_NE(a.path[2].evidence.find("0.15"), std::string::npos) << a.path[2].evidence;
  EXPECT_NE(a.path[2].evidence.find("150 agents / 1000 cells"), std::string::npos);
  // The same problem under a threshold of 0.2 is not "many agents"; at r = 1 the preference
  // decides.
  AdviceParams p;
  p.many_agents_density = 0.2;
  const Advice b = adviseByFlowchart(input(TopologyClass::Narrow, 150, 1, 1000), p);
  EXPECT_EQ(b.choice, SolverChoice::Cbs);
  EXPECT_EQ(answers(b), (std::vector<bool>{false, true, false, false, false}));
}

TEST(AdviceFlowchart, NarrowAtHighResolutionIsAggressive) {
  const Advice a = adviseByFlowchart(input(TopologyClass::Narrow, 10, 2, 1000));
  EXPECT_EQ(a.choice, SolverChoice::Cbswp);
  EXPECT_EQ(answers(a), (std::vector<bool>{false, true, false, true}));
  AdviceParams p;
  p.high_resolution = 4;
  EXPECT_EQ(adviseByFlowchart(input(TopologyClass::Narrow, 10, 2, 1000), p).choice,
            SolverChoice::Cbs);
}

TEST(AdviceFlowchart, SmallNarrowProblemsFollowThePreference) {
  AdviceParams p;
  p.prefer = Preference::Complete;
  const Advice complete = adviseByFlowchart(input(TopologyClass::Narrow, 10, 1, 1000), p);
  EXPECT_EQ(complete.choice, SolverChoice::Cbs);
  p.prefer = Preference::Fast;
  const Advice fast = adviseByFlowchart(input(TopologyClass::Narrow, 10, 1, 1000), p);
  EXPECT_EQ(fast.choice, SolverChoice::Cbswp);
  EXPECT_EQ(answers(fast), (std::vector<bool>{false, true, false, false, true}));
  const std::vector<std::string> lines = adviceLines(fast);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines.back().rfind("-> CBSw/P: ", 0), 0u) << lines.back();
}

TEST(AdviceFlowchart, BadThresholdsAndPreferencesAreInputErrors) {
  AdviceParams p;
  p.many_agents_density = 0;
  EXPECT_THROW(adviseByFlowchart(input(TopologyClass::Narrow, 1, 1, 10), p), InputError);
  p = {};
  p.high_resolution = std::nan("");
  EXPECT_THROW(adviseByFlowchart(input(TopologyClass::Narrow, 1, 1, 10), p), InputError);
  EXPECT_THROW(parsePreference("quick"), InputError);
  EXPECT_EQ(parsePreference("fast"), Preference::Fast);
  EXPECT_EQ(parseSolverChoice("CBSwP"), SolverChoice::Cbswp);
  EXPECT_FALSE(parseSolverChoice("pbs"));
}

TEST(AdviceFeatures, NamesAndValuesLineUp) {
  AdviceInput in = input(TopologyClass::Narrow, 30, 2, 600);
  const auto& names = adviceFeatureNames();
  const std::vector<double> x = adviceFeatures(in);
  ASSERT_EQ(x.size(), names.size());
  const auto at = [&](const std::string& n) {
    return x[std::size_t(std::find(names.begin(), names.end(), n) - names.begin())];
  };
  EXPECT_DOUBLE_EQ(at("agent_density"), 0.05);
  EXPECT_DOUBLE_EQ(at("class_narrow"), 1.0);
  EXPECT_DOUBLE_EQ(at("class_mixed"), 0.0);
  EXPECT_DOUBLE_EQ(at("roadmap_vertices"), 2400.0);
  EXPECT_DOUBLE_EQ(at("free_fraction"), -1.0);
}

/// A case on `map` with CBS and CBSw/P times (negative: not solved).
AdviceCase outcome(const std::string& map, int agents, double cbs_s, double cbswp_s,
                   TopologyClass c = TopologyClass::Random, double bc_cv = 0.8) {
  AdviceCase k;
  k.map = map;
  k.agents = agents;
  k.scenario = "1";
  k.input = input(c, agents, 1, 1000);
  k.input.topology.bc_cv = bc_cv;
  if (cbs_s >= 0) k.solved_s[0] = cbs_s;
  if (cbswp_s >= 0) k.solved_s[1] = cbswp_s;
  return k;
}

/// Six maps: CBS faster up to 40 agents, only CBSw/P solves from 44 on.
std::vector<AdviceCase> densityTable() {
  std::vector<AdviceCase> cases;
  for (int m = 0; m < 6; ++m) {
    for (int k = 4; k <= 80; k += 4) {
      cases.push_back(k <= 40 ? outcome("map" + std::to_string(m), k, 0.1, 0.2)
                              : outcome("map" + std::to_string(m), k, -1, 1.0));
    }
  }
  return cases;
}

TEST(AdviceCase, FastestCountsTiesAndLoneSolvers) {
  const AdviceCase tie = outcome("a", 4, 0.5, 0.5);
  EXPECT_TRUE(tie.fastest(SolverChoice::Cbs));
  EXPECT_TRUE(tie.fastest(SolverChoice::Cbswp));
  const AdviceCase lone = outcome("a", 4, -1, 3.0);
  EXPECT_FALSE(lone.solvedBy(SolverChoice::Cbs));
  EXPECT_FALSE(lone.fastest(SolverChoice::Cbs));
  EXPECT_TRUE(lone.fastest(SolverChoice::Cbswp));
}

TEST(AdviceModelFit, LearnsTheSplitAndPredictsBothSides) {
  const AdviceModel m = fitAdviceModel(densityTable());
  EXPECT_EQ(m.cases, 120u);
  EXPECT_EQ(m.maps.size(), 6u);
  EXPECT_EQ(m.rules.size(), 1u);
  EXPECT_EQ(m.advise(input(TopologyClass::Random, 8, 1, 1000)).choice, SolverChoice::Cbs);
  EXPECT_EQ(m.advise(input(TopologyClass::Random, 60, 1, 1000)).choice, SolverChoice::Cbswp);
  // The threshold lies between 40 and 44 agents (or densities 0.040 and 0.044), as a short
  // decimal.
  const AdviceCondition& c = m.rules[0].conditions.at(0);
  const std::string name = adviceFeatureNames()[c.feature];
  if (name == "agents") {
    EXPECT_GE(c.threshold, 40);
    EXPECT_LT(c.threshold, 44);
  } else {
    ASSERT_EQ(name, "agent_density");
    EXPECT_GE(c.threshold, 0.04);
    EXPECT_LT(c.threshold, 0.044);
  }
  // The side of the rule (the other side is the fallback) shows the test it passed.
  const Advice few = m.advise(input(TopologyClass::Random, 8, 1, 1000));
  const Advice many = m.advise(input(TopologyClass::Random, 60, 1, 1000));
  const Advice& ruled = few.choice == m.rules[0].choice ? few : many;
  EXPECT_EQ(ruled.policy, "model");
  ASSERT_EQ(ruled.path.size(), 1u);
  EXPECT_NE(ruled.path[0].question.find(name), std::string::npos);
  EXPECT_TRUE(ruled.path[0].answer);
}

TEST(AdviceModelFit, EmptyAndDepthZeroGiveOneConstantRule) {
  const AdviceModel none = fitAdviceModel({});
  EXPECT_TRUE(none.rules.empty());
  EXPECT_EQ(none.otherwise.choice, SolverChoice::Cbswp);
  AdviceFitParams p;
  p.max_depth = 0;
  const AdviceModel flat = fitAdviceModel(densityTable(), p);
  EXPECT_TRUE(flat.rules.empty());
  // 60 cases CBS faster (loss 0.5 for CBSw/P), 60 only CBSw/P (loss 1 for CBS): CBSw/P.
  EXPECT_EQ(flat.otherwise.choice, SolverChoice::Cbswp);
}

TEST(AdviceModelFit, LeavesCoverEnoughMaps) {
  // Two maps with a distinct bc_cv where CBS is faster; four others where CBSw/P is. A leaf of
  // the two maps alone is refused with min_leaf_maps 3, allowed with 2.
  std::vector<AdviceCase> cases;
  for (int m = 0; m < 6; ++m) {
    for (int k = 4; k <= 100; k += 4) {
      const bool odd = m < 2;
      cases.push_back(outcome("m" + std::to_string(m), k, odd ? 0.1 : 0.3, odd ? 0.2 : 0.1,
                              TopologyClass::Random, odd ? 2.0 : 0.7));
    }
  }
  AdviceFitParams p;
  p.min_leaf_maps = 3;
  EXPECT_TRUE(fitAdviceModel(cases, p).rules.empty());
  p.min_leaf_maps = 2;
  const AdviceModel m = fitAdviceModel(cases, p);
  ASSERT_EQ(m.rules.size(), 1u);
  for (const AdviceRule& r : m.rules) EXPECT_GE(r.maps, 2u);
  EXPECT_EQ(m.advise(cases.front().input).choice, SolverChoice::Cbs);
  EXPECT_EQ(m.advise(cases.back().input).choice, SolverChoice::Cbswp);
}

TEST(AdviceModelText, RoundTripsAndPredictsTheSame) {
  AdviceModel m = fitAdviceModel(densityTable());
  m.source = "synthetic";
  const std::string text = adviceModelText(m);
  EXPECT_NE(text.find("mrmp-advice-model 1"), std::string::npos);
  EXPECT_NE(text.find("# fitted on synthetic"), std::string::npos);
  const AdviceModel back = parseAdviceModel(text, "model.txt");
  EXPECT_EQ(back.maps, m.maps);
  ASSERT_EQ(back.rules.size(), m.rules.size());
  for (std::size_t i = 0; i < m.rules.size(); ++i) {
    ASSERT_EQ(back.rules[i].conditions.size(), m.rules[i].conditions.size());
    for (std::size_t j = 0; j < m.rules[i].conditions.size(); ++j) {
      EXPECT_EQ(back.rules[i].conditions[j].feature, m.rules[i].conditions[j].feature);
      EXPECT_EQ(back.rules[i].conditions[j].threshold, m.rules[i].conditions[j].threshold);
    }
  }
  for (const AdviceCase& c : densityTable()) {
    EXPECT_EQ(back.advise(c.input).choice, m.advise(c.input).choice);
  }
}

TEST(AdviceModelText, HandWrittenRulesApplyInOrder) {
  const AdviceModel m = parseAdviceModel(
      "# a hand-written model\n"
      "mrmp-advice-model 1\n"
      "\n"
      "rule class_mixed > 0.5 and resolution <= 1.5 -> cbs   # city maps at r = 1\n"
      "rule agents <= 12 -> CBS\n"
      "otherwise cbswp\n",
      "hand.txt");
  EXPECT_EQ(m.advise(input(TopologyClass::Mixed, 40, 1, 5000)).choice, SolverChoice::Cbs);
  EXPECT_EQ(m.advise(input(TopologyClass::Mixed, 40, 2, 5000)).choice, SolverChoice::Cbswp);
  EXPECT_EQ(m.advise(input(TopologyClass::Open, 8, 2, 5000)).choice, SolverChoice::Cbs);
  const Advice a = m.advise(input(TopologyClass::Open, 40, 2, 5000));
  EXPECT_EQ(a.choice, SolverChoice::Cbswp);
  EXPECT_TRUE(a.path.empty());
}

void expectParseError(const std::string& text, const std::string& where, const std::string& what) {
  try {
    parseAdviceModel(text, "m.txt");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ParseError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(where, 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(AdviceModelText, MalformedModelsNameTheLine) {
  expectParseError("", "m.txt: ", "empty advice model");
  expectParseError("rule agents <= 3 -> cbs\n", "m.txt:1: ", "not an advice model");
  expectParseError("mrmp-advice-model 2\n", "m.txt:1: ", "not an advice model");
  const std::string h = "mrmp-advice-model 1\n";
  expectParseError(h + "rule agentz <= 3 -> cbs\notherwise cbs\n",
                   "m.txt:2: ", "unknown feature 'agentz'");
  expectParseError(h + "rule agents < 3 -> cbs\notherwise cbs\n", "m.txt:2: ", "expected <= or >");
  expectParseError(h + "rule agents <= three -> cbs\notherwise cbs\n",
                   "m.txt:2: ", "expected a finite number");
  expectParseError(h + "rule agents <= nan -> cbs\notherwise cbs\n",
                   "m.txt:2: ", "expected a finite number");
  expectParseError(h + "rule agents <= 3 -> pp\notherwise cbs\n",
                   "m.txt:2: ", "unknown solver 'pp'");
  expectParseError(h + "rule agents <= 3 or resolution > 1 -> cbs\notherwise cbs\n",
                   "m.txt:2: ", "expected 'and' or '->'");
  expectParseError(h + "rule agents <= 3 cbs\notherwise cbs\n", "m.txt:2: ", "expected 'and'");
  expectParseError(h + "rule agents <= 3 ->\notherwise cbs\n", "m.txt:2: ", "-> cbs|cbswp");
  expectParseError(h + "rule agents <= 3 -> cbs\n", "m.txt:2: ", "no 'otherwise' line");
  expectParseError(h + "otherwise cbs\nrule agents <= 3 -> cbs\n",
                   "m.txt:3: ", "nothing may follow");
  expectParseError(h + "when agents <= 3 -> cbs\notherwise cbs\n",
                   "m.txt:2: ", "unknown line 'when'");
}

TEST(AdviceEvaluation, LeaveOneMapOutSplitsExcludeTheHeldOutMap) {
  std::vector<AdviceCase> cases = densityTable();
  cases.push_back(outcome("zeta", 4, 0.1, 0.2));
  const std::vector<MapSplit> splits = leaveOneMapOutSplits(cases);
  ASSERT_EQ(splits.size(), 7u);
  std::set<std::string> held;
  for (const MapSplit& s : splits) {
    held.insert(s.held_out);
    EXPECT_EQ(s.fit.size() + s.test.size(), cases.size());
    EXPECT_FALSE(s.test.empty());
    for (const std::size_t i : s.fit) EXPECT_NE(cases[i].map, s.held_out);
    for (const std::size_t i : s.test) EXPECT_EQ(cases[i].map, s.held_out);
  }
  EXPECT_EQ(held.size(), 7u);
}

TEST(AdviceEvaluation, TheLearnedPolicyNeverSeesTheMapItPredicts) {
  // Three maps where CBS is faster and one, told apart by its bc_cv alone, where only CBSw/P
  // solves. Fitted on all four maps, a tree can learn the odd map; fitted without it (as
  // leave-one-map-out must), it cannot, and picks CBS there.
  std::vector<AdviceCase> cases;
  for (int m = 0; m < 4; ++m) {
    for (int k = 4; k <= 80; k += 4) {
      cases.push_back(m < 3 ? outcome("m" + std::to_string(m), k, 0.1, 0.2, TopologyClass::Random,
                                      0.7 + 0.1 * m)
                            : outcome("odd", k, -1, 0.5, TopologyClass::Random, 3.0));
    }
  }
  AdviceFitParams fit;
  fit.min_leaf_maps = 1;
  const AdviceModel all = fitAdviceModel(cases, fit);
  EXPECT_EQ(all.advise(cases.back().input).choice, SolverChoice::Cbswp);

  const AdviceEvaluation ev = evaluateAdvice(cases, AdviceParams{}, nullptr, fit);
  EXPECT_EQ(ev.learned_policy, "leave-one-map-out");
  EXPECT_EQ(ev.cases, cases.size());
  ASSERT_EQ(ev.per_map.size(), 4u);
  const auto odd = std::find_if(ev.per_map.begin(), ev.per_map.end(),
                                [](const auto& p) { return p.first == "odd"; });
  ASSERT_NE(odd, ev.per_map.end());
  EXPECT_EQ(odd->second.learned.cases, 20u);
  EXPECT_EQ(odd->second.learned.solved, 0u);
  // The constant policies and the flowchart (random -> CBSw/P) on the same cases.
  EXPECT_EQ(ev.all.always_cbs.solved, 60u);
  EXPECT_EQ(ev.all.always_cbs.faster, 60u);
  EXPECT_EQ(ev.all.always_cbswp.solved, 80u);
  EXPECT_EQ(ev.all.always_cbswp.faster, 20u);
  EXPECT_EQ(ev.all.flowchart.solved, 80u);
  EXPECT_DOUBLE_EQ(ev.all.always_cbswp.fasterRate(), 0.25);

  // A given model is used as it is, and cases of maps it was fitted on are counted.
  const AdviceEvaluation given = evaluateAdvice(cases, AdviceParams{}, &all);
  EXPECT_EQ(given.learned_policy, "model");
  EXPECT_EQ(given.learned_in_sample, cases.size());
  EXPECT_EQ(given.all.learned.solved, 80u);
}

}  // namespace
}  // namespace mrmp
