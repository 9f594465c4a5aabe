#include "mrmp/experiments/report.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/map_topology.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

const char* const kStudyHeader =
    "map_name,resolution,scenario,algorithm,agents,time,cost,evaluated_nodes,total_nodes\n";

/// summary.csv as (map, r, algorithm) -> "min max solved [vertices]".
std::map<std::string, std::string> summary(const std::string& dir) {
  const CsvTable t = readCsv(dir + "/summary.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"map", "resolution", "vertices", "algorithm",
                                                "min_agents", "max_agents", "instances_solved"}));
  std::map<std::string, std::string> out;
  for (const auto& r : t.rows) {
    out[r[0] + " " + r[1] + " " + r[3]] = r[4] + " " + r[5] + " " + r[6] + " [" + r[2] + "]";
  }
  return out;
}

TEST(Report, SyntheticStudyCsvGivesKnownMinMax) {
  const ScratchDir dir("report");
  // Scenario 1: CBS solves 4, 8; CBSw/P 4..12. Scenario 2: CBS 4 only; CBSw/P 4, 8.
  // Scenario 3 appears for CBSw/P only: CBS solved nothing there (min 0).
  testing::spit(dir / "study.csv", std::string(kStudyHeader) +
                                       "empty-8-8,1,1,CBS,4,0.01,10,1,1\n"
                                       "empty-8-8,1,1,CBS,8,0.1,22,3,5\n"
                                       "empty-8-8,1,1,PBS,4,0.01,10,1,1\n"
                                       "empty-8-8,1,1,PBS,8,0.02,23,2,3\n"
                                       "empty-8-8,1,1,pbs,12,0.5,40,9,17\n"
                                       "empty-8-8,1,2,CBS,4,0.01,12,1,1\n"
                                       "empty-8-8,1,2,PBS,4,0.01,12,1,1\n"
                                       "empty-8-8,1,2,PBS,8,0.03,25,2,3\n"
                                       "empty-8-8,1,3,PBS,4,0.3,14,2,3\n"
                                       "empty-8-8,2,1,CBS,4,0.2,10.5,4,7\n");
  const ReportOutcome out = writeReport({dir / "study.csv", dir / "out", ""});
  const auto s = summary(dir / "out");
  EXPECT_EQ(s.at("empty-8-8 1 cbs"), "0 8 3 []");
  EXPECT_EQ(s.at("empty-8-8 1 cbswp"), "4 12 6 []");
  // Scenarios 2 and 3 have rows at r = 1 only: at r = 2 they count 0.
  EXPECT_EQ(s.at("empty-8-8 2 cbs"), "0 4 1 []");
  EXPECT_EQ(s.at("empty-8-8 2 cbswp"), "0 0 0 []");
  EXPECT_EQ(out.summary_rows, 4u);
  // Group and map figures (one map: both have runtime, success and cost ratio) and the index.
  EXPECT_EQ(out.figures, 6u);
  const std::string index = testing::slurp(dir / "out/index.md");
  for (const char* f :
       {"summary.csv", "figures/group-empty-runtime.svg", "figures/map-empty-8-8-success.svg",
        "figures/map-empty-8-8-cost-ratio-cbswp.svg"}) {
    EXPECT_NE(index.find(f), std::string::npos) << f;
    if (std::string(f).find(".svg") != std::string::npos) {
      const std::string svg = testing::slurp(dir / ("out/" + std::string(f)));
      EXPECT_EQ(svg.rfind("<svg", 0), 0u) << f;
      EXPECT_NE(svg.find("CBSw/P"), std::string::npos) << f;
    }
  }
  EXPECT_NE(testing::slurp(dir / "out/index.html").find("<img src=\"figures/"), std::string::npos);
  EXPECT_NE(testing::slurp(dir / "out/summary.md").find("| empty-8-8 | 1 |  | 0 | 8 | 4 | 12 |"),
            std::string::npos)
      << testing::slurp(dir / "out/summary.md");
}

TEST(Report, OurFormatCountsOnlyValidSolvedRowsAndFindsVertices) {
  const ScratchDir dir("report_ours");
  MapGenParams p;
  p.width = 5;
  p.height = 4;
  testing::writeMap(dir.path(), "open-5-4", p, 1, 2);
  testing::spit(dir / "maps.csv",
                "map_name,map_file,footprint\nopen-5-4," + (dir / "open-5-4.map") + ",0.5\n");
  // The columns of the version before the representation columns: such files still load.
  std::string csv;
  for (std::size_t i = 0; i < gridResultColumns().size(); ++i) {
    csv += (i ? "," : "") + gridResultColumns()[i];
  }
  const auto row = [](int agents, const char* status, const char* cost, const char* valid,
                      const char* algo) {
    return std::string("open-5-4,2,1,") + algo + "," + std::to_string(agents) + ",0.5," + cost +
           ",1,1," + status + ",,,0,0,0,0,0,1," + valid +
           ",ll_max_expansions=0,1,30,midpoint,abc,h,t\n";
  };
  csv += "\n" + row(2, "solved", "3", "true", "cbs") + row(4, "timeout", "", "", "cbs") +
         row(2, "solved", "3", "false", "pbs") + row(2, "exhausted", "", "", "cbswp") +
         row(2, "infeasible", "", "", "pp");
  testing::spit(dir / "results.csv", csv);
  writeReport({dir / "results.csv", dir / "out", ""});
  const auto s = summary(dir / "out");
  // r = 2 on a 5 x 4 map: (4*2+1) x (3*2+1) lattice points, all free.
  EXPECT_EQ(s.at("open-5-4 2 cbs"), "2 2 1 [63]");
  // Our pbs stays pbs (it is not the study's CBSw/P); an invalid solution counts as unsolved.
  EXPECT_EQ(s.at("open-5-4 2 pbs"), "0 0 0 [63]");
  // An incomplete solver that gave up (exhausted) has not solved, like an infeasible instance.
  EXPECT_EQ(s.at("open-5-4 2 cbswp"), "0 0 0 [63]");
  EXPECT_EQ(s.at("open-5-4 2 pp"), "0 0 0 [63]");
  EXPECT_NE(testing::slurp(dir / "out/index.md").find("INVALID"), std::string::npos);
  EXPECT_EQ(topologyGroup("open-5-4"), "other");
}

TEST(Report, ErrorsNameTheFileAndColumn) {
  const ScratchDir dir("report_bad");
  testing::spit(dir / "a.csv", "map_name,resolution\nx,1\n");
  try {
    writeReport({dir / "a.csv", dir / "out", ""});
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("missing column 'scenario'"), std::string::npos);
    EXPECT_EQ(e.file(), dir / "a.csv");
  }
  testing::spit(dir / "b.csv", std::string(kStudyHeader) + "x,one,1,CBS,4,0.1,3,1,1\n");
  EXPECT_THROW(writeReport({dir / "b.csv", dir / "out", ""}), ParseError);
}

TEST(Report, TopologyGroupsOfTheStudy) {
  EXPECT_EQ(topologyGroup("maze-128-128-10"), "narrow");
  EXPECT_EQ(topologyGroup("room-64-64-8"), "narrow");
  EXPECT_EQ(topologyGroup("Paris_1_256"), "cities");
  EXPECT_EQ(topologyGroup("w_woundedcoast"), "games");
  EXPECT_EQ(topologyGroup("random-16-16-10"), "random");
  EXPECT_EQ(topologyGroup("empty-5-5"), "empty");
  EXPECT_EQ(topologyGroup("warehouse-10-20"), "other");
}

TEST(Report, ReproducesTheStudysTable2FromItsSample) {
  MRMP_REQUIRE_REFERENCE(reference);
  const ScratchDir dir("report_study");
  std::vector<std::string> args = {"report", (reference / "paper-results-sample.csv").string(),
                                   "--out", dir / "out"};
  const auto movingai = testing::movingAiDir();
  if (!movingai.empty()) {
    args.push_back("--maps");
    args.push_back((movingai / "maps").string());
  }
  ASSERT_EQ(testing::runCli(args, dir / "log"), 0) << testing::slurp(dir / "log");
  const auto s = summary(dir / "out");
  const CsvTable table = readCsv((reference / "paper-table2.csv").string());
  int checked = 0;
  for (const auto& r : table.rows) {
    const std::string map = r[table.requireColumn("map")];
    if (map != "empty-16-16" && map != "random-32-32-10" && map != "room-32-32-4") continue;
    const std::string res = r[table.requireColumn("resolution")];
    const std::string states = movingai.empty() ? "" : r[table.requireColumn("states")];
    const std::string cbs = s.at(map + " " + res + " cbs");
    const std::string cbswp = s.at(map + " " + res + " cbswp");
    EXPECT_EQ(cbs.substr(0, cbs.find(' ', cbs.find(' ') + 1)),
              r[table.requireColumn("cbs_min")] + " " + r[table.requireColumn("cbs_max")])
        << map << " r=" << res;
    EXPECT_EQ(cbswp.substr(0, cbswp.find(' ', cbswp.find(' ') + 1)),
              r[table.requireColumn("cbswp_min")] + " " + r[table.requireColumn("cbswp_max")])
        << map << " r=" << res;
    EXPECT_NE(cbs.find("[" + states + "]"), std::string::npos) << cbs;
    ++checked;
  }
  EXPECT_EQ(checked, 9);
  // 3 groups and 3 maps, three figures each.
  EXPECT_NE(testing::slurp(dir / "log").find("18 figures"), std::string::npos)
      << testing::slurp(dir / "log");
}

}  // namespace
}  // namespace mrmp
