#include "experiments/result_row.hpp"

#include <cstdio>
#include <stdexcept>
#include <type_traits>

#include "experiments/series_schedule.hpp"
#include "mrmp/error.hpp"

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

/// Reads fields in column order, naming the column of a malformed one.
class FieldReader {
 public:
  explicit FieldReader(const std::vector<std::string>& fields) : fields_(fields) {}

  const std::string& text() { return fields_[i_++]; }

  long long integer() {
    const std::string& s = text();
    try {
      std::size_t used = 0;
      const long long v = std::stoll(s, &used);
      if (used == s.size()) return v;
    } catch (const std::logic_error&) {
    }
    throw InputError("column " + resultColumns()[i_ - 1] + ": expected an integer, got '" + s +
                     "'");
  }

  std::uint64_t count() {
    const long long v = integer();
    if (v < 0) throw InputError("column " + resultColumns()[i_ - 1] + ": negative count");
    return std::uint64_t(v);
  }

  double real() {
    const std::string& s = text();
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::logic_error&) {
    }
    throw InputError("column " + resultColumns()[i_ - 1] + ": expected a number, got '" + s + "'");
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
      "map_name",    "resolution",  "scenario",        "algorithm",    "agents",
      "time",        "cost",        "evaluated_nodes", "total_nodes",  "status",
      "soc_steps",   "makespan",    "ll_searches",     "ll_expanded",  "ll_generated",
      "low_level_s", "conflicts_s", "peak_rss_mb",     "valid",        "params",
      "seed",        "time_limit",  "edge_check",      "git_revision", "host",
      "timestamp"};
  return kColumns;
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
          r.timestamp};
}

ResultRow rowFromFields(const std::vector<std::string>& fields) {
  if (fields.size() != resultColumns().size()) {
    throw InputError("expected " + std::to_string(resultColumns().size()) + " fields, got " +
                     std::to_string(fields.size()));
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
  const std::string valid = f.text();
  if (valid == "true" || valid == "false") {
    r.valid = valid == "true";
  } else if (!valid.empty()) {
    throw InputError("column valid: expected true, false or nothing, got '" + valid + "'");
  }
  r.params = f.text();
  r.seed = f.count();
  r.time_limit = f.real();
  r.edge_check = f.text();
  r.git_revision = f.text();
  r.host = f.text();
  r.timestamp = f.text();
  return r;
}

std::string rowSeriesKey(const ResultRow& row) {
  return seriesKey(row.map_name, row.resolution, row.scenario, row.algorithm, row.params, row.seed);
}

}  // namespace mrmp
