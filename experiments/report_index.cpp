#include "mrmp/experiments/report_index.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "mrmp/experiments/svg_plot.hpp"

namespace mrmp {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joined(const std::set<std::string>& items, const std::string& sep = ", ") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

/// One line of the settings block: a name and its value (plain text).
struct Setting {
  std::string name;
  std::string value;
  bool code = false;  ///< typeset as code (file names, parameters, revisions)
};

/// The settings of the sweep, from the rows' provenance columns.
std::vector<Setting> settingsOf(const ReportIndex& index) {
  const ReportData& d = *index.data;
  const ReportSettings& st = d.settings;
  std::size_t solved = 0;
  std::set<std::string> maps, units, roadmaps;
  std::set<int> resolutions, agents;
  for (const ReportRecord& r : d.records) {
    if (!r.roadmap.empty()) roadmaps.insert(r.roadmap);
    solved += r.solved ? 1 : 0;
    maps.insert(r.map);
    units.insert(r.map + "/" + r.unit);
    resolutions.insert(r.resolution);
    agents.insert(r.agents);
  }
  std::set<std::string> rs;
  for (const int r : resolutions) rs.insert(std::to_string(r));
  std::vector<Setting> out;
  out.push_back({"results", index.results, true});
  std::string instances =
      std::to_string(d.records.size()) + " (" + std::to_string(solved) + " solved";
  if (d.invalid) {
    instances += ", " + std::to_string(d.invalid) +
                 " solved with an INVALID solution, counted "
                 "as unsolved";
  }
  instances += ")";
  out.push_back({"instances", instances});
  out.push_back({"maps", std::to_string(maps.size()) + ": " + joined(maps)});
  out.push_back({"resolutions", joined(rs)});
  if (!roadmaps.empty()) out.push_back({"roadmaps (not grids)", joined(roadmaps), true});
  out.push_back({"scenarios", std::to_string(units.size()) + " (over all maps)"});
  if (!agents.empty()) {
    out.push_back(
        {"agents", std::to_string(*agents.begin()) + " to " + std::to_string(*agents.rbegin())});
  }
  const std::string none =
      d.study_format ? "not recorded (the study's format)" : "not recorded in the results file";
  std::string solvers;
  for (const std::string& s : d.solvers) {
    std::string params;
    if (const auto it = st.params.find(s); it != st.params.end()) {
      std::set<std::string> sets;
      for (const std::string& p : it->second) sets.insert(p.empty() ? "defaults" : p);
      params = joined(sets, " | ");
    }
    solvers += (solvers.empty() ? "" : "; ") + solverDisplayName(s) +
               (params.empty() ? "" : " (" + params + ")");
  }
  out.push_back({"solvers (parameters)", solvers});
  std::set<std::string> limits;
  for (const double t : st.time_limits_s) limits.insert(number(t) + " s");
  out.push_back({"time limit", limits.empty() ? none : joined(limits)});
  out.push_back({"git revision", st.git_revisions.empty() ? none : joined(st.git_revisions),
                 !st.git_revisions.empty()});
  out.push_back({"hosts", st.hosts.empty() ? none : joined(st.hosts)});
  out.push_back({"seeds", st.seeds.empty() ? none : joined(st.seeds)});
  out.push_back({"edge check", st.edge_checks.empty() ? none : joined(st.edge_checks)});
  out.push_back({"run", st.first_timestamp.empty()
                            ? none
                            : st.first_timestamp + (st.last_timestamp != st.first_timestamp
                                                        ? " to " + st.last_timestamp
                                                        : "")});
  return out;
}

std::string td(const std::string& text) { return "<td>" + xmlEscape(text) + "</td>"; }

/// Whether any row is of another representation than a grid (the tables add a roadmap column).
bool hasRepresentations(const std::vector<SummaryRow>& rows) {
  return std::any_of(rows.begin(), rows.end(),
                     [](const SummaryRow& r) { return !r.roadmap.empty(); });
}

/// The r column: the grid's or the lattice's resolution; a PRM has none ("-").
std::string resolutionCell(const SummaryRow& r) {
  return r.roadmap.rfind("prm", 0) == 0 ? "-" : std::to_string(r.resolution);
}

std::string summaryHtml(const std::vector<SummaryRow>& rows,
                        const std::vector<std::string>& solvers) {
  const bool representations = hasRepresentations(rows);
  std::string h =
      "<table class=\"summary\">\n<thead>\n<tr><th rowspan=\"2\">map</th>"
      "<th rowspan=\"2\">r</th>" +
      std::string(representations ? "<th rowspan=\"2\">roadmap</th>" : "") +
      "<th rowspan=\"2\">vertices</th>";
  for (const std::string& s : solvers) {
    h += "<th colspan=\"3\">" + xmlEscape(solverDisplayName(s)) + "</th>";
  }
  h += "</tr>\n<tr>";
  for (std::size_t i = 0; i < solvers.size(); ++i) h += "<th>min</th><th>max</th><th>solved</th>";
  h += "</tr>\n</thead>\n<tbody>\n";
  for (std::size_t i = 0; !solvers.empty() && i < rows.size(); i += solvers.size()) {
    const SummaryRow& first = rows[i];
    h += "<tr>" + td(first.map) + td(resolutionCell(first)) +
         (representations ? td(first.roadmap.empty() ? "grid" : first.roadmap) : "") +
         td(first.vertices ? std::to_string(*first.vertices) : "");
    for (std::size_t j = 0; j < solvers.size() && i + j < rows.size(); ++j) {
      const SummaryRow& r = rows[i + j];
      h += td(std::to_string(r.min_agents)) + td(std::to_string(r.max_agents)) +
           td(std::to_string(r.instances_solved));
    }
    h += "</tr>\n";
  }
  return h + "</tbody>\n</table>\n";
}

const char* const kStyle =
    "<style>\n"
    "body{font-family:Helvetica,Arial,sans-serif;margin:1.5em;max-width:80em}\n"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
    "th,td{border:1px solid #bbb;padding:2px 8px}\n"
    "table.summary td{text-align:right}table.summary td:first-child{text-align:left}\n"
    "table.settings th{text-align:left;background:#f3f3f3}\n"
    ".figures{display:flex;flex-wrap:wrap;gap:1em}\n"
    "figure{margin:0;border:1px solid #ddd;padding:4px}\n"
    "figcaption{font-size:0.85em;max-width:3.5in}\n"
    ".swatch{display:inline-block;width:0.9em;height:0.9em;margin:0 0.3em 0 1em;"
    "vertical-align:middle}\n"
    "</style>\n";

}  // namespace

std::string summaryMarkdown(const std::vector<SummaryRow>& rows,
                            const std::vector<std::string>& solvers) {
  const bool representations = hasRepresentations(rows);
  std::string md = representations ? "| map | r | roadmap | vertices |" : "| map | r | vertices |";
  std::string rule = representations ? "|---|---:|---|---:|" : "|---|---:|---:|";
  for (const auto& s : solvers) {
    md += " " + solverDisplayName(s) + " min | " + solverDisplayName(s) + " max |";
    rule += "---:|---:|";
  }
  md += "\n" + rule + "\n";
  if (solvers.empty()) return md;
  for (std::size_t i = 0; i < rows.size(); i += solvers.size()) {
    const SummaryRow& first = rows[i];
    md += "| " + first.map + " | " + resolutionCell(first) + " | " +
          (representations ? (first.roadmap.empty() ? "grid" : first.roadmap) + " | " : "") +
          (first.vertices ? std::to_string(*first.vertices) : "") + " |";
    for (std::size_t j = 0; j < solvers.size() && i + j < rows.size(); ++j) {
      md += " " + std::to_string(rows[i + j].min_agents) + " | " +
            std::to_string(rows[i + j].max_agents) + " |";
    }
    md += "\n";
  }
  return md;
}

std::string indexHtml(const ReportIndex& index) {
  const ReportData& d = *index.data;
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Experiment report</title>\n" +
      std::string(kStyle) + "</head>\n<body>\n<h1>Experiment report</h1>\n";
  h += "<p><a href=\"summary.csv\">summary.csv</a> · <a href=\"summary.md\">summary.md</a> · "
       "<a href=\"index.md\">index.md</a></p>\n";
  h += "<h2>Settings</h2>\n<table class=\"settings\">\n";
  for (const Setting& s : settingsOf(index)) {
    const std::string v = xmlEscape(s.value);
    h += "<tr><th>" + xmlEscape(s.name) + "</th><td>" + (s.code ? "<code>" + v + "</code>" : v) +
         "</td></tr>\n";
  }
  h += "</table>\n<h2>Summary (Table II)</h2>\n";
  h += "<p>Per map, resolution r and solver: min, the smallest over the scenarios of the largest "
       "agent count solved; max, the largest count solved in any scenario; solved, the instances "
       "solved.</p>\n";
  h += summaryHtml(*index.summary, d.solvers);
  h += "<h2>Figures</h2>\n<p>Solver colours:";
  for (const std::string& s : d.solvers) {
    const auto it = index.styles->find(s);
    if (it == index.styles->end()) continue;
    h += "<span class=\"swatch\" style=\"background:" + it->second.color + "\"></span>" +
         xmlEscape(solverDisplayName(s));
  }
  h += ". Line dash: resolution (solid r = lowest).";
  if (!index.pdf_note.empty()) h += " " + xmlEscape(index.pdf_note) + ".";
  h += "</p>\n";
  for (const ReportSection& s : index.sections) {
    h += "<h3>" + xmlEscape(s.heading) + "</h3>\n<div class=\"figures\">\n";
    for (const ReportFigure& f : s.figures) {
      if (f.svg.empty()) {
        h += "<p>" + xmlEscape(f.title) + ": no data</p>\n";
        continue;
      }
      h += "<figure><img src=\"" + xmlEscape(f.svg) + "\" alt=\"" + xmlEscape(f.title) +
           "\"><figcaption>" + xmlEscape(f.title) +
           (f.note.empty() ? "" : ". " + xmlEscape(f.note)) + ". <a href=\"" + xmlEscape(f.svg) +
           "\">SVG</a>";
      if (!f.pdf.empty()) h += " · <a href=\"" + xmlEscape(f.pdf) + "\">PDF</a>";
      h += "</figcaption></figure>\n";
    }
    h += "</div>\n";
  }
  return h + "</body></html>\n";
}

std::string indexMarkdown(const ReportIndex& index) {
  const ReportData& d = *index.data;
  std::string md =
      "# Experiment report\n\n- [summary.csv](summary.csv), [summary.md](summary.md)\n"
      "\n## Settings\n\n| | |\n|---|---|\n";
  for (const Setting& s : settingsOf(index)) {
    md += "| " + s.name + " | " + (s.code ? "`" + s.value + "`" : s.value) + " |\n";
  }
  md += "\n## Summary (Table II)\n\n" + summaryMarkdown(*index.summary, d.solvers);
  if (!index.pdf_note.empty()) md += "\n" + index.pdf_note + ".\n";
  for (const ReportSection& s : index.sections) {
    md += "\n## " + s.heading + "\n\n";
    for (const ReportFigure& f : s.figures) {
      if (f.svg.empty()) {
        md += "- " + f.title + ": no data\n";
        continue;
      }
      md += "- [" + f.title + "](" + f.svg + ")" +
            (f.pdf.empty() ? "" : " ([PDF](" + f.pdf + "))") +
            (f.note.empty() ? "" : ": " + f.note) + "\n";
    }
  }
  return md;
}

}  // namespace mrmp
