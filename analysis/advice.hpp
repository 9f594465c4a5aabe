#pragma once
/// \file
/// Which constraint style to use for a problem: CBS's motion constraints (conservative:
/// complete and optimal) or CBSw/P's priority constraints (aggressive: faster and solves more in
/// the open, incomplete), from the roadmap's topology (analysis/topology.hpp) and the problem's
/// size.
///
/// Two policies give the advice:
/// - the founding study's decision flowchart (adviseByFlowchart): open or no distinct features
///   (random) -> aggressive; mixed (large open spaces and narrow passages) -> conservative;
///   narrow passages / bottlenecks with small open spaces -> aggressive when the problem is large
///   (many agents for the free space, or a high resolution), otherwise the user's preference
///   between completeness (CBS) and speed (CBSw/P). Its thresholds are AdviceParams;
/// - a learned model (AdviceModel): a depth-limited decision tree over the topology statistics,
///   the agent density and the resolution, fitted on experiment results (fitAdviceModel) and
///   kept as a short rule list in a text file a person can read and edit.
///
/// evaluateAdvice measures both on results: for every case (map, resolution, scenario, agents)
/// that at least one of the two solvers solved, did the policy pick a solver that solved it, and
/// did it pick the faster one? The learned model is judged leave-one-map-out (fitted without the
/// map it predicts), next to the constant policies "always CBS" and "always CBSw/P".
///
/// Library code: nothing here prints or reads the map; building the AdviceInput of a map or a
/// problem file is the caller's (experiments/advice_data.hpp for MovingAI maps).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrmp/analysis/topology.hpp"

namespace mrmp {

/// The two constraint styles the advice chooses between.
enum class SolverChoice : std::uint8_t {
  Cbs,    ///< CBS: motion constraints (conservative; complete and optimal)
  Cbswp,  ///< CBSw/P: priority constraints (aggressive; incomplete, usually faster)
};

/// The solver registry's name: "cbs" or "cbswp".
std::string solverChoiceName(SolverChoice c);

/// "CBS" or "CBSw/P".
std::string solverChoiceLabel(SolverChoice c);

/// The choice a registry name stands for ("cbs", "cbswp"; case-insensitive), or nullopt.
std::optional<SolverChoice> parseSolverChoice(const std::string& name);

/// What the user values when the flowchart leaves it open.
enum class Preference : std::uint8_t {
  Complete,  ///< completeness and optimal costs: CBS
  Fast,      ///< speed: CBSw/P
};

/// "complete" or "fast".
std::string preferenceName(Preference p);

/// Parses "complete" or "fast". Throws InputError otherwise.
Preference parsePreference(const std::string& text);

/// What the advice looks at: the roadmap's topology and the size of the problem.
struct AdviceInput {
  TopologyStats topology;                              ///< statistics of the topology flowchart
  TopologyClass topology_class = TopologyClass::Open;  ///< the class they lead to
  int agents = 0;                                      ///< robots of the problem
  /// Lattice points per cell of a grid roadmap (1 for the classic grid). Roadmaps that are not
  /// grids use the equivalent sqrt(vertices / free_area), so that 1 still means one vertex per
  /// cell of free space.
  double resolution = 1.0;
  /// Free space in cells (grid maps: passable cells) or in squared workspace units.
  double free_area = 0.0;
};

/// Agents per unit of free space: agents / free_area (0 when free_area is not positive). One
/// agent per cell is density 1; the study's "many agents" lie at 0.1 to 0.2.
double agentDensity(const AdviceInput& input);

/// The flowchart's thresholds and the user's preference.
struct AdviceParams {
  /// Narrow topologies: "many agents" when agentDensity exceeds this. The study places the point
  /// where priorities pay off in narrow spaces at 10 to 20 % of the free space occupied; the
  /// default takes the lower end of that band.
  double many_agents_density = 0.10;
  /// Narrow topologies: "high resolution" when the resolution is at least this. The study runs
  /// r = 1 (classic MAPF), 2 and 4; r = 1 is the only one without the finer lattice that makes
  /// motion constraints expensive, so its higher resolutions, 2 and 4, count as high.
  double high_resolution = 2.0;
  /// What the flowchart falls back on for small narrow problems.
  Preference prefer = Preference::Complete;
};

/// One decision on the way to the advice.
struct AdviceStep {
  std::string question;  ///< e.g. "many agents for the free space?"
  std::string evidence;  ///< the numbers, e.g. "density 0.0431 (24 agents / 557 cells) > 0.1"
  bool answer = false;   ///< the question's answer
};

/// The advice and how it was reached.
struct Advice {
  SolverChoice choice = SolverChoice::Cbs;
  std::string policy;            ///< "flowchart" or "model"
  std::vector<AdviceStep> path;  ///< the decisions, in order
  std::string reason;            ///< the conclusion, e.g. "aggressive: open space"
};

/// One line per step ("question evidence: yes|no") and the conclusion.
std::vector<std::string> adviceLines(const Advice& advice);

/// Walks the study's decision flowchart (see the file comment). Throws InputError for
/// thresholds that are not positive and finite.
Advice adviseByFlowchart(const AdviceInput& input, const AdviceParams& params = {});

/// The names of the features a learned model may test, in a fixed order: topology statistics
/// (bc_cv, roughness, high_share, high_chain_share, high_mean_elongation, low_share,
/// low_regions, large_low_share, largest_low_region_cells, median_low_region_cells,
/// free_fraction, topology_vertices), the class as 0/1 indicators (class_open, class_random,
/// class_narrow, class_mixed) and the problem's size (agents, resolution, agent_density,
/// free_area, roadmap_vertices = free_area x resolution^2).
const std::vector<std::string>& adviceFeatureNames();

/// The features of `input`, in adviceFeatureNames() order (free_fraction -1 when unknown).
std::vector<double> adviceFeatures(const AdviceInput& input);

/// An outcome of the experiments: a (map, resolution, scenario, agents) that at least one of
/// the two solvers solved, and its times.
struct AdviceCase {
  std::string map;       ///< the map (the unit of leave-one-map-out)
  int resolution = 1;    ///< resolution of the instance
  std::string scenario;  ///< scenario id
  int agents = 0;        ///< agents of the instance
  AdviceInput input;     ///< what the advice sees
  /// Search seconds of CBS and CBSw/P (index by SolverChoice) when they solved it.
  std::array<std::optional<double>, 2> solved_s;

  /// Whether `c` solved it.
  bool solvedBy(SolverChoice c) const { return solved_s[std::size_t(c)].has_value(); }
  /// Whether `c` solved it no slower than the other solver (which may not have solved it).
  bool fastest(SolverChoice c) const;
};

/// How fitAdviceModel fits its tree.
struct AdviceFitParams {
  int max_depth = 3;                ///< decisions on the way to a leaf (0: one constant rule)
  std::size_t min_leaf_maps = 3;    ///< every leaf holds cases of at least this many maps
  std::size_t min_leaf_cases = 20;  ///< every leaf holds at least this many cases
  /// The loss of a pick that solved the case but more slowly than the other solver (a pick that
  /// did not solve it costs 1, the faster pick 0): 0.5 weighs both questions of the evaluation
  /// equally.
  double slower_loss = 0.5;
  /// A split must lower the total loss by at least this share of the loss of the root.
  double min_gain = 0.005;
};

/// One condition of a rule: feature <= threshold, or feature > threshold.
struct AdviceCondition {
  std::size_t feature = 0;  ///< index in adviceFeatureNames()
  bool greater = false;     ///< false: value <= threshold; true: value > threshold
  double threshold = 0.0;
};

/// One rule: when every condition holds, pick `choice`. The training cases it covered, and
/// their mean loss, are kept as documentation.
struct AdviceRule {
  std::vector<AdviceCondition> conditions;
  SolverChoice choice = SolverChoice::Cbswp;
  std::size_t cases = 0;
  std::size_t maps = 0;
  double mean_loss = 0.0;
};

/// A learned policy: rules tried in order (the leaves of a decision tree, so at most one
/// matches), then a fallback (the largest leaf, whose conditions are left out).
struct AdviceModel {
  std::vector<AdviceRule> rules;
  AdviceRule otherwise;           ///< when no rule matches (its conditions are not used)
  std::vector<std::string> maps;  ///< the maps it was fitted on
  std::size_t cases = 0;          ///< the cases it was fitted on
  std::string source;             ///< results it was fitted on (a comment in the file)

  /// The rule of `input`, with the tested features as the path.
  Advice advise(const AdviceInput& input) const;
};

/// Fits a decision tree to `cases`: each split is the feature threshold that lowers the summed
/// loss of the best pick per side most (losses as in AdviceFitParams), within the depth, leaf
/// size and map-count limits; the leaves become the rules. Thresholds are the shortest decimals
/// between the neighbouring values. Deterministic. An empty set gives "otherwise cbswp".
AdviceModel fitAdviceModel(const std::vector<AdviceCase>& cases,
                           const AdviceFitParams& params = {});

/// The model as text (see parseAdviceModel), with comments saying what each rule covered.
std::string adviceModelText(const AdviceModel& model);

/// Reads a model written by adviceModelText, or by hand:
///
///     # comments and blank lines are ignored; a line may end in a # comment
///     mrmp-advice-model 1
///     maps empty-8-8 room-32-32-4 ...          (optional: the maps it was fitted on)
///     rule agent_density <= 0.012 and class_mixed > 0.5 -> cbs
///     rule resolution > 1.5 -> cbswp
///     otherwise cbswp
///
/// Rules are tried in order; `otherwise` (required, last) applies when none matches. Throws
/// ParseError naming `file` and the line for anything else (an unknown feature or solver, a bad
/// number, a missing `otherwise`).
AdviceModel parseAdviceModel(const std::string& text, const std::string& file);

/// Reads and parses a model file. Throws ParseError (line 0 when it cannot be read).
AdviceModel loadAdviceModel(const std::string& path);

/// How one policy did on a set of cases.
struct PolicyScore {
  std::size_t cases = 0;   ///< cases judged
  std::size_t solved = 0;  ///< the pick solved the case
  std::size_t faster = 0;  ///< the pick was the faster solver (or the only one that solved it)

  /// solved / cases (0 without cases).
  double solvedRate() const;
  /// faster / cases (0 without cases).
  double fasterRate() const;
  /// Counts one pick on `c`.
  void add(const AdviceCase& c, SolverChoice pick);
};

/// The policies side by side, on all cases and per map.
struct AdviceScores {
  PolicyScore flowchart;
  PolicyScore learned;
  PolicyScore always_cbs;
  PolicyScore always_cbswp;
};

/// The evaluation of the advice on a set of cases.
struct AdviceEvaluation {
  std::size_t cases = 0;
  AdviceScores all;
  std::vector<std::pair<std::string, AdviceScores>> per_map;  ///< by map name
  /// "leave-one-map-out" (a tree fitted per held-out map) or "model" (a given model).
  std::string learned_policy;
  /// Cases of maps the given model was fitted on (not an out-of-sample judgement).
  std::size_t learned_in_sample = 0;
};

/// One leave-one-map-out split: the cases of `held_out` to predict, the others to fit on.
struct MapSplit {
  std::string held_out;
  std::vector<std::size_t> fit;   ///< indices of the cases of every other map
  std::vector<std::size_t> test;  ///< indices of the cases of `held_out`
};

/// One split per map of `cases`, by map name.
std::vector<MapSplit> leaveOneMapOutSplits(const std::vector<AdviceCase>& cases);

/// Scores the flowchart (with `params`), the learned policy and the constant policies on
/// `cases`. The learned policy is `model` when given, else leave-one-map-out: for every map, a
/// tree fitted (with `fit`) on the other maps' cases predicts its cases (with a single map there
/// is nothing to fit on, and the fallback cbswp predicts).
AdviceEvaluation evaluateAdvice(const std::vector<AdviceCase>& cases, const AdviceParams& params,
                                const AdviceModel* model = nullptr,
                                const AdviceFitParams& fit = {});

}  // namespace mrmp
