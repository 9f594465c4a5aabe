#include "mrmp/experiments/result_row.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <system_error>
#include <type_traits>

#include "mrmp/error.hpp"
#include "mrmp/experiments/series_schedule.hpp"

namespace mrmp {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

template <class T>
std::string optional(const std::optional<T>& v) {
  if (!v) return {};
  if constexpr (std::is_same_v<T, double>) {
    return number(*v);
  } else {
    return std::to_string(*v);
  }
}

/// Parses the whole of `text` as a decimal T (from_chars: no sign for unsigned, no spaces).
template <class T>
bool parseWhole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end;
}

/// What a results column holds.
enum class Kind {
  Text,       ///< anything
  Positive,   ///< whole number in [1, 1000000]
  Count,      ///< whole number >= 0 (64 bits)
  Steps,      ///< whole number >= 0
  Number,     ///< finite number >= 0
  Status,     ///< isKnownStatus
  Valid,      ///< true or false
  EdgeCheck,  ///< midpoint or swept
  Roadmap,    ///< grid, prm, prm_star or lattice
};

struct ColumnRule {
  Kind kind;
  bool may_be_empty;
};

/// The rule of `column`, or nullptr for a column of neither our nor the study's format.
const ColumnRule* ruleOf(const std::string& column) {
  static const std::map<std::string, ColumnRule> kRules = {
      {"map_name", {Kind::Text, true}},
      {"resolution", {Kind::Positive, false}},
      {"scenario", {Kind::Positive, false}},
      {"algorithm", {Kind::Text, true}},
      {"agents", {Kind::Positive, false}},
      {"time", {Kind::Number, true}},
      {"cost", {Kind::Number, true}},
      {"evaluated_nodes", {Kind::Count, false}},
      {"total_nodes", {Kind::Count, false}},
      {"status", {Kind::Status, false}},
      {"soc_steps", {Kind::Steps, true}},
      {"makespan", {Kind::Steps, true}},
      {"ll_searches", {Kind::Count, false}},
      {"ll_expanded", {Kind::Count, false}},
      {"ll_generated", {Kind::Count, false}},
      {"low_level_s", {Kind::Number, false}},
      {"conflicts_s", {Kind::Number, false}},
      {"peak_rss_mb", {Kind::Number, false}},
      {"valid", {Kind::Valid, true}},
      {"params", {Kind::Text, true}},
      {"seed", {Kind::Count, false}},
      {"time_limit", {Kind::Number, false}},
      {"edge_check", {Kind::EdgeCheck, true}},
      {"git_revision", {Kind::Text, true}},
      {"host", {Kind::Text, true}},
      {"timestamp", {Kind::Text, true}},
      {"roadmap", {Kind::Roadmap, true}},
      {"roadmap_params", {Kind::Text, true}},
      {"roadmap_vertices", {Kind::Count, true}},
      {"roadmap_edges", {Kind::Count, true}},
      {"roadmap_s", {Kind::Number, true}},
      {"conflict_table_s", {Kind::Number, true}},
  };
  const auto it = kRules.find(column);
  return it == kRules.end() ? nullptr : &it->second;
}

/// "'text'", cut short when long.
std::string quoted(const std::string& text) {
  return "'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'";
}

/// Reads fields in column order; resultFieldError has checked them.
class FieldReader {
 public:
  explicit FieldReader(const std::vector<std::string>& fields) : fields_(fields) {}

  const std::string& text() { return fields_[i_++]; }

  long long integer() {
    long long v = 0;
    parseWhole(text(), v);
    return v;
  }

  std::uint64_t count() {
    std::uint64_t v = 0;
    parseWhole(text(), v);
    return v;
  }

  double real() {
    double v = 0;
    parseWhole(text(), v);
    return v;
  }

  bool empty() const { return fields_[i_].empty(); }
  void skip() { ++i_; }

 private:
  const std::vector<std::string>& fields_;
  std::size_t i_ = 0;
};

}  // namespace

const std::vector<std::string>& resultColumns() {
  static const std::vector<std::string> kColumns = {
      "map_name",       "resolution",       "scenario",
      "algorithm",      "agents",           "time",
      "cost",           "evaluated_nodes",  "total_nodes",
      "status",         "soc_steps",        "makespan",
      "ll_searches",    "ll_expanded",      "ll_generated",
      "low_level_s",    "conflicts_s",      "peak_rss_mb",
      "valid",          "params",           "seed",
      "time_limit",     "edge_check",       "git_revision",
      "host",           "timestamp",        "roadmap",
      "roadmap_params", "roadmap_vertices", "roadmap_edges",
      "roadmap_s",      "conflict_table_s"};
  return kColumns;
}

const std::vector<std::string>& gridResultColumns() {
  static const std::vector<std::string> kColumns(resultColumns().begin(),
                                                 resultColumns().begin() + 26);
  return kColumns;
}

bool isResultsHeader(const std::vector<std::string>& header) {
  return header == resultColumns() || header == gridResultColumns();
}

std::vector<std::string> gridRepresentationFields(const std::string& resolution) {
  return {"grid", "resolution=" + resolution, "", "", "", ""};
}

std::vector<std::string> toFields(const ResultRow& r) {
  return {r.map_name,
          std::to_string(r.resolution),
          std::to_string(r.scenario),
          r.algorithm,
          std::to_string(r.agents),
          number(r.time_s),
          optional(r.cost),
          std::to_string(r.evaluated_nodes),
          std::to_string(r.total_nodes),
          r.status,
          optional(r.soc_steps),
          optional(r.makespan),
          std::to_string(r.ll_searches),
          std::to_string(r.ll_expanded),
          std::to_string(r.ll_generated),
          number(r.low_level_s),
          number(r.conflicts_s),
          number(r.peak_rss_mb),
          r.valid ? (*r.valid ? "true" : "false") : "",
          r.params,
          std::to_string(r.seed),
          number(r.time_limit),
          r.edge_check,
          r.git_revision,
          r.host,
          r.timestamp,
          r.roadmap,
          r.roadmap_params,
          optional(r.roadmap_vertices),
          optional(r.roadmap_edges),
          optional(r.roadmap_s),
          optional(r.conflict_table_s)};
}

const std::vector<std::string>& knownStatuses() {
  static const std::vector<std::string> kKnown = {"solved",
                                                  "timeout",
                                                  "infeasible",
                                                  "exhausted",
                                                  "node_limit",
                                                  "interrupted",
                                                  row_status::kError,
                                                  row_status::kCrash,
                                                  row_status::kKilled,
                                                  row_status::kOutOfMemory};
  return kKnown;
}

bool isKnownStatus(const std::string& status) {
  const auto& known = knownStatuses();
  return std::find(known.begin(), known.end(), status) != known.end();
}

std::string resultFieldError(const std::string& column, const std::string& value) {
  const ColumnRule* rule = ruleOf(column);
  if (rule == nullptr || rule->kind == Kind::Text) return {};
  if (value.empty()) return rule->may_be_empty ? std::string() : "empty";
  switch (rule->kind) {
    case Kind::Text:
      return {};
    case Kind::Positive: {
      long long v = 0;
      if (!parseWhole(value, v)) return "expected a whole number, got " + quoted(value);
      if (v < 1 || v > 1000000) return "must be in [1, 1000000], got " + value;
      return {};
    }
    case Kind::Count: {
      if (value[0] == '-') return "must not be negative, got " + quoted(value);
      std::uint64_t v = 0;
      if (!parseWhole(value, v)) return "expected a whole number, got " + quoted(value);
      return {};
    }
    case Kind::Steps: {
      long long v = 0;
      if (!parseWhole(value, v)) return "expected a whole number, got " + quoted(value);
      if (v < 0) return "must not be negative, got " + quoted(value);
      return {};
    }
    case Kind::Number: {
      double v = 0;
      if (!parseWhole(value, v)) return "expected a number, got " + quoted(value);
      if (!std::isfinite(v) || v < 0) {
        return "must be a finite number >= 0, got " + quoted(value);
      }
      return {};
    }
    case Kind::Status:
      return isKnownStatus(value) ? std::string() : "unknown status " + quoted(value);
    case Kind::Valid:
      return value == "true" || value == "false"
                 ? std::string()
                 : "expected true, false or nothing, got " + quoted(value);
    case Kind::EdgeCheck:
      return value == "midpoint" || value == "swept"
                 ? std::string()
                 : "expected midpoint or swept, got " + quoted(value);
    case Kind::Roadmap:
      return value == "grid" || value == "prm" || value == "prm_star" || value == "lattice"
                 ? std::string()
                 : "expected grid, prm, prm_star or lattice, got " + quoted(value);
  }
  return {};
}

void checkResultTable(const CsvTable& table) {
  std::vector<std::size_t> checked;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (ruleOf(table.header[c]) != nullptr) checked.push_back(c);
  }
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    for (const std::size_t c : checked) {
      const std::string why = resultFieldError(table.header[c], table.rows[i][c]);
      if (!why.empty()) {
        throw ParseError(table.file, i < table.lines.size() ? table.lines[i] : 0,
                         "column " + table.header[c] + ": " + why);
      }
    }
  }
}

ResultRow rowFromFields(const std::vector<std::string>& given) {
  if (given.size() != resultColumns().size() && given.size() != gridResultColumns().size()) {
    throw InputError("expected " + std::to_string(resultColumns().size()) + " fields, got " +
                     std::to_string(given.size()));
  }
  std::vector<std::string> fields = given;
  if (fields.size() == gridResultColumns().size()) {
    for (std::string& f : gridRepresentationFields(fields[1])) fields.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& column = resultColumns()[i];
    // The study's format may leave time empty; our rows always have it.
    const std::string why = column == "time" && fields[i].empty()
                                ? std::string("empty")
                                : resultFieldError(column, fields[i]);
    if (!why.empty()) throw InputError("column " + column + ": " + why);
  }
  FieldReader f(fields);
  ResultRow r;
  r.map_name = f.text();
  r.resolution = int(f.integer());
  r.scenario = int(f.integer());
  r.algorithm = f.text();
  r.agents = int(f.integer());
  r.time_s = f.real();
  if (f.empty())
    f.skip();
  else
    r.cost = f.real();
  r.evaluated_nodes = f.count();
  r.total_nodes = f.count();
  r.status = f.text();
  if (f.empty())
    f.skip();
  else
    r.soc_steps = f.integer();
  if (f.empty())
    f.skip();
  else
    r.makespan = f.integer();
  r.ll_searches = f.count();
  r.ll_expanded = f.count();
  r.ll_generated = f.count();
  r.low_level_s = f.real();
  r.conflicts_s = f.real();
  r.peak_rss_mb = f.real();
  const std::string& valid = f.text();
  if (!valid.empty()) r.valid = valid == "true";
  r.params = f.text();
  r.seed = f.count();
  r.time_limit = f.real();
  r.edge_check = f.text();
  r.git_revision = f.text();
  r.host = f.text();
  r.timestamp = f.text();
  r.roadmap = f.text();
  if (r.roadmap.empty()) r.roadmap = "grid";
  r.roadmap_params = f.text();
  if (f.empty())
    f.skip();
  else
    r.roadmap_vertices = f.count();
  if (f.empty())
    f.skip();
  else
    r.roadmap_edges = f.count();
  if (f.empty())
    f.skip();
  else
    r.roadmap_s = f.real();
  if (f.empty())
    f.skip();
  else
    r.conflict_table_s = f.real();
  return r;
}

std::string rowSeriesKey(const ResultRow& row) {
  return seriesKey(row.map_name, row.resolution, row.scenario, row.algorithm, row.params, row.seed,
                   row.roadmap, row.roadmap_params);
}

}  // namespace mrmp
