#include "mrmp/experiments/report_data.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/map_topology.hpp"
#include "mrmp/experiments/result_row.hpp"
#include "mrmp/experiments/sweep_config.hpp"
#include "mrmp/number_text.hpp"

namespace mrmp {
namespace {

int toInt(const CsvTable& t, std::size_t row, std::size_t col) {
  const std::string& s = t.rows[row][col];
  try {
    std::size_t used = 0;
    const int v = std::stoi(s, &used);
    if (used == s.size()) return v;
  } catch (const std::logic_error&) {
  }
  throw ParseError(t.file, t.lines[row],
                   "column " + t.header[col] + ": expected an integer, got '" + s + "'");
}

double toDouble(const CsvTable& t, std::size_t row, std::size_t col) {
  const std::string& s = t.rows[row][col];
  if (const std::optional<double> v = wholeNumber(s)) return *v;
  throw ParseError(t.file, t.lines[row],
                   "column " + t.header[col] + ": expected a number, got '" + s + "'");
}

std::uint64_t toCount(const CsvTable& t, std::size_t row, std::size_t col) {
  const std::string& s = t.rows[row][col];
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!s.empty() && ec == std::errc() && end == s.data() + s.size()) return v;
  throw ParseError(t.file, t.lines[row],
                   "column " + t.header[col] + ": expected a whole number, got '" + s + "'");
}

/// A key that sorts representations by kind (prm, prm_star, lattice), then parameter by
/// parameter, numbers by value.
std::string representationOrder(const std::string& kind, const std::string& params) {
  const std::string kinds[] = {"prm", "prm_star", "lattice"};
  const auto rank = std::find(std::begin(kinds), std::end(kinds), kind) - std::begin(kinds);
  std::string key = std::to_string(rank) + kind;
  std::size_t begin = 0;
  while (begin <= params.size()) {
    const std::size_t end = std::min(params.find(';', begin), params.size());
    const std::string item = params.substr(begin, end - begin);
    const std::string value = item.substr(std::min(item.size(), item.find('=') + 1));
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    key += "|" + item.substr(0, item.size() - value.size()) +
           (digits && value.size() < 20 ? std::string(20 - value.size(), '0') : "") + value;
    begin = end + 1;
  }
  return key;
}

int solverRank(const std::string& label) {
  if (label == "cbs") return 0;
  if (label == "cbswp") return 1;
  return 2;
}

}  // namespace

std::string canonicalAlgorithm(const std::string& name, bool study_format) {
  std::string out = name;
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (study_format && out == "pbs") return "cbswp";
  return out;
}

std::string solverDisplayName(const std::string& label) {
  if (label == "cbs") return "CBS";
  if (label == "cbswp") return "CBSw/P";
  if (label == "pbs") return "PBS";
  if (label == "pp") return "PP";
  return label;
}

ReportData loadReportData(const std::string& path) {
  const CsvTable t = readCsv(path);
  ReportData data;
  data.source = path;
  std::size_t col[9];
  const char* names[9] = {"map_name", "resolution", "scenario",        "algorithm",  "agents",
                          "time",     "cost",       "evaluated_nodes", "total_nodes"};
  for (int i = 0; i < 9; ++i) col[i] = t.requireColumn(names[i]);
  // Every number finite and in range, every status known: one bad row must not reach a figure.
  checkResultTable(t);
  const int status = t.column("status");
  const int valid = t.column("valid");
  const int params = t.column("params");
  const int seed = t.column("seed");
  const int makespan = t.column("makespan");
  const int peak = t.column("peak_rss_mb");
  const int time_limit = t.column("time_limit");
  const int edge_check = t.column("edge_check");
  const int git = t.column("git_revision");
  const int host = t.column("host");
  const int timestamp = t.column("timestamp");
  const int roadmap = t.column("roadmap");
  const int roadmap_params = t.column("roadmap_params");
  const int roadmap_vertices = t.column("roadmap_vertices");
  data.study_format = status < 0;
  // A column's field in row i, or empty when the file has no such column.
  const auto field = [&t](std::size_t i, int c) -> const std::string& {
    static const std::string kNone;
    return c < 0 ? kNone : t.rows[i][std::size_t(c)];
  };

  // The parameter set of a row's series: an auto row's params also name the solver that ran
  // ("chosen=..."), which varies within one series.
  const auto series_params = [&](const std::vector<std::string>& row, const std::string& algo) {
    if (params < 0) return std::string();
    const std::string& p = row[std::size_t(params)];
    return algo == kAutoSolver ? withoutAutoChoice(p) : p;
  };
  std::set<std::string> seeds;
  std::map<std::string, std::set<std::string>> params_of;
  for (const auto& row : t.rows) {
    if (seed >= 0) seeds.insert(row[std::size_t(seed)]);
    const std::string algo = canonicalAlgorithm(row[col[3]], data.study_format);
    params_of[algo].insert(series_params(row, algo));
  }
  std::set<std::string> labels;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    ReportRecord r;
    r.map = row[col[0]];
    r.resolution = toInt(t, i, col[1]);
    r.unit = row[col[2]];
    if (seeds.size() > 1) r.unit += "#" + row[std::size_t(seed)];
    r.solver = canonicalAlgorithm(row[col[3]], data.study_format);
    if (params_of[r.solver].size() > 1) r.solver += "[" + series_params(row, r.solver) + "]";
    r.agents = toInt(t, i, col[4]);
    r.time_s = row[col[5]].empty() ? 0.0 : toDouble(t, i, col[5]);
    const bool has_cost = !row[col[6]].empty();
    if (data.study_format) {
      r.solved = has_cost;
    } else {
      r.solved = row[std::size_t(status)] == "solved";
      if (r.solved && valid >= 0 && row[std::size_t(valid)] == "false") {
        r.solved = false;
        ++data.invalid;
      }
    }
    if (r.solved && has_cost) r.cost = toDouble(t, i, col[6]);
    r.scenario = toInt(t, i, col[2]);
    r.status = data.study_format ? (has_cost ? "solved" : "") : row[std::size_t(status)];
    r.evaluated_nodes = toCount(t, i, col[7]);
    r.total_nodes = toCount(t, i, col[8]);
    if (!field(i, makespan).empty()) r.makespan = (long long)toCount(t, i, std::size_t(makespan));
    if (!field(i, peak).empty()) r.peak_rss_mb = toDouble(t, i, std::size_t(peak));
    r.params = field(i, params);
    r.seed = field(i, seed);
    if (!field(i, time_limit).empty()) r.time_limit_s = toDouble(t, i, std::size_t(time_limit));
    if (const std::string& kind = field(i, roadmap); !kind.empty() && kind != "grid") {
      r.roadmap = kind + " " + field(i, roadmap_params);
      r.roadmap_order = representationOrder(kind, field(i, roadmap_params));
    }
    if (!field(i, roadmap_vertices).empty()) {
      r.roadmap_vertices = std::size_t(toCount(t, i, std::size_t(roadmap_vertices)));
    }

    ReportSettings& st = data.settings;
    if (params >= 0) st.params[r.solver].insert(r.params);
    if (r.time_limit_s) st.time_limits_s.insert(*r.time_limit_s);
    for (const auto& [c, into] :
         {std::pair{git, &st.git_revisions}, std::pair{host, &st.hosts}, std::pair{seed, &st.seeds},
          std::pair{edge_check, &st.edge_checks}}) {
      if (!field(i, c).empty()) into->insert(field(i, c));
    }
    if (const std::string& ts = field(i, timestamp); !ts.empty()) {
      if (st.first_timestamp.empty() || ts < st.first_timestamp) st.first_timestamp = ts;
      if (ts > st.last_timestamp) st.last_timestamp = ts;
    }
    labels.insert(r.solver);
    data.records.push_back(std::move(r));
  }
  data.solvers.assign(labels.begin(), labels.end());
  std::stable_sort(
      data.solvers.begin(), data.solvers.end(),
      [](const std::string& a, const std::string& b) { return solverRank(a) < solverRank(b); });
  return data;
}

std::vector<std::string> orderedMaps(const ReportData& data) {
  std::set<std::string> maps;
  for (const ReportRecord& r : data.records) maps.insert(r.map);
  std::vector<std::string> out(maps.begin(), maps.end());
  const auto& groups = topologyGroups();
  const auto rank = [&](const std::string& m) {
    return std::find(groups.begin(), groups.end(), topologyGroup(m)) - groups.begin();
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return out;
}

std::set<int> parseScenarioSet(const std::string& text) {
  std::set<int> out;
  const auto bad = [&]() {
    return InputError("scenarios: expected ids and ranges such as 1-25 or 1,3,5-9, got '" + text +
                      "'");
  };
  const auto id = [&](const std::string& s) {
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 1 || v > 1000000) {
      throw bad();
    }
    return v;
  };
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    const std::size_t dash = item.find('-');
    const int lo = id(item.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : id(item.substr(dash + 1));
    if (hi < lo) throw bad();
    for (int v = lo; v <= hi; ++v) out.insert(v);
    begin = comma + 1;
  }
  return out;
}

std::vector<SummaryRow> summarize(const ReportData& data, const VertexCount& vertices,
                                  const std::set<int>& scenarios) {
  // A unit is "<scenario>" or "<scenario>#<seed>": its scenario id and its seed suffix.
  const auto split = [](const std::string& unit) {
    const std::size_t hash = unit.find('#');
    return std::make_pair(unit.substr(0, hash),
                          hash == std::string::npos ? std::string() : unit.substr(hash));
  };
  const auto canonical = [&](const std::string& unit) {
    const auto [id, seed] = split(unit);
    int v = 0;
    const auto [end, ec] = std::from_chars(id.data(), id.data() + id.size(), v);
    return ec == std::errc() && end == id.data() + id.size() ? std::to_string(v) + seed : unit;
  };
  // map -> scenarios present at any resolution for any solver (the study's files list only
  // solved instances, so a scenario no solver solved at some r is still known from the others);
  // (map, r) -> solver -> scenario -> largest count solved.
  // A cell is (map, representation order, r): grid rows (order "") first, as in the study.
  using Cell = std::tuple<std::string, std::string, int>;
  std::map<std::string, std::set<std::string>> present;
  std::map<std::string, std::set<std::string>> seeds;
  std::set<Cell> cells;
  std::map<Cell, std::map<std::string, std::map<std::string, int>>> best;
  std::map<Cell, std::map<std::string, std::size_t>> solved;
  std::map<Cell, std::string> labels;
  std::map<Cell, std::size_t> recorded_vertices;
  for (const ReportRecord& r : data.records) {
    const Cell key{r.map, r.roadmap_order, r.resolution};
    const std::string unit = canonical(r.unit);
    cells.insert(key);
    labels[key] = r.roadmap;
    if (r.roadmap_vertices) {
      recorded_vertices[key] = std::max(recorded_vertices[key], *r.roadmap_vertices);
    }
    present[r.map].insert(unit);
    seeds[r.map].insert(split(unit).second);
    if (!r.solved) continue;
    if (!scenarios.empty()) {
      int v = 0;
      const std::string id = split(unit).first;
      const auto [end, ec] = std::from_chars(id.data(), id.data() + id.size(), v);
      if (ec != std::errc() || end != id.data() + id.size() || scenarios.count(v) == 0) continue;
    }
    int& b = best[key][r.solver][unit];
    b = std::max(b, r.agents);
    ++solved[key][r.solver];
  }
  if (data.study_format) {
    // Only solved instances have rows: a map without any at some resolution solved nothing there.
    std::set<int> resolutions;
    for (const auto& cell : cells) resolutions.insert(std::get<2>(cell));
    for (const auto& [map, units] : present) {
      for (const int r : resolutions) cells.insert({map, "", r});
    }
  }
  if (!scenarios.empty()) {
    // The stated set, with every seed the map's rows have.
    for (auto& [map, units] : present) {
      units.clear();
      for (const int id : scenarios) {
        for (const std::string& seed : seeds[map]) units.insert(std::to_string(id) + seed);
      }
    }
  }
  std::vector<SummaryRow> out;
  for (const std::string& map : orderedMaps(data)) {
    for (auto it = cells.lower_bound({map, "", 0}); it != cells.end() && std::get<0>(*it) == map;
         ++it) {
      const int r = std::get<2>(*it);
      const std::string& roadmap = labels[*it];
      std::optional<std::size_t> n;
      if (!roadmap.empty()) {
        if (const auto v = recorded_vertices.find(*it); v != recorded_vertices.end()) n = v->second;
      } else if (vertices) {
        n = vertices(map, r);
      }
      for (const std::string& solver : data.solvers) {
        SummaryRow row;
        row.map = map;
        row.resolution = r;
        row.roadmap = roadmap;
        row.vertices = n;
        row.algorithm = solver;
        const auto& by_unit = best[*it][solver];
        bool first = true;
        for (const std::string& unit : present[map]) {
          const auto u = by_unit.find(unit);
          const int k = u == by_unit.end() ? 0 : u->second;
          row.min_agents = first ? k : std::min(row.min_agents, k);
          row.max_agents = std::max(row.max_agents, k);
          first = false;
        }
        row.instances_solved = solved[*it][solver];
        out.push_back(std::move(row));
      }
    }
  }
  return out;
}

}  // namespace mrmp
