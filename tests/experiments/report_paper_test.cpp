// The report fit for a paper: index.html's summary table and settings, links, figure size and
// fonts, one solver palette, cost-ratio figures per solver, and PDFs (with and without
// rsvg-convert).

#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/report.hpp"
#include "mrmp/experiments/report_figures.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;
namespace fs = std::filesystem;

/// A results CSV in our format: `rows` of (map, r, scenario, algorithm, agents, status, cost,
/// valid, params), with time limit 30 s, seed 7, git revision abc123 and host node-1.
std::string ours(const std::vector<std::vector<std::string>>& rows) {
  std::string csv;
  for (std::size_t i = 0; i < resultColumns().size(); ++i) {
    csv += (i ? "," : "") + resultColumns()[i];
  }
  csv += "\n";
  int minute = 0;
  for (const auto& r : rows) {
    csv += r[0] + "," + r[1] + "," + r[2] + "," + r[3] + "," + r[4] + ",0.25," + r[6] + ",3,5," +
           r[5] + ",,,0,0,0,0,0,12.5," + r[7] + "," + r[8] +
           ",7,30,midpoint,abc123,node-1,2024-05-01T12:0" + std::to_string(minute++ % 10) +
           ":00Z,grid,resolution=" + r[1] + ",,,,\n";
  }
  return csv;
}

/// Four solvers on two scenarios of one map: everyone solves 2 agents, CBS and PP solve 4.
std::string fourSolvers() {
  std::vector<std::vector<std::string>> rows;
  for (const char* algo : {"cbs", "cbswp", "pbs", "pp"}) {
    const std::string params = std::string(algo) == "cbs" ? "ll_max_expansions=0" : "";
    for (const char* scen : {"1", "2"}) {
      rows.push_back({"open-5-4", "1", scen, algo, "2", "solved", "6", "true", params});
      const bool four = std::string(algo) == "cbs" || std::string(algo) == "pp";
      rows.push_back({"open-5-4", "1", scen, algo, "4", four ? "solved" : "timeout",
                      four ? (std::string(algo) == "pp" ? "15" : "12") : "", four ? "true" : "",
                      params});
    }
  }
  return ours(rows);
}

/// Every src= and href= of `html`.
std::vector<std::string> links(const std::string& html) {
  std::vector<std::string> out;
  const std::regex link("(?:src|href)=\"([^\"]+)\"");
  for (std::sregex_iterator it(html.begin(), html.end(), link), end; it != end; ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

/// The SVG files of a report folder.
std::vector<fs::path> svgs(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "figures")) {
    if (e.path().extension() == ".svg") out.push_back(e.path());
  }
  return out;
}

bool haveProgram(const char* name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    if (::access((dirs.substr(begin, end - begin) + "/" + name).c_str(), X_OK) == 0) return true;
    begin = end + 1;
  }
  return false;
}

TEST(ReportPaper, IndexHtmlHoldsTheSummaryTableAndTheSettings) {
  const ScratchDir dir("paper_index");
  testing::spit(dir / "results.csv", fourSolvers());
  ReportOptions o{dir / "results.csv", dir / "out", ""};
  o.pdf_converter.clear();
  writeReport(o);
  const std::string html = testing::slurp(dir / "out/index.html");
  // The Table II summary as an HTML table: per solver min, max and instances solved.
  EXPECT_NE(html.find("<table class=\"summary\">"), std::string::npos);
  EXPECT_NE(html.find("<th colspan=\"3\">CBS</th><th colspan=\"3\">CBSw/P</th><th colspan=\"3\">"
                      "PBS</th><th colspan=\"3\">PP</th>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<tr><td>open-5-4</td><td>1</td><td></td><td>4</td><td>4</td><td>4</td>"
                      "<td>2</td><td>2</td><td>2</td><td>2</td><td>2</td><td>2</td><td>4</td>"
                      "<td>4</td><td>4</td></tr>"),
            std::string::npos)
      << html;
  // The settings, from the provenance columns.
  for (const char* cell :
       {"<tr><th>instances</th><td>16 (12 solved)</td></tr>",
        "<tr><th>time limit</th><td>30 s</td></tr>",
        "<tr><th>git revision</th><td><code>abc123</code></td></tr>",
        "<tr><th>solvers (parameters)</th><td>CBS (ll_max_expansions=0); CBSw/P (defaults); PBS "
        "(defaults); PP (defaults)</td></tr>",
        "<tr><th>hosts</th><td>node-1</td></tr>", "<tr><th>seeds</th><td>7</td></tr>",
        "<tr><th>edge check</th><td>midpoint</td></tr>",
        "<tr><th>run</th><td>2024-05-01T12:00:00Z to 2024-05-01T12:09:00Z</td></tr>",
        "<tr><th>scenarios</th><td>2 (over all maps)</td></tr>"}) {
    EXPECT_NE(html.find(cell), std::string::npos) << cell << "\n" << html;
  }
  const std::string md = testing::slurp(dir / "out/index.md");
  EXPECT_NE(md.find("| time limit | 30 s |"), std::string::npos) << md;
}

TEST(ReportPaper, EveryLinkedFigureExistsAndEverySolverHasACostRatioFigure) {
  const ScratchDir dir("paper_links");
  testing::spit(dir / "results.csv", fourSolvers());
  const ReportOutcome out = writeReport({dir / "results.csv", dir / "out", ""});
  const std::string html = testing::slurp(dir / "out/index.html");
  std::set<std::string> linked;
  for (const std::string& l : links(html)) {
    linked.insert(l);
    EXPECT_TRUE(fs::is_regular_file(dir / ("out/" + l))) << l;
  }
  // Every SVG written is linked; one cost-ratio figure per solver other than CBS, none for CBS.
  for (const fs::path& svg : svgs(dir / "out")) {
    EXPECT_TRUE(linked.count("figures/" + svg.filename().string())) << svg;
  }
  for (const char* stem : {"group-other", "map-open-5-4"}) {
    for (const char* solver : {"cbswp", "pbs", "pp"}) {
      const std::string f = std::string("figures/") + stem + "-cost-ratio-" + solver + ".svg";
      EXPECT_TRUE(linked.count(f)) << f;
    }
    EXPECT_FALSE(fs::exists(dir / (std::string("out/figures/") + stem + "-cost-ratio-cbs.svg")));
  }
  EXPECT_EQ(out.figures, 2u * 5u);
  // PP's ratio at 4 agents: 15 / 12.
  const std::string pp = testing::slurp(dir / "out/figures/map-open-5-4-cost-ratio-pp.svg");
  EXPECT_NE(pp.find("PP / CBS"), std::string::npos);
  EXPECT_NE(html.find("2 instances solved by both"), std::string::npos);
  EXPECT_NE(html.find("4 instances solved by both"), std::string::npos);
}

TEST(ReportPaper, FiguresAreSizedForAPaperColumnWithFontsOf8PtAndMore) {
  const ScratchDir dir("paper_size");
  testing::spit(dir / "results.csv", fourSolvers());
  const std::regex font("font-size=\"([0-9.]+)\"");
  const std::regex size(
      "<svg [^>]*width=\"([0-9.]+)in\" height=\"([0-9.]+)in\" viewBox=\"0 0 "
      "([0-9.]+) ([0-9.]+)\"");
  for (const double width : {3.5, 7.0}) {
    ReportOptions o{dir / "results.csv", dir / ("out" + std::to_string(int(width))), ""};
    o.figure_width_in = width;
    o.pdf_converter.clear();
    writeReport(o);
    const auto files = svgs(o.out_dir);
    ASSERT_EQ(files.size(), 10u);
    for (const fs::path& f : files) {
      const std::string svg = testing::slurp(f.string());
      std::smatch m;
      ASSERT_TRUE(std::regex_search(svg, m, size)) << f;
      EXPECT_DOUBLE_EQ(std::stod(m[1]), width) << f;
      // The viewBox is in points: 72 per inch in both directions, so font sizes are print sizes.
      EXPECT_NEAR(std::stod(m[3]), width * 72, 0.01) << f;
      EXPECT_NEAR(std::stod(m[4]), std::stod(m[2]) * 72, 0.1) << f;
      int fonts = 0;
      for (std::sregex_iterator it(svg.begin(), svg.end(), font), end; it != end; ++it, ++fonts) {
        EXPECT_GE(std::stod((*it)[1]), 8.0) << f << ": " << (*it)[0];
      }
      EXPECT_GT(fonts, 5) << f;
      // No title baked in unless asked.
      EXPECT_EQ(svg.find("open-5-4"), std::string::npos) << f;
    }
  }
  ReportOptions titled{dir / "results.csv", dir / "titled", ""};
  titled.titles = true;
  titled.pdf_converter.clear();
  writeReport(titled);
  EXPECT_NE(testing::slurp(dir / "titled/figures/map-open-5-4-runtime.svg")
                .find(">open-5-4 (other): instances solved within a time</text>"),
            std::string::npos);
}

TEST(ReportPaper, EachSolverKeepsItsColourAndMarkerInEveryFigure) {
  const auto styles = solverStyles({"cbs", "cbswp", "pbs", "pp", "cbs[w=2]"});
  EXPECT_EQ(styles.at("cbs").color, "#0072B2");
  EXPECT_EQ(styles.at("cbswp").color, "#D55E00");
  EXPECT_EQ(styles.at("pbs").color, "#009E73");
  EXPECT_EQ(styles.at("pp").color, "#CC79A7");
  EXPECT_EQ(styles.at("cbs[w=2]").color, "#E69F00");
  std::set<Marker> markers;
  for (const auto& [label, s] : styles) markers.insert(s.marker);
  EXPECT_EQ(markers.size(), 5u);
  // A report without CBSw/P gives PBS the same colour.
  EXPECT_EQ(solverStyles({"cbs", "pbs"}).at("pbs").color, "#009E73");
  EXPECT_EQ(optimalSolver({"cbswp", "cbs"}), "cbs");
  EXPECT_EQ(optimalSolver({"cbs[a=1]", "cbs[a=2]"}), "cbs[a=1]");
  EXPECT_EQ(optimalSolver({"pp"}), "");

  // In the figures: PBS's lines are green in the runtime and success figures, and PBS and CBSw/P
  // (identical results) are drawn side by side rather than on top of each other.
  const ScratchDir dir("paper_style");
  testing::spit(dir / "results.csv", fourSolvers());
  ReportOptions o{dir / "results.csv", dir / "out", ""};
  o.pdf_converter.clear();
  writeReport(o);
  for (const char* kind : {"runtime", "success"}) {
    const std::string svg =
        testing::slurp(dir / (std::string("out/figures/map-open-5-4-") + kind + ".svg"));
    const std::regex polyline(
        "<polyline fill=\"none\" stroke=\"(#[0-9A-F]+)\"[^>]*points=\"([^\"]+)\"");
    std::map<std::string, std::string> by_colour;
    for (std::sregex_iterator it(svg.begin(), svg.end(), polyline), end; it != end; ++it) {
      by_colour[(*it)[1]] = (*it)[2];
    }
    ASSERT_TRUE(by_colour.count("#009E73")) << kind;
    ASSERT_TRUE(by_colour.count("#D55E00")) << kind;
    EXPECT_NE(by_colour["#009E73"], by_colour["#D55E00"]) << kind;
  }
}

TEST(ReportPaper, PdfsNextToEverySvgWhenRsvgConvertIsInstalled) {
  if (!haveProgram("rsvg-convert")) {
    GTEST_SKIP() << "rsvg-convert not installed (Debian: librsvg2-bin; scripts/install-deps.sh)";
  }
  const ScratchDir dir("paper_pdf");
  testing::spit(dir / "results.csv", fourSolvers());
  const ReportOutcome out = writeReport({dir / "results.csv", dir / "out", ""});
  EXPECT_EQ(out.pdfs, out.figures);
  EXPECT_TRUE(out.note.empty()) << out.note;
  const std::string html = testing::slurp(dir / "out/index.html");
  for (const fs::path& svg : svgs(dir / "out")) {
    fs::path pdf = svg;
    pdf.replace_extension(".pdf");
    ASSERT_TRUE(fs::is_regular_file(pdf)) << pdf;
    EXPECT_EQ(testing::slurp(pdf.string()).rfind("%PDF", 0), 0u) << pdf;
    EXPECT_NE(html.find("href=\"figures/" + pdf.filename().string() + "\""), std::string::npos);
  }
}

TEST(ReportPaper, WithoutTheConverterTheReportSaysSoInOneLineAndWritesSvgOnly) {
  const ScratchDir dir("paper_nopdf");
  testing::spit(dir / "results.csv", fourSolvers());
  ReportOptions o{dir / "results.csv", dir / "out", ""};
  o.pdf_converter = "mrmp-no-such-converter";
  const ReportOutcome out = writeReport(o);
  EXPECT_EQ(out.pdfs, 0u);
  EXPECT_EQ(out.figures, 10u);
  EXPECT_NE(out.note.find("mrmp-no-such-converter not found: figures written as SVG only"),
            std::string::npos)
      << out.note;
  for (const auto& e : fs::directory_iterator(dir / "out/figures")) {
    EXPECT_NE(e.path().extension(), ".pdf") << e.path();
  }
  EXPECT_NE(testing::slurp(dir / "out/index.html").find("figures written as SVG only"),
            std::string::npos);
  EXPECT_EQ(testing::slurp(dir / "out/index.html").find(".pdf\""), std::string::npos);

  // The CLI without rsvg-convert in PATH: one note line, exit 0.
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir / "empty-path").c_str(), 1);
  const int code =
      testing::runCli({"report", dir / "results.csv", "--out", dir / "cli"}, dir / "log");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(code, 0) << testing::slurp(dir / "log");
  const std::string log = testing::slurp(dir / "log");
  EXPECT_NE(log.find("note: rsvg-convert not found: figures written as SVG only"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find(" 0 PDFs"), std::string::npos) << log;
}

TEST(ReportPaper, FigureWidthOutOfRangeIsAnError) {
  const ScratchDir dir("paper_width");
  testing::spit(dir / "results.csv", fourSolvers());
  ReportOptions o{dir / "results.csv", dir / "out", ""};
  o.figure_width_in = 0.2;
  EXPECT_THROW(writeReport(o), InputError);
  EXPECT_EQ(
      testing::runCli({"report", dir / "results.csv", "--out", dir / "cli", "--figure-width", "0"},
                      dir / "log"),
      2);
  EXPECT_NE(testing::slurp(dir / "log").find("--figure-width"), std::string::npos);
}

}  // namespace
}  // namespace mrmp
