// Fuzz target: results CSV files, read as each consumer reads them: readCsv, ResultsFile (a
// resumed or merged sweep's rows, rowFromFields), loadReportData with summarize, and writeReport
// (tables and figures). Rows that load must hold sane numbers: finite, non-negative times and
// costs, a positive resolution, non-negative agent counts and a known status.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/report.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/result_row.hpp"
#include "mrmp/experiments/results_file.hpp"
#include "fuzz_support.hpp"

namespace {

bool knownStatus(const std::string& s) {
  static const std::set<std::string> known = {
      "solved",      "timeout", "infeasible", "exhausted", "node_limit",
      "interrupted", "error",   "crash",      "killed",    "out_of_memory"};
  return known.count(s) > 0;
}

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrmp;
  namespace fs = std::filesystem;
  const std::string path = fuzz::writeInput("results.csv", data, size);

  CsvTable table;
  if (fuzz::loads([&] { table = readCsv(path); }, path)) {
    fuzz::check(!table.header.empty(), "a header");
    fuzz::check(table.lines.size() == table.rows.size(), "a line per row");
    for (const auto& row : table.rows) {
      fuzz::check(row.size() == table.header.size(), "rows as wide as the header");
    }
  }

  // ResultsFile may cut a partial last line and adds a header to an empty file: give it a copy.
  const std::string copy = fuzz::writeInput("resume.csv", data, size);
  fuzz::loads(
      [&] {
        const ResultsFile file(copy);
        for (const ResultRow& r : file.existing()) {
          fuzz::check(r.resolution >= 1, "resolution >= 1 in a resumed row");
          fuzz::check(r.agents >= 0, "agents >= 0 in a resumed row");
          fuzz::check(finiteNonNegative(r.time_s), "a finite time in a resumed row");
          fuzz::check(!r.cost || finiteNonNegative(*r.cost), "a finite cost in a resumed row");
          fuzz::check(knownStatus(r.status), "a known status in a resumed row");
        }
      },
      copy);

  ReportData report;
  if (!fuzz::loads([&] { report = loadReportData(path); }, path)) return 0;
  for (const ReportRecord& r : report.records) {
    fuzz::check(r.resolution >= 1, "resolution >= 1 in a report row");
    fuzz::check(r.agents >= 0, "agents >= 0 in a report row");
    fuzz::check(finiteNonNegative(r.time_s), "a finite time in a report row");
    fuzz::check(!r.cost || finiteNonNegative(*r.cost), "a finite cost in a report row");
  }
  for (const SummaryRow& s : summarize(report, nullptr)) {
    fuzz::check(s.min_agents <= s.max_agents, "summary min <= max");
  }

  ReportOptions options;
  options.results = path;
  options.out_dir = (fuzz::workDir() / "report").string();
  options.pdf_converter.clear();  // no child process per input: the PDFs add nothing to check
  fuzz::loads([&] { writeReport(options); }, fuzz::workDir().string());
  std::error_code ec;
  fs::remove_all(options.out_dir, ec);
  return 0;
}
