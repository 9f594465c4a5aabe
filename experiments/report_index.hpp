#pragma once
/// \file
/// The report's index pages (index.html, index.md) and its Markdown summary table.

#include <map>
#include <string>
#include <vector>

#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/report_figures.hpp"

namespace mrmp {

/// One figure of the index: its caption and files (relative to the report folder).
struct ReportFigure {
  std::string title;  ///< caption
  std::string note;   ///< a second caption line (may be empty)
  std::string svg;    ///< empty when the figure has no data
  std::string pdf;    ///< empty when no PDF was written
};

/// A heading and its figures.
struct ReportSection {
  std::string heading;
  std::vector<ReportFigure> figures;
};

/// Everything the index pages show.
struct ReportIndex {
  const ReportData* data = nullptr;
  std::string results;  ///< the results file, as given
  const std::vector<SummaryRow>* summary = nullptr;
  const std::map<std::string, SolverStyle>* styles = nullptr;
  std::vector<ReportSection> sections;
  std::string pdf_note;  ///< why there are no PDFs, or empty
};

/// The Table II style Markdown table of `rows` (summarize() order: solvers per (map, r)).
std::string summaryMarkdown(const std::vector<SummaryRow>& rows,
                            const std::vector<std::string>& solvers);

/// index.html: the sweep's settings, the summary as an HTML table (per solver: min, max and
/// instances solved) and every figure with links to its SVG and PDF; self-contained (inline
/// style, no script).
std::string indexHtml(const ReportIndex& index);

/// index.md: the same in Markdown.
std::string indexMarkdown(const ReportIndex& index);

}  // namespace mrmp
