#include "mrmp/experiments/results_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/results_merge.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

ResultRow row(const std::string& map, int agents, bool solved) {
  ResultRow r;
  r.map_name = map;
  r.resolution = 2;
  r.scenario = 3;
  r.algorithm = "cbswp";
  r.agents = agents;
  r.time_s = 0.125;
  r.status = solved ? "solved" : "timeout";
  if (solved) {
    r.soc_steps = 45;
    r.cost = 22.5;
    r.makespan = 12;
    r.valid = true;
  }
  r.params = "ll_max_expansions=0";
  r.seed = 7;
  r.time_limit = 30;
  r.edge_check = "midpoint";
  r.git_revision = "abc1234";
  r.host = "host, with \"comma\"";
  r.timestamp = "2024-01-01T00:00:00Z";
  return r;
}

TEST(ResultRow, RoundTripsThroughCsv) {
  const ResultRow r = row("empty-8-8", 12, true);
  const std::string line = csvLine(toFields(r));
  EXPECT_EQ(line.rfind("empty-8-8,2,3,cbswp,12,0.125,22.5,0,0,solved,45,12,", 0), 0u) << line;
  const ResultRow back = rowFromFields(splitCsvLine(line.substr(0, line.size() - 1)));
  EXPECT_EQ(toFields(back), toFields(r));
  EXPECT_EQ(back.host, r.host);
  const ResultRow failed = rowFromFields(toFields(row("x", 4, false)));
  EXPECT_FALSE(failed.cost.has_value());
  EXPECT_FALSE(failed.valid.has_value());
  std::vector<std::string> bad = toFields(r);
  bad[4] = "many";
  EXPECT_THROW(rowFromFields(bad), InputError);
  EXPECT_EQ(resultColumns().size(), 32u);
  EXPECT_EQ(resultColumns()[8], "total_nodes");
  EXPECT_EQ(resultColumns()[26], "roadmap");
  // The representation columns come last, so older files' header is a prefix of ours.
  EXPECT_EQ(gridResultColumns(),
            std::vector<std::string>(resultColumns().begin(), resultColumns().begin() + 26));
}

TEST(ResultsFile, HeaderOnceRowsAppendedPartialLineDropped) {
  const ScratchDir dir("results");
  const std::string path = dir / "results.csv";
  {
    ResultsFile f(path);
    EXPECT_TRUE(f.existing().empty());
    f.append(row("a", 4, true));
    f.append(row("a", 8, false));
  }
  // A writer killed in the middle of a row leaves a fragment without '\n'.
  testing::spit(path, testing::slurp(path) + "a,2,3,cbswp,12,0.1");
  {
    ResultsFile f(path);
    ASSERT_EQ(f.existing().size(), 2u);
    EXPECT_TRUE(f.existing()[0].solved());
    EXPECT_FALSE(f.existing()[1].solved());
    f.append(row("a", 12, true));
  }
  const std::string text = testing::slurp(path);
  EXPECT_EQ(text.rfind(csvLine(resultColumns()), 0), 0u);
  EXPECT_EQ(text.find("map_name", 1), std::string::npos) << "header written twice";
  EXPECT_EQ(testing::countLines(path), 4);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(readCsv(path).rows.size(), 3u);
}

TEST(ResultsFile, RejectsAnotherHeader) {
  const ScratchDir dir("results_header");
  testing::spit(dir / "results.csv", "a,b\n1,2\n");
  EXPECT_THROW(ResultsFile(dir / "results.csv"), ParseError);
}

TEST(Csv, QuotesAndReadErrors) {
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"x\""), "\"say \"\"x\"\"\"");
  EXPECT_EQ(splitCsvLine("1,\"a,b\",\"q\"\"\",")[1], "a,b");
  EXPECT_EQ(splitCsvLine("1,\"a,b\",\"q\"\"\",")[2], "q\"");
  EXPECT_EQ(splitCsvLine("1,\"a,b\",\"q\"\"\",").size(), 4u);
  const ScratchDir dir("csv");
  testing::spit(dir / "bad.csv", "a,b\n1,2\n1,2,3\n");
  try {
    readCsv(dir / "bad.csv");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_THROW(readCsv(dir / "missing.csv"), ParseError);
}

TEST(Merge, DeduplicatesAndSortsNumerically) {
  CsvTable a;
  a.file = "a.csv";
  a.header = {"map_name", "resolution", "scenario", "algorithm", "agents", "time"};
  a.rows = {{"m", "1", "10", "cbs", "12", "0.1"}, {"m", "1", "2", "cbs", "8", "0.2"}};
  CsvTable b = a;
  b.file = "b.csv";
  b.rows = {{"m", "1", "2", "cbs", "8", "0.9"}, {"m", "1", "2", "cbs", "4", "0.3"}};
  const CsvTable m = mergeResultTables({a, b});
  ASSERT_EQ(m.rows.size(), 3u);
  EXPECT_EQ(m.rows[0][4], "4");
  EXPECT_EQ(m.rows[1][5], "0.2");  // the first occurrence of a key is kept
  EXPECT_EQ(m.rows[2][2], "10");   // scenario 10 after 2
  CsvTable c = a;
  c.file = "c.csv";
  c.header.back() = "runtime";
  try {
    mergeResultTables({a, c});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mrmp
