#include "mrmp/experiments/report_ompl_log.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <vector>

#include "mrmp/error.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// One token for the script, which splits its lines at spaces (names, hosts, dates).
std::string token(const std::string& s, const char* fallback) {
  std::string out = s.empty() ? fallback : s;
  for (char& c : out) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ';' || c == '|') c = '_';
  }
  return out;
}

/// The statuses of the status ENUM, in value order: every row status, then the two the log adds
/// (a solution found invalid, a row without a solution).
const std::vector<std::string>& statuses() {
  static const std::vector<std::string> kStatuses = [] {
    std::vector<std::string> all = knownStatuses();
    all.push_back("invalid");
    all.push_back("unsolved");
    return all;
  }();
  return kStatuses;
}

std::size_t indexOf(const std::vector<std::string>& values, const std::string& v) {
  return std::size_t(std::find(values.begin(), values.end(), v) - values.begin());
}

}  // namespace

void writeOmplBenchmarkLog(const std::string& results, const std::string& path) {
  const ReportData data = loadReportData(results);
  const ReportSettings& st = data.settings;
  std::vector<std::string> maps;
  for (const ReportRecord& r : data.records) {
    if (std::find(maps.begin(), maps.end(), r.map) == maps.end()) maps.push_back(r.map);
  }
  std::sort(maps.begin(), maps.end());
  std::map<std::string, std::vector<const ReportRecord*>> runs;
  double total = 0;
  for (const ReportRecord& r : data.records) {
    runs[r.solver].push_back(&r);
    total += r.time_s;
  }

  std::string log;
  log += "mrmp version " +
         token(st.git_revisions.empty() ? "" : *st.git_revisions.begin(), "unknown") + "\n";
  log += "Experiment " + token(std::filesystem::path(results).stem().string(), "results") + "\n";
  std::set<int> resolutions;
  for (const ReportRecord& r : data.records) resolutions.insert(r.resolution);
  log += "3 experiment properties\n";
  log += "maps INTEGER = " + std::to_string(maps.size()) + "\n";
  log += "resolutions INTEGER = " + std::to_string(resolutions.size()) + "\n";
  log += "edge_check VARCHAR(16) = " +
         token(st.edge_checks.empty() ? "" : *st.edge_checks.begin(), "unknown") + "\n";
  log += "Running on " + token(st.hosts.empty() ? "" : *st.hosts.begin(), "unknown") + "\n";
  log += "Starting at " + token(st.first_timestamp, "unknown") + "\n";
  log += "<<<|\nmrmp results " + results + ": " + std::to_string(data.records.size()) +
         " instances of " + std::to_string(data.solvers.size()) + " solvers on " +
         std::to_string(maps.size()) + " maps\n|>>>\n";
  log += (st.seeds.empty() ? std::string("0") : token(*st.seeds.begin(), "0")) +
         " is the random seed\n";
  log += number(st.time_limits_s.empty() ? 0.0 : *st.time_limits_s.rbegin()) + " seconds per run\n";
  log += "0 MB per run\n";
  std::set<std::size_t> counts;
  for (const auto& [solver, list] : runs) counts.insert(list.size());
  if (counts.size() == 1) log += std::to_string(*counts.begin()) + " runs per planner\n";
  log += number(total) + " seconds spent to collect the data\n";
  log += "2 enum types\nstatus";
  for (const std::string& s : statuses()) log += "|" + s;
  log += "\nmap";
  for (const std::string& m : maps) log += "|" + token(m, "map");
  log += "\n";

  const char* const kProperties[] = {
      "time REAL",           "solved BOOLEAN",   "cost REAL",
      "status ENUM",         "map ENUM",         "resolution INTEGER",
      "scenario INTEGER",    "agents INTEGER",   "evaluated_nodes INTEGER",
      "total_nodes INTEGER", "makespan INTEGER", "memory REAL"};
  log += std::to_string(data.solvers.size()) + " planners\n";
  for (const std::string& solver : data.solvers) {
    log += token(solver, "solver") + "\n";
    std::vector<std::string> common;
    const auto p = st.params.find(solver);
    if (p != st.params.end() && p->second.size() == 1) {
      std::string params = *p->second.begin();
      std::size_t begin = 0;
      while (begin < params.size()) {
        const std::size_t end = std::min(params.find(';', begin), params.size());
        const std::string kv = params.substr(begin, end - begin);
        const std::size_t eq = kv.find('=');
        if (eq != std::string::npos) common.push_back(kv.substr(0, eq) + " = " + kv.substr(eq + 1));
        begin = end + 1;
      }
    }
    log += std::to_string(common.size()) + " common properties\n";
    for (const std::string& c : common) log += c + "\n";
    log += std::to_string(sizeof kProperties / sizeof *kProperties) + " properties for each run\n";
    for (const char* prop : kProperties) log += std::string(prop) + "\n";
    const auto& list = runs[solver];
    log += std::to_string(list.size()) + " runs\n";
    for (const ReportRecord* r : list) {
      // A solved row whose solution was found invalid counts as not solved.
      std::string status = r->status.empty() ? "unsolved" : r->status;
      if (!r->solved && status == "solved") status = "invalid";
      const std::vector<std::string> values = {number(r->time_s),
                                               r->solved ? "1" : "0",
                                               r->cost ? number(*r->cost) : "",
                                               std::to_string(indexOf(statuses(), status)),
                                               std::to_string(indexOf(maps, r->map)),
                                               std::to_string(r->resolution),
                                               std::to_string(r->scenario),
                                               std::to_string(r->agents),
                                               std::to_string(r->evaluated_nodes),
                                               std::to_string(r->total_nodes),
                                               r->makespan ? std::to_string(*r->makespan) : "",
                                               r->peak_rss_mb ? number(*r->peak_rss_mb) : ""};
      for (const std::string& v : values) log += v + "; ";
      log += "\n";
    }
    log += ".\n";
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << log).flush()) throw InputError(path + ": cannot write file");
}

}  // namespace mrmp
