// Table II's minimum cells on results that list solved instances only (the study's format): a
// scenario of the map with no solved row at a resolution counts 0 there.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/report_data.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

const char* const kStudyHeader =
    "map_name,resolution,scenario,algorithm,agents,time,cost,evaluated_nodes,total_nodes\n";

/// (map, r, solver) -> "min max".
std::map<std::string, std::string> cells(const ReportData& data,
                                         const std::set<int>& scenarios = {}) {
  std::map<std::string, std::string> out;
  for (const SummaryRow& s : summarize(data, nullptr, scenarios)) {
    out[s.map + " " + std::to_string(s.resolution) + " " + s.algorithm] =
        std::to_string(s.min_agents) + " " + std::to_string(s.max_agents);
  }
  return out;
}

// A scratch folder per test, for the results file of its rows.
class ReportTable2 : public ::testing::Test {
 protected:
  // The results file of `rows` (the study's format, header added), loaded.
  ReportData load(const std::string& rows) const {
    testing::spit(dir_ / "results.csv", kStudyHeader + rows);
    return loadReportData(dir_ / "results.csv");
  }

 private:
  const ScratchDir dir_{std::string("table2_") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name()};
};

TEST_F(ReportTable2, AScenarioWithoutASolvedRowAtSomeResolutionCountsZero) {
  // maze: scenarios 1 and 2 solved by both at r = 1. At r = 4 CBS solves scenario 1 only and
  // CBSw/P nothing, so neither has a row of scenario 2 there: both minima are 0.
  const ReportData data = load(
      "maze,1,1,CBS,4,0.1,10,1,1\n"
      "maze,1,1,CBS,8,0.2,20,1,1\n"
      "maze,1,1,PBS,4,0.1,10,1,1\n"
      "maze,1,2,CBS,4,0.1,12,1,1\n"
      "maze,1,2,PBS,4,0.1,12,1,1\n"
      "maze,1,2,PBS,8,0.1,25,1,1\n"
      "maze,4,1,CBS,4,3.5,10,1,1\n");
  const auto c = cells(data);
  EXPECT_EQ(c.at("maze 1 cbs"), "4 8");
  EXPECT_EQ(c.at("maze 1 cbswp"), "4 8");
  EXPECT_EQ(c.at("maze 4 cbs"), "0 4");
  EXPECT_EQ(c.at("maze 4 cbswp"), "0 0");
}

TEST_F(ReportTable2, EveryMapGetsEveryResolutionOfTheStudysFile) {
  // city has no row at r = 2 at all: nothing was solved there.
  const ReportData data = load(
      "city,1,1,CBS,4,0.1,10,1,1\n"
      "city,1,1,PBS,4,0.1,10,1,1\n"
      "empty,1,1,CBS,4,0.1,10,1,1\n"
      "empty,2,1,PBS,4,0.1,10,1,1\n");
  const auto c = cells(data);
  EXPECT_EQ(c.at("city 2 cbs"), "0 0");
  EXPECT_EQ(c.at("city 2 cbswp"), "0 0");
  EXPECT_EQ(c.at("empty 2 cbswp"), "4 4");
  EXPECT_EQ(c.size(), 8u);
}

TEST_F(ReportTable2, AnExplicitScenarioSetCountsScenariosWithoutAnyRow) {
  // Scenario 3 of 1-3 has no row anywhere: only the stated set knows it is missing.
  const ReportData data = load(
      "room,1,1,CBS,4,0.1,10,1,1\n"
      "room,1,1,PBS,8,0.1,10,1,1\n"
      "room,1,2,CBS,12,0.1,10,1,1\n"
      "room,1,2,PBS,8,0.1,10,1,1\n"
      "room,1,4,CBS,40,0.1,10,1,1\n");
  EXPECT_EQ(cells(data).at("room 1 cbs"), "4 40");
  EXPECT_EQ(cells(data).at("room 1 cbswp"), "0 8");  // scenario 4: no CBSw/P row
  const auto c = cells(data, {1, 2, 3});
  EXPECT_EQ(c.at("room 1 cbs"), "0 12");
  EXPECT_EQ(c.at("room 1 cbswp"), "0 8");
  const auto d = cells(data, {1, 2});
  EXPECT_EQ(d.at("room 1 cbs"), "4 12");
  EXPECT_EQ(d.at("room 1 cbswp"), "8 8");
}

TEST_F(ReportTable2, ScenarioSetsParseRangesAndRejectTheRest) {
  EXPECT_EQ(parseScenarioSet("1-25").size(), 25u);
  EXPECT_EQ(parseScenarioSet("1,3,5-7"), (std::set<int>{1, 3, 5, 6, 7}));
  EXPECT_EQ(parseScenarioSet("4"), std::set<int>{4});
  for (const char* bad : {"", "0", "3-1", "a", "1,,2", "1-", "-3", "1-2-3", " 1", "2,"}) {
    try {
      parseScenarioSet(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("got '" + std::string(bad) + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST_F(ReportTable2, TheStudysResultsGiveTable2sMinimumCells) {
  MRMP_REQUIRE_REFERENCE(reference);
  const ReportData data = loadReportData((reference / "study-results-train.csv").string());
  std::set<int> all;
  for (int i = 1; i <= 25; ++i) all.insert(i);
  const auto with_set = cells(data, all);
  const auto without = cells(data);
  // The examples.
  EXPECT_EQ(with_set.at("maze-32-32-2 4 cbswp").substr(0, 2), "0 ");
  EXPECT_EQ(with_set.at("Boston_0_256 4 cbs").substr(0, 2), "0 ");
  EXPECT_EQ(with_set.at("Boston_0_256 4 cbswp").substr(0, 2), "0 ");
  const CsvTable table = readCsv((reference / "paper-table2.csv").string());
  int checked = 0, zeros = 0;
  for (const auto& r : table.rows) {
    const std::string map = r[table.requireColumn("map")];
    const std::string res = r[table.requireColumn("resolution")];
    for (const std::string solver : {"cbs", "cbswp"}) {
      const auto it = with_set.find(map + " " + res + " " + solver);
      if (it == with_set.end()) continue;  // a map of the held-out set
      const std::string expected =
          r[table.requireColumn(solver + "_min")] + " " + r[table.requireColumn(solver + "_max")];
      ++checked;
      // The published table prints 5 for this cell; the published data say 4 (reference README).
      if (map == "maze-32-32-4" && res == "2" && solver == "cbswp") {
        EXPECT_EQ(it->second, "4 16");
        continue;
      }
      EXPECT_EQ(it->second, expected) << map << " r=" << res << " " << solver;
      if (expected.rfind("0 ", 0) != 0) continue;
      ++zeros;
      // Without the stated set, a scenario that no row of the map mentions is unknown: only
      // maze-128-128-2 and brc202d at r = 1 (CBS) have such scenarios in the published data.
      if ((map == "maze-128-128-2" || map == "brc202d") && res == "1" && solver == "cbs") continue;
      EXPECT_EQ(without.at(map + " " + res + " " + solver), expected)
          << map << " r=" << res << " " << solver << " without --scenarios";
    }
  }
  EXPECT_EQ(checked, 120);  // 20 maps x 3 resolutions x 2 solvers
  EXPECT_EQ(zeros, 44);
}

}  // namespace
}  // namespace mrmp
