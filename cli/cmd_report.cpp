// `mrmp report`: the study's tables and figures from a results CSV.

#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "experiments/report.hpp"

namespace mrmp::cli {
namespace {

int run(const ReportOptions& o) {
  const ReportOutcome out = writeReport(o);
  std::cout << "report: " << out.summary_rows << " summary rows, " << out.figures
            << " figures\nindex: " << out.index << "\n";
  return kExitOk;
}

}  // namespace

Command addReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = app.add_subcommand(
      "report", "Summary table (Table II) and figures from a results CSV (ours or the study's)");
  sub->add_option("results", o->results, "Results CSV")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--out", o->out_dir, "Output folder")->required();
  sub->add_option("--maps", o->maps_dir, "Folder of <map>.map files, for the vertex counts")
      ->check(CLI::ExistingDirectory);
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
