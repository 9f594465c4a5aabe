// `mrmp report`: the study's tables and figures from a results CSV, or its OMPL benchmark log.

#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/report.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/report_ompl_log.hpp"

namespace mrmp::cli {
namespace {

struct ReportCliOptions {
  ReportOptions report;
  std::string format = "html";
  bool pdf = true;
  std::string scenarios;
};

int run(const ReportCliOptions& o) {
  if (o.format == "ompl-log") {
    writeOmplBenchmarkLog(o.report.results, o.report.out_dir);
    std::cout << "ompl benchmark log: " << o.report.out_dir << "\n";
    return kExitOk;
  }
  ReportOptions options = o.report;
  if (!o.pdf) options.pdf_converter.clear();
  if (!o.scenarios.empty()) {
    try {
      options.scenarios = parseScenarioSet(o.scenarios);
    } catch (const InputError& e) {
      throw InputError(std::string("--") + e.what());
    }
  }
  const ReportOutcome out = writeReport(options);
  std::cout << "report: " << out.summary_rows << " summary rows, " << out.figures << " figures, "
            << out.pdfs << " PDFs\n";
  if (!out.note.empty()) std::cout << "note: " << out.note << "\n";
  std::cout << "index: " << out.index << "\n";
  return kExitOk;
}

}  // namespace

Command addReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "report", "Summary table (Table II) and figures from a results CSV (ours or the study's)");
  sub->add_option("results", o->report.results, "Results CSV")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", o->report.out_dir,
                  "Output folder (html), or the log file to write (ompl-log)")
      ->required();
  sub->add_option("--format", o->format,
                  "html: index.html, summary and figures (SVG and PDF); ompl-log: the OMPL "
                  "benchmark log Planner Arena's ompl_benchmark_statistics.py reads")
      ->check(CLI::IsMember({"html", "ompl-log"}))
      ->capture_default_str();
  sub->add_option("--maps", o->report.maps_dir, "Folder of <map>.map files, for the vertex counts")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--figure-width", o->report.figure_width_in,
                  "Figure width in inches (3.5: a paper column; fonts stay 8 pt and up)")
      ->check(numberIn(1.0, 20.0))
      ->capture_default_str();
  sub->add_option("--scenarios", o->scenarios,
                  "Scenario ids of every Table II cell, e.g. 1-25 (the study's); a scenario "
                  "without a solved row counts 0 (default: the scenarios of each map's rows)");
  sub->add_flag("--titles", o->report.titles, "Draw titles into the figures (default: captions)");
  sub->add_flag("!--no-pdf", o->pdf,
                "Skip the PDFs (made with rsvg-convert, Debian's librsvg2-bin, when installed)");
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
