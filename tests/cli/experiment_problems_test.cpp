// `mrmp experiment` over robot problems and roadmap representations, end to end: the rows'
// representation columns, validated solutions, one conflict table per (problem, representation),
// resuming, the report grouped by representation, and one-line errors for bad sweep files.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

const std::string kProblem = (testing::dataDir() / "wall-discs-4.yaml").string();

/// Vertices of the problem's lattice at `resolution` points per unit, built here.
std::size_t latticeVertices(int resolution) {
  ProblemSpec spec = parseProblemFile(kProblem);
  spec.roadmap.kind = RoadmapKind::Lattice;
  spec.roadmap.spacing = 1.0 / resolution;
  return buildSetting(spec)->representation.vertices;
}

class ExperimentProblemsTest : public testing::CliTest {
 protected:
  void write(const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
  }
};

TEST_F(ExperimentProblemsTest, ProblemsTimesRoadmapsEndToEnd) {
  write("sweep.yaml", "name: reps\nproblems: [" + kProblem +
                          "]\nroadmaps:\n"
                          "  - {kind: prm, vertices: [20, 40], k: 6, seed: 2}\n"
                          "  - {kind: lattice, resolution: [1, 2]}\n"
                          "solvers: [cbs, cbswp]\nagents: [1, 2, 4]\ntime_limit: 20\n");
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --dry-run"), 0) << err();
  EXPECT_NE(out().find("8 series (problems x roadmaps x solvers x seeds = 1 x 4 x 2 x 1)"),
            std::string::npos)
      << out();
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 2 --out '" + path("out") + "'"), 0)
      << err();
  // 24 instances, one conflict table per representation (before: one per instance).
  EXPECT_NE(out().find("24 instances run"), std::string::npos) << out();
  EXPECT_NE(out().find("4 conflict tables built"), std::string::npos) << out();

  const CsvTable t = readCsv(path("out/results.csv"));
  ASSERT_EQ(t.header, resultColumns());
  ASSERT_EQ(t.rows.size(), 24u);
  const std::map<std::string, std::size_t> vertices = {
      {"prm vertices=20;k=6;seed=2", 20},
      {"prm vertices=40;k=6;seed=2", 40},
      {"lattice resolution=1", latticeVertices(1)},
      {"lattice resolution=2", latticeVertices(2)}};
  EXPECT_EQ(vertices.at("lattice resolution=1"), 8u);  // 3 x 3 inner points, one in the wall
  std::map<std::string, std::set<std::string>> table_times;
  std::map<std::string, int> rows_of;
  for (const auto& fields : t.rows) {
    const ResultRow r = rowFromFields(fields);
    const std::string rep = r.roadmap + " " + r.roadmap_params;
    SCOPED_TRACE(rep + " " + r.algorithm + " " + std::to_string(r.agents));
    ASSERT_EQ(vertices.count(rep), 1u);
    ++rows_of[rep];
    EXPECT_EQ(r.map_name, "wall-discs-4");
    EXPECT_EQ(r.edge_check, "swept");  // the problem file's
    EXPECT_EQ(r.resolution, r.roadmap == "lattice" ? std::stoi(r.roadmap_params.substr(11)) : 1);
    EXPECT_EQ(r.roadmap_vertices, std::optional<std::uint64_t>(vertices.at(rep)));
    ASSERT_TRUE(r.roadmap_edges.has_value());
    EXPECT_GT(*r.roadmap_edges, 0u);
    ASSERT_TRUE(r.roadmap_s && r.conflict_table_s);
    EXPECT_GT(*r.conflict_table_s, 0.0);
    table_times[rep].insert(fields[31]);
    // Every solution was validated in its child, and every instance's setup worked.
    EXPECT_NE(r.status, "error");
    EXPECT_NE(r.status, "crash");
    if (r.solved()) {
      EXPECT_EQ(r.valid, std::optional<bool>(true));
      EXPECT_EQ(r.cost, std::optional<double>(double(*r.soc_steps)));  // timesteps
    }
    if (r.agents == 1) {
      EXPECT_TRUE(r.solved());
    }
  }
  EXPECT_EQ(rows_of.size(), 4u);
  // Every row of a representation used the same table: one build time, recorded once.
  for (const auto& [rep, times] : table_times) EXPECT_EQ(times.size(), 1u) << rep;

  // A rerun finds every instance done and builds nothing.
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 2 --out '" + path("out") + "'"), 0)
      << err();
  EXPECT_NE(out().find("0 instances run"), std::string::npos) << out();
  EXPECT_NE(out().find("24 already in the results"), std::string::npos) << out();
  EXPECT_EQ(out().find("conflict tables built"), std::string::npos) << out();

  // The report: Table II per representation, with the recorded vertex counts.
  ASSERT_EQ(run("report '" + path("out/results.csv") + "' --out '" + path("report") + "'"), 0)
      << err();
  const CsvTable summary = readCsv(path("report/summary.csv"));
  ASSERT_EQ(summary.rows.size(), 8u);
  EXPECT_EQ(summary.header[2], "roadmap");
  EXPECT_EQ(summary.rows[0][2], "prm vertices=20;k=6;seed=2");
  EXPECT_EQ(summary.rows[0][3], "20");
  EXPECT_EQ(summary.rows[7][2], "lattice resolution=2");
  EXPECT_EQ(summary.rows[7][3], std::to_string(latticeVertices(2)));
}

TEST_F(ExperimentProblemsTest, GeneratedProblemsAreWrittenAndRun) {
  const std::string data = testing::dataDir().string();
  write("sweep.yaml", "problems:\n  - generator: {workspace: " + data +
                          "/wall.obj, bounds: [0, 0, 4, 4], robots: [" + data +
                          "/../../robots/models/disc.urdf], count: 3, seeds: [1, 2]}\n"
                          "roadmaps: [{kind: lattice, resolution: [1, 2]}]\n"
                          "solvers: [cbs]\nagents: [1, 3]\ntime_limit: 20\n");
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 2 --out '" + path("out") + "'"), 0)
      << err();
  EXPECT_NE(out().find("4 conflict tables built"), std::string::npos) << out();
  for (const char* f : {"out/problems/wall-3-1.yaml", "out/problems/wall-3-2.yaml"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(path(f))) << f;
  }
  const CsvTable t = readCsv(path("out/results.csv"));
  ASSERT_EQ(t.rows.size(), 8u);
  std::set<int> scenarios;
  for (const auto& fields : t.rows) {
    const ResultRow r = rowFromFields(fields);
    EXPECT_EQ(r.map_name, "wall-3");
    EXPECT_EQ(r.roadmap, "lattice");
    scenarios.insert(r.scenario);
    // The generator puts every start and goal on both lattices, each goal reachable.
    EXPECT_NE(r.status, "error") << testing::CliTest::slurp(path("out/results.csv"));
    if (r.agents == 1) {
      EXPECT_TRUE(r.solved());
    }
    if (r.solved()) {
      EXPECT_EQ(r.valid, std::optional<bool>(true));
    }
  }
  EXPECT_EQ(scenarios, (std::set<int>{1, 2}));
}

TEST_F(ExperimentProblemsTest, GridSweepsResumeIntoResultsFilesOfTheOlderColumns) {
  std::filesystem::copy_file(testing::dataDir() / "open-4x4.map", path("open-4x4.map"));
  std::filesystem::copy_file(testing::dataDir() / "open-4x4.scen", path("open-4x4-random-1.scen"));
  write("sweep.yaml",
        "maps: [open-4x4.map]\nscenarios: {dir: ., ids: [1]}\nresolutions: [1]\n"
        "solvers: [cbs]\nagents: [1, 2]\ntime_limit: 10\n");
  const std::string sweep = "experiment '" + path("sweep.yaml") + "' --out '" + path("out") + "'";
  ASSERT_EQ(run(sweep), 0) << err();
  // The file as the version before the representation columns wrote it, its 2-agent row not
  // yet run.
  CsvTable t = readCsv(path("out/results.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][26], "grid");
  EXPECT_EQ(t.rows[0][27], "resolution=1");
  EXPECT_EQ(t.rows[0][28], "16");  // the 4 x 4 grid's vertices
  t.header = gridResultColumns();
  if (t.rows[0][4] != "1") std::swap(t.rows[0], t.rows[1]);
  t.rows.resize(1);
  t.rows[0].resize(gridResultColumns().size());
  ASSERT_EQ(t.rows[0][4], "1");
  writeCsv(t, path("out/results.csv"));
  ASSERT_EQ(run(sweep), 0) << err();
  EXPECT_NE(out().find("1 instances run"), std::string::npos) << out();
  EXPECT_NE(out().find("1 already in the results"), std::string::npos) << out();
  const CsvTable resumed = readCsv(path("out/results.csv"));
  EXPECT_EQ(resumed.header, gridResultColumns());
  ASSERT_EQ(resumed.rows.size(), 2u);
  EXPECT_EQ(resumed.rows[1][4], "2");
  // report and merge read it.
  EXPECT_EQ(run("report '" + path("out/results.csv") + "' --out '" + path("report") + "'"), 0)
      << err();
  EXPECT_EQ(run("merge '" + path("merged.csv") + "' '" + path("out/results.csv") + "'"), 0)
      << err();
}

TEST_F(ExperimentProblemsTest, ARepresentationThatCannotBeBuiltGivesErrorRows) {
  write("sweep.yaml", "problems: [" + kProblem +
                          "]\nroadmaps: [{kind: prm, vertices: 10000000, k: 1000}, "
                          "{kind: lattice, resolution: 1}]\n"
                          "solvers: [cbs]\nagents: {start: 1, step: 1, max: 2}\ntime_limit: 20\n");
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 2 --out '" + path("out") + "'"), 0)
      << err();
  // The budget stops the PRM before it is built: one error row ends its series, the lattice's
  // runs on.
  EXPECT_NE(err().find("1 agents: error: " + kProblem +
                       ": roadmap.vertices 10,000,000 with k "
                       "1000 give about"),
            std::string::npos)
      << err();
  EXPECT_NE(out().find("1 conflict tables built"), std::string::npos) << out();
  std::map<std::string, std::string> statuses;
  for (const auto& fields : readCsv(path("out/results.csv")).rows) {
    const ResultRow r = rowFromFields(fields);
    statuses[r.roadmap + " " + std::to_string(r.agents)] = r.status;
  }
  EXPECT_EQ(statuses, (std::map<std::string, std::string>{
                          {"prm 1", "error"}, {"lattice 1", "solved"}, {"lattice 2", "solved"}}));
}

TEST_F(ExperimentProblemsTest, ThePrmDensityPresetParses) {
  const std::string preset =
      (std::filesystem::path(MRMP_SOURCE_DIR) / "experiments/presets/prm-density.yaml").string();
  ASSERT_EQ(run("experiment '" + preset + "' --dry-run"), 0) << err();
  EXPECT_NE(out().find("prm-density: 10 series (problems x roadmaps x solvers x seeds = 1 x 5 x "
                       "2 x 1)"),
            std::string::npos)
      << out();
}

TEST_F(ExperimentProblemsTest, BadSweepFilesAreOneLineErrors) {
  const std::string head =
      "problems: [" + kProblem + "]\nsolvers: [cbs]\nagents: [2]\ntime_limit: 5\nroadmaps:\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  - {kind: grid, resolution: [1, 2]}\n",
       ":6: roadmaps[0]: grid roadmaps need MovingAI maps (maps:); " + kProblem +
           " has a mesh workspace"},
      {"  - {kind: voronoi}\n", ":6: roadmaps[0].kind: unknown roadmap kind 'voronoi'"},
      {"  - {kind: prm, vertices: -5}\n",
       ":6: roadmaps[0].vertices: must be in [2, 10000000], got -5"},
  };
  for (const auto& [roadmaps, expected] : cases) {
    write("bad.yaml", head + roadmaps);
    EXPECT_EQ(run("experiment '" + path("bad.yaml") + "' --dry-run"), 2) << roadmaps;
    const std::string e = err();
    EXPECT_NE(e.find("mrmp: error: " + path("bad.yaml") + expected), std::string::npos) << e;
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  }
}

}  // namespace
}  // namespace mrmp
