// Hostile results files for `mrmp report` and `mrmp merge`: NaN, infinite or negative times and
// costs, fractional agents, resolution 0, unknown statuses; each an error naming the file, line
// and column. And figures that never hold "nan" or "inf", whatever their data.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/child_process.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/report.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/result_row.hpp"
#include "mrmp/experiments/results_file.hpp"
#include "mrmp/experiments/results_merge.hpp"
#include "mrmp/experiments/svg_plot.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

const char* const kStudyHeader =
    "map_name,resolution,scenario,algorithm,agents,time,cost,evaluated_nodes,total_nodes\n";
const char* const kStudyRow = "empty-8-8,1,1,CBS,4,0.01,10,1,1\n";

/// Our format: a header and one good row, with field `column` of the row set to `value`.
std::string ourRow(const std::string& column, const std::string& value) {
  const std::vector<std::string> fields = {
      "empty-8-8", "1",        "1",      "cbs", "4",    "0.5", "10",
      "1",         "1",        "solved", "10",  "6",    "4",   "40",
      "90",        "0.1",      "0.01",   "20",  "true", "",    "1",
      "30",        "midpoint", "abc",    "h",   "t",    "prm", "vertices=20;k=5;seed=1",
      "20",        "60",       "0.01",   "0.02"};
  std::vector<std::string> row = fields;
  for (std::size_t i = 0; i < resultColumns().size(); ++i) {
    if (resultColumns()[i] == column) row[i] = value;
  }
  return csvLine(row);
}

std::string ourHeader() { return csvLine(resultColumns()); }

/// Passes when `f` throws a ParseError for `file` at `line` whose message names the column.
::testing::AssertionResult rejects(const std::function<void()>& f, const std::string& file,
                                   int line, const std::string& fragment) {
  try {
    f();
  } catch (const ParseError& e) {
    const std::string what = e.what();
    const std::string prefix = file + ":" + std::to_string(line) + ": ";
    if (e.file() != file || e.line() != line || what.rfind(prefix, 0) != 0 ||
        what.find(fragment) == std::string::npos || what.find('\n') != std::string::npos) {
      return ::testing::AssertionFailure() << "wrong error: " << what;
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not a ParseError: " << e.what();
  }
  return ::testing::AssertionFailure() << "no error";
}

TEST(HostileResults, StudyFormatRowsWithBadNumbersNameFileLineAndColumn) {
  const ScratchDir dir("hostile_study");
  // (column, bad row): each on line 3, after a good row.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"column time: must be a finite number >= 0, got 'nan'", "empty-8-8,1,1,CBS,8,nan,10,1,1"},
      {"column time: must be a finite number >= 0, got 'inf'", "empty-8-8,1,1,CBS,8,inf,10,1,1"},
      {"column time: must be a finite number >= 0, got '-1'", "empty-8-8,1,1,CBS,8,-1,10,1,1"},
      {"column cost: must be a finite number >= 0, got 'nan'", "empty-8-8,1,1,CBS,8,0.1,nan,1,1"},
      {"column cost: must be a finite number >= 0, got 'inf'", "empty-8-8,1,1,CBS,8,0.1,inf,1,1"},
      {"column cost: must be a finite number >= 0, got '-1'", "empty-8-8,1,1,CBS,8,0.1,-1,1,1"},
      {"column agents: expected a whole number, got '2.5'", "empty-8-8,1,1,CBS,2.5,0.1,10,1,1"},
      {"column agents: must be in [1, 1000000], got 0", "empty-8-8,1,1,CBS,0,0.1,10,1,1"},
      {"column resolution: must be in [1, 1000000], got 0", "empty-8-8,0,1,CBS,8,0.1,10,1,1"},
      {"column resolution: must be in [1, 1000000], got -2", "empty-8-8,-2,1,CBS,8,0.1,10,1,1"},
      {"column evaluated_nodes: must not be negative", "empty-8-8,1,1,CBS,8,0.1,10,-1,1"},
      {"column scenario: expected a whole number, got 'one'", "empty-8-8,1,one,CBS,8,0.1,10,1,1"},
  };
  for (const auto& [fragment, row] : cases) {
    SCOPED_TRACE(row);
    const std::string file = dir / "study.csv";
    testing::spit(file, std::string(kStudyHeader) + kStudyRow + row + "\n");
    EXPECT_TRUE(rejects([&] { loadReportData(file); }, file, 3, fragment));
    EXPECT_TRUE(rejects([&] { mergeResultTables({readCsv(file)}); }, file, 3, fragment));
  }
}

TEST(HostileResults, OurFormatRowsWithBadFieldsNameFileLineAndColumn) {
  const ScratchDir dir("hostile_ours");
  const std::vector<std::vector<std::string>> cases = {
      {"status", "bogus", "column status: unknown status 'bogus'"},
      {"status", "", "column status: empty"},
      {"time", "nan", "column time: must be a finite number >= 0"},
      {"time", "1e999", "column time: expected a number"},
      {"cost", "-0.5", "column cost: must be a finite number >= 0"},
      {"agents", "2.5", "column agents: expected a whole number"},
      {"resolution", "0", "column resolution: must be in [1, 1000000]"},
      {"soc_steps", "-3", "column soc_steps: must not be negative"},
      {"low_level_s", "inf", "column low_level_s: must be a finite number >= 0"},
      {"peak_rss_mb", "-1", "column peak_rss_mb: must be a finite number >= 0"},
      {"time_limit", "nan", "column time_limit: must be a finite number >= 0"},
      {"valid", "maybe", "column valid: expected true, false or nothing"},
      {"seed", "-1", "column seed: must not be negative"},
      {"edge_check", "exact", "column edge_check: expected midpoint or swept"},
      {"roadmap", "octree", "column roadmap: expected grid, prm, prm_star or lattice"},
      {"roadmap_vertices", "-20", "column roadmap_vertices: must not be negative"},
      {"roadmap_edges", "many", "column roadmap_edges: expected a whole number"},
      {"roadmap_s", "nan", "column roadmap_s: must be a finite number >= 0"},
      {"conflict_table_s", "-1", "column conflict_table_s: must be a finite number >= 0"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0] + "=" + c[1]);
    const std::string file = dir / "results.csv";
    testing::spit(file, ourHeader() + ourRow("", "") + ourRow(c[0], c[1]));
    EXPECT_TRUE(rejects([&] { loadReportData(file); }, file, 3, c[2]));
    EXPECT_TRUE(rejects([&] { mergeResultTables({readCsv(file)}); }, file, 3, c[2]));
    // A sweep resuming into the file reads its rows the same way.
    EXPECT_TRUE(rejects([&] { ResultsFile resumed(file); }, file, 3, c[2]));
  }
  // The good row alone loads.
  testing::spit(dir / "good.csv", ourHeader() + ourRow("", ""));
  EXPECT_EQ(loadReportData(dir / "good.csv").records.size(), 1u);
}

TEST(HostileResults, TheCliSaysOneLineAndExitsTwo) {
  const ScratchDir dir("hostile_cli");
  testing::spit(dir / "a.csv", std::string(kStudyHeader) + kStudyRow);
  testing::spit(dir / "b.csv",
                std::string(kStudyHeader) + kStudyRow + "empty-8-8,1,2,CBS,4,inf,10,1,1\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"report", dir / "b.csv", "--out", dir / "out"},
        std::vector<std::string>{"merge", dir / "m.csv", dir / "a.csv", dir / "b.csv"}}) {
    SCOPED_TRACE(args[0]);
    EXPECT_EQ(testing::runCli(args, dir / "log"), 2);
    const std::string log = testing::slurp(dir / "log");
    EXPECT_EQ(log, "mrmp: error: " + (dir / "b.csv") +
                       ":3: column time: must be a finite number "
                       ">= 0, got 'inf'\n");
  }
}

/// `plot.render()` run in a child process limited to 512 MB of address space and 60 s: the
/// SVG, or why it failed (a plot that loops or allocates without end must not take the machine).
std::string renderBounded(const SvgPlot& plot) {
  ChildProcess child([&plot] {
    AddressSpaceLimit limit(std::size_t(512) << 20);
    return plot.render();
  });
  while (!child.pump()) {
    if (child.elapsed() > 60) child.kill();
    ::usleep(10000);
  }
  const ChildExit& e = child.result();
  if (!e.exited || e.code != 0) {
    ADD_FAILURE() << "render died (signal " << e.signal << ", killed " << e.killed << ")";
    return {};
  }
  return e.output;
}

/// Whether `svg` spells nan or inf anywhere (any case).
bool spellsNonFinite(std::string svg) {
  for (char& c : svg) c = char(std::tolower(static_cast<unsigned char>(c)));
  return svg.find("nan") != std::string::npos || svg.find("inf") != std::string::npos;
}

TEST(HostileFigures, NonFiniteAndHugeValuesNeverReachTheSvg) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // An infinite time on the log axis made the tick loop run forever (gigabytes of ticks).
  SvgPlot log_plot("solved by time", "time (s)", "count");
  log_plot.setLogX(true);
  PlotSeries steps;
  steps.style = PlotStyle::Step;
  steps.label = "cbs";
  steps.points = {{1e-3, 1}, {0.5, 2}, {inf, 3}, {nan, 4}, {2.0, nan}, {1e308, 5}};
  log_plot.add(steps);
  const std::string a = renderBounded(log_plot);
  EXPECT_EQ(a.rfind("<svg", 0), 0u);
  EXPECT_FALSE(spellsNonFinite(a)) << a;
  EXPECT_LT(a.size(), 20000u);

  SvgPlot linear("ratio", "agents", "ratio");
  linear.addReferenceLine(nan);
  linear.addReferenceLine(1.0);
  PlotSeries points;
  points.style = PlotStyle::LinePoints;
  points.points = {{4, 1.0}, {8, inf}, {12, -inf}, {nan, 1.0}, {-1e308, 2.0}, {1e308, 1e300}};
  linear.add(points);
  const std::string b = renderBounded(linear);
  EXPECT_EQ(b.rfind("<svg", 0), 0u);
  EXPECT_FALSE(spellsNonFinite(b)) << b;
  EXPECT_LT(b.size(), 20000u);

  // Nothing drawable: empty, so the report lists it as "no data".
  SvgPlot nothing("none", "x", "y");
  PlotSeries bad;
  bad.points = {{nan, 1.0}, {1.0, inf}};
  nothing.add(bad);
  EXPECT_TRUE(nothing.empty());
}

}  // namespace
}  // namespace mrmp
