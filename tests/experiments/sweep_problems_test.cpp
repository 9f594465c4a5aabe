// Sweeps over robot problems and roadmap representations: the sweep file's problems and roadmaps,
// results files with and without the representation columns (resume, merge, report), and the
// report grouped by representation.

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/report.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/result_row.hpp"
#include "mrmp/experiments/results_file.hpp"
#include "mrmp/experiments/results_merge.hpp"
#include "mrmp/experiments/series_schedule.hpp"
#include "mrmp/experiments/sweep_config.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

const std::string kProblem = (testing::dataDir() / "wall-discs-4.yaml").string();

class SweepProblemsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MapGenParams p;
    p.width = 6;
    p.height = 6;
    testing::writeMap(dir_.path(), "a-6-6", p, 1, 4);
    // A team with SE(2) configurations, which lattices cannot take.
    const std::string data = testing::dataDir().string();
    testing::spit(dir_ / "se2.yaml",
                  "workspace: {meshes: [{file: " + data +
                      "/wall.obj}], bounds: [0, 0, 4, 4]}\n"
                      "robots:\n  - {name: d0, urdf: " +
                      data +
                      "/../../robots/models/disc.urdf, start: [1, 1, 0], goal: [3, 3, 0]}\n"
                      "rotation: true\nroadmap: {kind: prm, vertices: 20}\n");
  }

  SweepConfig parse(const std::string& yaml) {
    return parseSweepConfig(yaml, "sweep.yaml", dir_.path().string(),
                            [](const std::string&) { return std::nullopt; });
  }

  /// The message of the error parsing `yaml` raises (fails the test when none).
  std::string error(const std::string& yaml) {
    try {
      parse(yaml);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << yaml;
    return {};
  }

  static std::string sweep(const std::string& roadmaps, const std::string& problems = {}) {
    return "problems: [" + (problems.empty() ? kProblem : problems) +
           "]\nsolvers: [cbs, cbswp]\nagents: [1, 2]\ntime_limit: 5\nroadmaps:\n" + roadmaps;
  }

  ScratchDir dir_{"problems"};
};

TEST_F(SweepProblemsTest, ParsesProblemsAndTheRepresentationAxis) {
  const SweepConfig c =
      parse(sweep("  - {kind: prm, vertices: [100, 200], k: 10, seeds: [1, 2]}\n"
                  "  - {kind: prm_star, vertices: 50, seed: 4}\n"
                  "  - {kind: lattice, resolution: [1, 2]}\n"));
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_EQ(c.problems[0].name, "wall-discs-4");
  EXPECT_EQ(c.problems[0].robots, 4);
  EXPECT_TRUE(c.problems[0].mesh_workspace);
  ASSERT_EQ(c.roadmaps.size(), 7u);
  EXPECT_EQ(c.roadmaps[0].paramsText(), "vertices=100;k=10;seed=1");
  EXPECT_EQ(c.roadmaps[1].paramsText(), "vertices=100;k=10;seed=2");
  EXPECT_EQ(c.roadmaps[3].paramsText(), "vertices=200;k=10;seed=2");
  EXPECT_EQ(c.roadmaps[4].kindName(), "prm_star");
  EXPECT_EQ(c.roadmaps[4].paramsText(), "vertices=50;seed=4");
  EXPECT_EQ(c.roadmaps[6].kindName(), "lattice");
  EXPECT_EQ(c.roadmaps[6].paramsText(), "resolution=2");
  EXPECT_EQ(c.roadmaps[6].apply(RoadmapSpec{}).spacing, 0.5);
  EXPECT_TRUE(c.maps.empty());
  // One series per (problem, representation, solver, seed), keyed by the representation.
  const std::vector<Series> series = planSeries(c);
  ASSERT_EQ(series.size(), 14u);
  EXPECT_EQ(series[0].key(),
            "wall-discs-4|1|1|cbs|" + series[0].params_text + "|1|prm|vertices=100;k=10;seed=1");
  EXPECT_EQ(series[13].resolution, 2);
  EXPECT_EQ(series[13].roadmap.kindName(), "lattice");
}

TEST_F(SweepProblemsTest, GridRoadmapsAreTheMapsResolutions) {
  const SweepConfig c = parse(
      "maps: [a-6-6.map]\nscenarios: {dir: ., ids: [1]}\nsolvers: [cbs]\nagents: [2]\n"
      "time_limit: 5\nroadmaps: [{kind: grid, resolution: [4, 1, 2]}]\n");
  EXPECT_EQ(c.resolutions, (std::vector<int>{1, 2, 4}));
  EXPECT_TRUE(c.roadmaps.empty());
  // Grid series keep the keys of grid sweeps (and so of older results files).
  EXPECT_EQ(planSeries(c)[0].key(), "a-6-6|1|1|cbs|" + planSeries(c)[0].params_text + "|1");
}

TEST_F(SweepProblemsTest, BadCombinationsAndValuesNameTheFileAndLine) {
  const std::string se2 = dir_ / "se2.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {sweep("  - {kind: octree, resolution: 2}\n"),
       "sweep.yaml:6: roadmaps[0].kind: unknown roadmap kind 'octree' (known: grid, prm, "
       "prm_star, lattice)"},
      {sweep("  - {kind: lattice, resolution: 1}\n  - {kind: grid, resolution: [1, 2]}\n"),
       "sweep.yaml:7: roadmaps[1]: grid roadmaps need MovingAI maps (maps:); " + kProblem +
           " has a mesh workspace (problems take prm, prm_star or lattice)"},
      {sweep("  - {kind: prm, vertices: [100, 0]}\n"),
       "sweep.yaml:6: roadmaps[0].vertices: must be in [2, 10000000], got 0"},
      {sweep("  - {kind: prm, vertices: [100, 100]}\n"),
       "sweep.yaml:6: roadmaps[0].vertices: 100 listed twice"},
      {sweep("  - {kind: lattice, resolution: 0.5}\n"),
       "sweep.yaml:6: roadmaps[0].resolution: expected an integer, got '0.5'"},
      {sweep("  - {kind: lattice, resolution: 2, k: 4}\n"),
       "sweep.yaml:6: roadmaps[0].k: not a parameter of lattice roadmaps (known: kind, "
       "resolution)"},
      {sweep("  - {kind: prm_star, vertices: 50, k: 4}\n"),
       "sweep.yaml:6: roadmaps[0].k: not a parameter of prm_star roadmaps"},
      {sweep("  - {kind: prm, vertices: 50, seed: 1, seeds: [2]}\n"),
       "sweep.yaml:6: roadmaps[0].seeds: give seed or seeds, not both"},
      {sweep("  - {kind: prm, vertices: 50}\n  - {kind: prm, vertices: 50, k: 10}\n"),
       "sweep.yaml:7: roadmaps[1]: prm vertices=50;k=10;seed=1 listed twice"},
      {sweep("  - {kind: lattice, resolution: 2}\n", se2),
       "sweep.yaml:6: roadmaps (lattice): lattice roadmaps are R2, but " + se2 +
           " has rotation: true"},
      {sweep("  - {kind: prm, vertices: 50}\n", dir_ / "missing.yaml"),
       "sweep.yaml:1: problems[0]: no such problem file: " + dir_ / "missing.yaml"},
      {"maps: [a-6-6.map]\nscenarios: {dir: ., ids: [1]}\nsolvers: [cbs]\nagents: [2]\n"
       "time_limit: 5\nroadmaps: [{kind: prm, vertices: 50}]\n",
       "sweep.yaml:6: roadmaps (prm): prm roadmaps need robot problems (problems:); MovingAI "
       "maps take kind grid"},
      {"problems: [" + kProblem + "]\nsolvers: [cbs]\nagents: [2]\ntime_limit: 5\n",
       "sweep.yaml:1: roadmaps: problems need roadmaps of kind prm, prm_star or lattice"},
      {sweep("  - {kind: prm, vertices: 50}\n") + "resolutions: [1]\n",
       "sweep.yaml:7: resolutions: grid roadmaps need MovingAI maps (maps:)"},
      {"problems: [" + kProblem + "]\nsolvers: [auto]\nagents: [2]\ntime_limit: 5\n" +
           "roadmaps: [{kind: prm}]\n",
       "sweep.yaml:2: solvers: auto advises on MovingAI maps only"},
      {"solvers: [cbs]\nagents: [2]\ntime_limit: 5\n",
       "sweep.yaml:1: maps: required (or problems)"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string what = error(yaml);
    EXPECT_EQ(what.rfind(expected, 0), 0u) << "got:      " << what << "\nexpected: " << expected;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

/// A row of the version before the representation columns (26 fields).
std::string oldRow(const std::string& map, int resolution, int agents, const std::string& status) {
  return map + "," + std::to_string(resolution) + ",1,cbs," + std::to_string(agents) + ",0.5," +
         (status == "solved" ? "3" : "") + ",1,1," + status +
         ",,,0,0,0,0,0,1,,ll_max_expansions=0,1,30,midpoint,abc,h,t\n";
}

std::string oldHeader() { return csvLine(gridResultColumns()); }

TEST(RepresentationResults, OldFilesResumeInTheirOwnColumns) {
  const ScratchDir dir("old_resume");
  const std::string file = dir / "results.csv";
  testing::spit(file, oldHeader() + oldRow("m", 2, 4, "solved"));
  {
    ResultsFile results(file);
    ASSERT_EQ(results.existing().size(), 1u);
    const ResultRow& r = results.existing()[0];
    EXPECT_EQ(r.roadmap, "grid");
    EXPECT_EQ(r.roadmap_params, "resolution=2");
    EXPECT_FALSE(r.roadmap_vertices.has_value());
    EXPECT_EQ(rowSeriesKey(r), seriesKey("m", 2, 1, "cbs", "ll_max_expansions=0", 1));
    ResultRow grid = r;
    grid.agents = 8;
    grid.roadmap_vertices = 100;
    results.append(grid);
    ResultRow prm = r;
    prm.roadmap = "prm";
    prm.roadmap_params = "vertices=100;k=10;seed=1";
    EXPECT_THROW(results.append(prm), InputError);
  }
  const CsvTable t = readCsv(file);
  EXPECT_EQ(t.header, gridResultColumns());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][4], "8");
  EXPECT_EQ(ResultsFile(file).existing().size(), 2u);
}

TEST(RepresentationResults, OldAndNewFilesMergeAndReportAlike) {
  const ScratchDir dir("old_merge");
  testing::spit(dir / "old.csv",
                oldHeader() + oldRow("m", 1, 2, "solved") + oldRow("m", 1, 4, "timeout"));
  ResultRow row = rowFromFields(
      splitCsvLine(oldRow("m", 1, 2, "solved").substr(0, oldRow("m", 1, 2, "solved").size() - 1)));
  row.roadmap_vertices = 36;
  ResultRow prm = row;
  prm.map_name = "team";
  prm.roadmap = "prm";
  prm.roadmap_params = "vertices=100;k=10;seed=1";
  prm.roadmap_vertices = 100;
  testing::spit(dir / "new.csv",
                csvLine(resultColumns()) + csvLine(toFields(row)) + csvLine(toFields(prm)));
  const CsvTable merged = mergeResultTables({readCsv(dir / "old.csv"), readCsv(dir / "new.csv")});
  EXPECT_EQ(merged.header, resultColumns());
  // The old grid row and the new one of the same instance are one instance.
  ASSERT_EQ(merged.rows.size(), 3u);
  for (const auto& r : merged.rows) EXPECT_EQ(r.size(), resultColumns().size());
  EXPECT_EQ(merged.rows[0][26], "grid");
  EXPECT_EQ(merged.rows[0][27], "resolution=1");
  // Old files alone merge as before, in their own columns.
  EXPECT_EQ(mergeResultTables({readCsv(dir / "old.csv")}).header, gridResultColumns());

  // The report of an old file equals the report of its rows in the new columns.
  writeCsv(mergeResultTables({readCsv(dir / "old.csv")}), dir / "old-merged.csv");
  CsvTable upgraded = readCsv(dir / "old.csv");
  upgraded.header = resultColumns();
  for (auto& r : upgraded.rows) {
    for (std::string& f : gridRepresentationFields(r[1])) r.push_back(f);
  }
  writeCsv(upgraded, dir / "upgraded.csv");
  writeReport({dir / "old.csv", dir / "report-old", ""});
  writeReport({dir / "upgraded.csv", dir / "report-new", ""});
  for (const char* f : {"summary.csv", "summary.md"}) {
    EXPECT_EQ(testing::slurp(dir / (std::string("report-old/") + f)),
              testing::slurp(dir / (std::string("report-new/") + f)))
        << f;
  }
  EXPECT_EQ(testing::slurp(dir / "report-old/summary.csv").find("roadmap"), std::string::npos);
}

TEST(RepresentationResults, TheReportGroupsByRepresentation) {
  const ScratchDir dir("report_repr");
  std::string csv = csvLine(resultColumns());
  const auto add = [&](const std::string& map, const std::string& kind, const std::string& params,
                       int vertices, int resolution, const std::string& algo, int agents,
                       bool solved) {
    ResultRow r;
    r.map_name = map;
    r.resolution = resolution;
    r.algorithm = algo;
    r.agents = agents;
    r.time_s = 0.01 * agents;
    r.status = solved ? "solved" : "timeout";
    if (solved) {
      r.cost = 10;
      r.soc_steps = 10;
      r.valid = true;
    }
    r.time_limit = 5;
    r.edge_check = "swept";
    r.roadmap = kind;
    r.roadmap_params = params;
    r.roadmap_vertices = vertices;
    r.roadmap_edges = 3 * vertices;
    r.roadmap_s = 0.1;
    r.conflict_table_s = 0.2;
    csv += csvLine(toFields(r));
  };
  for (const char* algo : {"cbs", "cbswp"}) {
    add("team", "prm", "vertices=200;k=10;seed=1", 200, 1, algo, 2, true);
    add("team", "prm", "vertices=200;k=10;seed=1", 200, 1, algo, 4, algo == std::string("cbswp"));
    add("team", "prm", "vertices=50;k=10;seed=1", 50, 1, algo, 2, true);
    add("team", "prm", "vertices=50;k=10;seed=1", 50, 1, algo, 4, false);
    add("team", "lattice", "resolution=2", 81, 2, algo, 2, true);
    add("team", "lattice", "resolution=2", 81, 2, algo, 4, true);
  }
  testing::spit(dir / "results.csv", csv);
  const ReportOutcome outcome = writeReport({dir / "results.csv", dir / "out", "", 3.5, false, ""});
  const CsvTable summary = readCsv(dir / "out/summary.csv");
  EXPECT_EQ(summary.header,
            (std::vector<std::string>{"map", "resolution", "roadmap", "vertices", "algorithm",
                                      "min_agents", "max_agents", "instances_solved"}));
  std::vector<std::string> lines;
  for (const auto& r : summary.rows) {
    std::string line;
    for (const auto& f : r) line += (line.empty() ? "" : " ") + f;
    lines.push_back(line);
  }
  // Representations in order (prm by vertices, then lattice); vertices from the rows.
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "team 1 prm vertices=50;k=10;seed=1 50 cbs 2 2 1",
                       "team 1 prm vertices=50;k=10;seed=1 50 cbswp 2 2 1",
                       "team 1 prm vertices=200;k=10;seed=1 200 cbs 2 2 1",
                       "team 1 prm vertices=200;k=10;seed=1 200 cbswp 4 4 2",
                       "team 2 lattice resolution=2 81 cbs 4 4 2",
                       "team 2 lattice resolution=2 81 cbswp 4 4 2",
                   }));
  // One runtime and one success figure per representation.
  for (const char* stem :
       {"problem-team-prm_vertices_50_k_10_seed_1", "problem-team-prm_vertices_200_k_10_seed_1",
        "problem-team-lattice_resolution_2"}) {
    for (const char* kind : {"-runtime.svg", "-success.svg"}) {
      const std::string file = dir / (std::string("out/figures/") + stem + kind);
      EXPECT_TRUE(std::filesystem::is_regular_file(file)) << file;
    }
  }
  EXPECT_NE(testing::slurp(dir / "out/summary.md").find("| team | 2 | lattice resolution=2 | 81 |"),
            std::string::npos)
      << testing::slurp(dir / "out/summary.md");
  // A PRM has no resolution: its r column is "-" in the Markdown and HTML tables.
  EXPECT_NE(testing::slurp(dir / "out/summary.md")
                .find("| team | - | prm vertices=50;k=10;seed=1 | 50 |"),
            std::string::npos)
      << testing::slurp(dir / "out/summary.md");
  EXPECT_NE(testing::slurp(dir / "out/index.html").find("<td>team</td><td>-</td>"),
            std::string::npos);
  EXPECT_GT(outcome.figures, 0u);
}

}  // namespace
}  // namespace mrmp
