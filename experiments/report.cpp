#include "experiments/report.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "envs/movingai.hpp"
#include "experiments/csv_table.hpp"
#include "experiments/map_topology.hpp"
#include "experiments/report_data.hpp"
#include "experiments/report_figures.hpp"
#include "mrmp/error.hpp"
#include "roadmaps/hybrid_grid_roadmap.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text).flush()) throw InputError(path.string() + ": cannot write file");
}

std::string safeName(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  }
  return out;
}

/// Map files by name: <maps_dir>/<name>.map, or the maps.csv next to the results.
class MapFiles {
 public:
  explicit MapFiles(const ReportOptions& o) {
    if (!o.maps_dir.empty()) {
      if (!fs::is_directory(o.maps_dir)) throw InputError("--maps: no such folder: " + o.maps_dir);
      dir_ = o.maps_dir;
      return;
    }
    const fs::path list = fs::path(o.results).parent_path() / "maps.csv";
    if (!fs::is_regular_file(list)) return;
    const CsvTable t = readCsv(list.string());
    const std::size_t name = t.requireColumn("map_name");
    const std::size_t file = t.requireColumn("map_file");
    const std::size_t footprint = t.requireColumn("footprint");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& row = t.rows[i];
      char* end = nullptr;
      const double f = std::strtod(row[footprint].c_str(), &end);
      if (row[footprint].empty() || *end != '\0') {
        throw ParseError(t.file, t.lines[i], "column footprint: expected a number");
      }
      listed_[row[name]] = {row[file], f};
    }
  }

  /// Vertices of the hybrid grid roadmap of `map` at `r`, computed once.
  std::optional<std::size_t> vertices(const std::string& map, int r) {
    const auto key = std::make_pair(map, r);
    if (const auto it = counts_.find(key); it != counts_.end()) return it->second;
    std::optional<std::size_t> n;
    std::string file;
    double footprint = 0.5;
    if (!dir_.empty()) {
      file = (fs::path(dir_) / (map + ".map")).string();
    } else if (const auto it = listed_.find(map); it != listed_.end()) {
      file = it->second.first;
      footprint = it->second.second;
    }
    if (!file.empty() && fs::is_regular_file(file)) {
      HybridGridParams params;
      params.resolution = r;
      params.footprint = footprint;
      n = buildHybridGridRoadmap(loadMovingAiMap(file), params).roadmap->numVertices();
    }
    counts_[key] = n;
    return n;
  }

 private:
  std::string dir_;
  std::map<std::string, std::pair<std::string, double>> listed_;
  std::map<std::pair<std::string, int>, std::optional<std::size_t>> counts_;
};

std::string summaryMarkdown(const std::vector<SummaryRow>& rows,
                            const std::vector<std::string>& solvers) {
  std::string md = "| map | r | vertices |";
  std::string rule = "|---|---:|---:|";
  for (const auto& s : solvers) {
    md += " " + solverDisplayName(s) + " min | " + solverDisplayName(s) + " max |";
    rule += "---:|---:|";
  }
  md += "\n" + rule + "\n";
  if (solvers.empty()) return md;
  for (std::size_t i = 0; i < rows.size(); i += solvers.size()) {
    const SummaryRow& first = rows[i];
    md += "| " + first.map + " | " + std::to_string(first.resolution) + " | " +
          (first.vertices ? std::to_string(*first.vertices) : "") + " |";
    for (std::size_t j = 0; j < solvers.size(); ++j) {
      md += " " + std::to_string(rows[i + j].min_agents) + " | " +
            std::to_string(rows[i + j].max_agents) + " |";
    }
    md += "\n";
  }
  return md;
}

/// A figure of the index: its title and file (relative to the report folder), or why absent.
struct FigureEntry {
  std::string title;
  std::string file;
};

struct Section {
  std::string heading;
  std::vector<FigureEntry> figures;
};

}  // namespace

ReportOutcome writeReport(const ReportOptions& options) {
  const ReportData data = loadReportData(options.results);
  std::error_code ec;
  const fs::path out = options.out_dir;
  fs::create_directories(out / "figures", ec);
  if (ec) throw InputError(options.out_dir + ": cannot create folder (" + ec.message() + ")");
  MapFiles maps(options);
  const std::vector<SummaryRow> summary =
      summarize(data, [&](const std::string& m, int r) { return maps.vertices(m, r); });

  CsvTable table;
  table.header = {"map",        "resolution", "vertices",        "algorithm",
                  "min_agents", "max_agents", "instances_solved"};
  for (const SummaryRow& s : summary) {
    table.rows.push_back({s.map, std::to_string(s.resolution),
                          s.vertices ? std::to_string(*s.vertices) : "", s.algorithm,
                          std::to_string(s.min_agents), std::to_string(s.max_agents),
                          std::to_string(s.instances_solved)});
  }
  writeCsv(table, (out / "summary.csv").string());
  const std::string markdown = summaryMarkdown(summary, data.solvers);
  writeText(out / "summary.md", "# Summary (Table II)\n\n" + markdown);

  ReportOutcome result;
  result.summary_rows = summary.size();
  std::vector<Section> sections;
  const auto addFigures = [&](const std::string& heading, const std::string& stem,
                              const std::vector<const ReportRecord*>& records) {
    Section section{heading, {}};
    const SvgPlot plots[] = {runtimePlot(records, data.solvers, heading),
                             successPlot(records, data.solvers, heading),
                             costRatioPlot(records, heading)};
    const char* kinds[] = {"runtime", "success", "cost-ratio"};
    const char* titles[] = {"instances solved vs. time", "success rate vs. agents",
                            "CBSw/P / CBS sum of costs"};
    for (int i = 0; i < 3; ++i) {
      if (plots[i].empty()) {
        section.figures.push_back({titles[i], ""});
        continue;
      }
      const std::string file = "figures/" + safeName(stem) + "-" + kinds[i] + ".svg";
      writeText(out / file, plots[i].render());
      section.figures.push_back({titles[i], file});
      ++result.figures;
    }
    sections.push_back(std::move(section));
  };
  const std::vector<std::string> map_names = orderedMaps(data);
  for (const std::string& group : topologyGroups()) {
    std::vector<const ReportRecord*> records;
    for (const ReportRecord& r : data.records) {
      if (topologyGroup(r.map) == group) records.push_back(&r);
    }
    if (!records.empty()) addFigures("group " + group, "group-" + group, records);
  }
  for (const std::string& map : map_names) {
    std::vector<const ReportRecord*> records;
    for (const ReportRecord& r : data.records) {
      if (r.map == map) records.push_back(&r);
    }
    addFigures(map + " (" + topologyGroup(map) + ")", "map-" + map, records);
  }

  std::size_t solved = 0;
  for (const ReportRecord& r : data.records) solved += r.solved ? 1 : 0;
  std::string md = "# Experiment report\n\nSource: `" + options.results + "` (" +
                   std::to_string(data.records.size()) + " rows, " + std::to_string(solved) +
                   " solved" +
                   (data.invalid ? ", " + std::to_string(data.invalid) +
                                       " solved with an INVALID solution, counted as unsolved"
                                 : "") +
                   ").\n\n- [summary.csv](summary.csv), [summary.md](summary.md)\n\n" + markdown;
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Experiment report</title>"
      "</head>\n<body>\n<h1>Experiment report</h1>\n<p>Source: <code>" +
      xmlEscape(options.results) + "</code>. <a href=\"summary.csv\">summary.csv</a>, <a " +
      "href=\"summary.md\">summary.md</a>, <a href=\"index.md\">index.md</a></p>\n";
  for (const Section& s : sections) {
    md += "\n## " + s.heading + "\n\n";
    html += "<h2>" + xmlEscape(s.heading) + "</h2>\n";
    for (const FigureEntry& f : s.figures) {
      if (f.file.empty()) {
        md += "- " + f.title + ": no data\n";
        continue;
      }
      md += "- [" + f.title + "](" + f.file + ")\n";
      html += "<img src=\"" + xmlEscape(f.file) + "\" alt=\"" + xmlEscape(f.title) +
              "\" width=\"645\">\n";
    }
  }
  html += "</body></html>\n";
  writeText(out / "index.md", md);
  writeText(out / "index.html", html);
  result.index = (out / "index.html").string();
  return result;
}

}  // namespace mrmp
