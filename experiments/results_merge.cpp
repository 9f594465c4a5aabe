#include "mrmp/experiments/results_merge.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "mrmp/error.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

bool asNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

/// -1, 0 or 1: numbers by value (before text), text lexicographically.
int compareField(const std::string& a, const std::string& b) {
  double x = 0;
  double y = 0;
  const bool nx = asNumber(a, x);
  const bool ny = asNumber(b, y);
  if (nx && ny) return x < y ? -1 : (y < x ? 1 : 0);
  if (nx != ny) return nx ? -1 : 1;
  return a.compare(b) < 0 ? -1 : (a == b ? 0 : 1);
}

}  // namespace

std::vector<std::size_t> instanceKeyColumns(const CsvTable& table) {
  std::vector<std::size_t> out;
  for (const char* name : {"map_name", "resolution", "scenario", "algorithm"}) {
    out.push_back(table.requireColumn(name));
  }
  for (const char* name : {"params", "seed", "roadmap", "roadmap_params"}) {
    if (table.column(name) >= 0) out.push_back(std::size_t(table.column(name)));
  }
  out.push_back(table.requireColumn("agents"));
  return out;
}

bool keyLess(const std::vector<std::string>& a, const std::vector<std::string>& b,
             const std::vector<std::size_t>& key_columns) {
  for (const std::size_t c : key_columns) {
    const int cmp = compareField(a[c], b[c]);
    if (cmp != 0) return cmp < 0;
  }
  return false;
}

CsvTable mergeResultTables(const std::vector<CsvTable>& tables) {
  if (tables.empty()) throw InputError("merge: no input files");
  CsvTable out;
  out.header = tables.front().header;
  // Files of older versions (without the representation columns) join newer ones: their grid
  // rows get the representation columns of a grid at their resolution.
  const bool upgrade = std::any_of(tables.begin(), tables.end(),
                                   [](const CsvTable& t) { return t.header == resultColumns(); });
  if (upgrade && isResultsHeader(out.header)) out.header = resultColumns();
  CsvTable keyed;
  keyed.file = tables.front().file;
  keyed.header = out.header;
  const std::vector<std::size_t> key = instanceKeyColumns(keyed);
  std::set<std::vector<std::string>> seen;
  for (const CsvTable& t : tables) {
    const bool pad = t.header == gridResultColumns() && out.header == resultColumns();
    if (t.header != out.header && !pad) {
      throw InputError(t.file + ": header differs from " + tables.front().file + "'s");
    }
    checkResultTable(t);
    for (const auto& given : t.rows) {
      std::vector<std::string> row = given;
      if (pad) {
        for (std::string& f : gridRepresentationFields(row[1])) row.push_back(std::move(f));
      }
      std::vector<std::string> k;
      for (const std::size_t c : key) k.push_back(row[c]);
      if (seen.insert(std::move(k)).second) out.rows.push_back(std::move(row));
    }
  }
  std::stable_sort(out.rows.begin(), out.rows.end(),
                   [&](const auto& a, const auto& b) { return keyLess(a, b, key); });
  return out;
}

}  // namespace mrmp
