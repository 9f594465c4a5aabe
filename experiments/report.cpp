#include "mrmp/experiments/report.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/advice_data.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/map_topology.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/report_figures.hpp"
#include "mrmp/experiments/report_index.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

extern char** environ;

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

/// `program` as run: itself when it names a path, else the first executable of that name in
/// PATH; empty when there is none.
std::string findProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) {
    return ::access(program.c_str(), X_OK) == 0 ? program : std::string();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string dir = dirs.substr(begin, end - begin);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    begin = end + 1;
  }
  return {};
}

/// Runs `converter -f pdf -o pdf svg` (no shell; its output discarded). Throws InputError naming
/// the figure when it cannot be started or fails.
void convertToPdf(const std::string& converter, const fs::path& svg, const fs::path& pdf) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args = {converter, "-f", "pdf", "-o", pdf.string(), svg.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int err = ::posix_spawn(&pid, converter.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) {
    throw InputError(svg.string() + ": cannot run " + converter + " (" + std::strerror(err) + ")");
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw InputError(svg.string() + ": " + converter + " failed to make " +
                     pdf.filename().string() +
                     (WIFEXITED(status) ? " (exit code " + std::to_string(WEXITSTATUS(status)) + ")"
                                        : " (killed by a signal)"));
  }
}

}  // namespace

ReportOutcome writeReport(const ReportOptions& options) {
  if (!(options.figure_width_in >= 1.0 && options.figure_width_in <= 20.0)) {
    throw InputError("--figure-width: must be in [1, 20] inches (got " +
                     std::to_string(options.figure_width_in) + ")");
  }
  const ReportData data = loadReportData(options.results);
  std::error_code ec;
  const fs::path out = options.out_dir;
  fs::create_directories(out / "figures", ec);
  if (ec) throw InputError(options.out_dir + ": cannot create folder (" + ec.message() + ")");
  MapFiles maps(options);
  const std::vector<SummaryRow> summary = summarize(
      data, [&](const std::string& m, int r) { return maps.vertices(m, r); }, options.scenarios);

  // Grid-only results keep the study's columns; other representations add a roadmap column.
  const bool representations = std::any_of(summary.begin(), summary.end(),
                                           [](const SummaryRow& s) { return !s.roadmap.empty(); });
  CsvTable table;
  table.header = {"map",        "resolution", "vertices",        "algorithm",
                  "min_agents", "max_agents", "instances_solved"};
  if (representations) table.header.insert(table.header.begin() + 2, "roadmap");
  for (const SummaryRow& s : summary) {
    table.rows.push_back({s.map, std::to_string(s.resolution),
                          s.vertices ? std::to_string(*s.vertices) : "", s.algorithm,
                          std::to_string(s.min_agents), std::to_string(s.max_agents),
                          std::to_string(s.instances_solved)});
    if (representations) {
      table.rows.back().insert(table.rows.back().begin() + 2,
                               s.roadmap.empty() ? "grid" : s.roadmap);
    }
  }
  writeCsv(table, (out / "summary.csv").string());
  writeText(out / "summary.md",
            "# Summary (Table II)\n\n" + summaryMarkdown(summary, data.solvers));

  ReportOutcome result;
  result.summary_rows = summary.size();
  std::string converter;
  if (!options.pdf_converter.empty()) {
    converter = findProgram(options.pdf_converter);
    if (converter.empty()) {
      result.note = options.pdf_converter +
                    " not found: figures written as SVG only (Debian: apt-get install "
                    "librsvg2-bin for PDFs)";
    }
  }
  const std::map<std::string, SolverStyle> styles = solverStyles(data.solvers);
  const std::string optimal = optimalSolver(data.solvers);
  const FigureOptions figure{options.figure_width_in, options.titles};
  ReportIndex index;
  index.data = &data;
  index.results = options.results;
  index.summary = &summary;
  index.styles = &styles;
  index.pdf_note = result.note;
  const auto addFigures = [&](const std::string& heading, const std::string& stem,
                              const std::vector<const ReportRecord*>& records) {
    ReportSection section{heading, {}};
    std::vector<std::pair<std::string, SvgPlot>> plots;
    plots.emplace_back("runtime", runtimePlot(records, data.solvers, styles, heading, figure));
    plots.emplace_back("success", successPlot(records, data.solvers, styles, heading, figure));
    for (const std::string& s : data.solvers) {
      if (optimal.empty() || s == optimal) continue;
      plots.emplace_back("cost-ratio-" + s,
                         costRatioPlot(records, s, optimal, styles, heading, figure));
    }
    for (const auto& [kind, plot] : plots) {
      // The caption is the title without the section heading, which the index shows above.
      const std::string caption =
          plot.title().substr(std::min(plot.title().size(), heading.size() + 2));
      if (plot.empty()) {
        section.figures.push_back({caption, "", "", ""});
        continue;
      }
      const std::string file = "figures/" + safeName(stem) + "-" + safeName(kind);
      writeText(out / (file + ".svg"), plot.render());
      ++result.figures;
      std::string pdf;
      if (!converter.empty()) {
        convertToPdf(converter, out / (file + ".svg"), out / (file + ".pdf"));
        pdf = file + ".pdf";
        ++result.pdfs;
      }
      const bool ratio = kind.rfind("cost-ratio", 0) == 0;
      section.figures.push_back({caption, ratio ? plot.note() : "", file + ".svg", pdf});
    }
    index.sections.push_back(std::move(section));
  };
  // Grid rows by topology group and by map, as in the study; rows of other representations
  // by problem and representation.
  for (const std::string& group : topologyGroups()) {
    std::vector<const ReportRecord*> records;
    for (const ReportRecord& r : data.records) {
      if (r.roadmap.empty() && topologyGroup(r.map) == group) records.push_back(&r);
    }
    if (!records.empty()) addFigures("group " + group, "group-" + group, records);
  }
  for (const std::string& map : orderedMaps(data)) {
    std::map<std::string, std::vector<const ReportRecord*>> by_roadmap;  // by roadmap_order
    std::map<std::string, std::string> labels;
    for (const ReportRecord& r : data.records) {
      if (r.map != map) continue;
      by_roadmap[r.roadmap_order].push_back(&r);
      labels[r.roadmap_order] = r.roadmap;
    }
    for (const auto& [order, records] : by_roadmap) {
      const std::string& label = labels[order];
      if (label.empty()) {
        addFigures(map + " (" + topologyGroup(map) + ")", "map-" + map, records);
      } else {
        addFigures(map + " " + label, "problem-" + map + "-" + label, records);
      }
    }
  }
  std::string markdown = indexMarkdown(index);
  std::string html = indexHtml(index);
  if (const auto advice =
          adviceReportSection(data, mapFileLookup(options.maps_dir, options.results))) {
    markdown += advice->markdown;
    html.insert(std::min(html.size(), html.rfind("</body>")), advice->html);
  }
  writeText(out / "index.md", markdown);
  writeText(out / "index.html", html);
  result.index = (out / "index.html").string();
  return result;
}

}  // namespace mrmp
