// The learned advice: a depth-limited decision tree fitted on experiment outcomes, kept as a
// rule list in a text file (analysis/advice.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

#include "mrmp/analysis/advice.hpp"
#include "mrmp/error.hpp"

namespace mrmp {
namespace {

constexpr const char* kHeader = "mrmp-advice-model";
constexpr int kVersion = 1;

/// The shortest decimal that reads back as `v` (whole numbers without an exponent).
std::string shortest(double v) {
  char buf[64];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// A short decimal t with lo <= t < hi: values up to lo go left, from hi right.
double niceThreshold(double lo, double hi) {
  const double mid = lo + (hi - lo) / 2;
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, mid);
    const double t = std::strtod(buf, nullptr);
    if (t >= lo && t < hi) return t;
  }
  return lo;
}

/// A case as the tree sees it.
struct Item {
  std::vector<double> x;
  std::array<double, 2> loss{};  ///< by SolverChoice
  std::size_t map = 0;
};

class TreeFitter {
 public:
  TreeFitter(const std::vector<AdviceCase>& cases, const AdviceFitParams& params)
      : params_(params) {
    std::map<std::string, std::size_t> map_ids;
    for (const AdviceCase& c : cases) map_ids.emplace(c.map, 0);
    std::size_t next = 0;
    for (auto& [name, id] : map_ids) id = next++;
    maps_ = next;
    for (const AdviceCase& c : cases) {
      Item it;
      it.x = adviceFeatures(c.input);
      for (const SolverChoice s : {SolverChoice::Cbs, SolverChoice::Cbswp}) {
        it.loss[std::size_t(s)] = !c.solvedBy(s) ? 1.0 : (c.fastest(s) ? 0.0 : params.slower_loss);
      }
      it.map = map_ids[c.map];
      items_.push_back(std::move(it));
    }
  }

  AdviceModel fit() {
    std::vector<std::size_t> all(items_.size());
    std::iota(all.begin(), all.end(), 0);
    root_loss_ = leafOf(all).mean_loss * double(all.size());
    grow(all, 0, {});
    AdviceModel m;
    m.cases = items_.size();
    if (leaves_.empty()) return m;
    // The largest leaf becomes the fallback; the other leaves are the rules, in tree order.
    std::size_t largest = 0;
    for (std::size_t i = 1; i < leaves_.size(); ++i) {
      if (leaves_[i].cases > leaves_[largest].cases) largest = i;
    }
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      if (i != largest) m.rules.push_back(leaves_[i]);
    }
    m.otherwise = leaves_[largest];
    m.otherwise.conditions.clear();
    return m;
  }

 private:
  /// The best pick of `idx`, with its case and map counts and mean loss.
  AdviceRule leafOf(const std::vector<std::size_t>& idx) const {
    std::array<double, 2> sum{};
    std::set<std::size_t> maps;
    for (const std::size_t i : idx) {
      sum[0] += items_[i].loss[0];
      sum[1] += items_[i].loss[1];
      maps.insert(items_[i].map);
    }
    AdviceRule r;
    // Ties go to CBSw/P, the solver that solves more.
    r.choice = sum[0] < sum[1] ? SolverChoice::Cbs : SolverChoice::Cbswp;
    r.cases = idx.size();
    r.maps = maps.size();
    r.mean_loss = idx.empty() ? 0.0 : std::min(sum[0], sum[1]) / double(idx.size());
    return r;
  }

  struct Split {
    double gain = 0.0;
    std::size_t feature = 0;
    double threshold = 0.0;
  };

  /// The split of `idx` that lowers the loss most within the leaf limits, if any.
  std::optional<Split> bestSplit(const std::vector<std::size_t>& idx) const {
    const std::size_t n = idx.size();
    std::array<double, 2> total{};
    std::vector<std::size_t> map_total(maps_, 0);
    std::size_t distinct_total = 0;
    for (const std::size_t i : idx) {
      total[0] += items_[i].loss[0];
      total[1] += items_[i].loss[1];
      if (map_total[items_[i].map]++ == 0) ++distinct_total;
    }
    const double before = std::min(total[0], total[1]);
    std::optional<Split> best;
    std::vector<std::size_t> order = idx;
    const std::size_t features = adviceFeatureNames().size();
    for (std::size_t f = 0; f < features; ++f) {
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return items_[a].x[f] < items_[b].x[f];
      });
      std::array<double, 2> left{};
      std::vector<std::size_t> map_left(maps_, 0);
      std::size_t distinct_left = 0, distinct_right = distinct_total;
      for (std::size_t k = 0; k + 1 < n; ++k) {
        const Item& it = items_[order[k]];
        left[0] += it.loss[0];
        left[1] += it.loss[1];
        if (map_left[it.map]++ == 0) ++distinct_left;
        if (map_left[it.map] == map_total[it.map]) --distinct_right;
        const double lo = it.x[f], hi = items_[order[k + 1]].x[f];
        if (!(lo < hi)) continue;
        const std::size_t nl = k + 1, nr = n - nl;
        if (nl < params_.min_leaf_cases || nr < params_.min_leaf_cases) continue;
        if (distinct_left < params_.min_leaf_maps || distinct_right < params_.min_leaf_maps) {
          continue;
        }
        const double after =
            std::min(left[0], left[1]) + std::min(total[0] - left[0], total[1] - left[1]);
        const double gain = before - after;
        if (!best || gain > best->gain + 1e-12) best = Split{gain, f, niceThreshold(lo, hi)};
      }
    }
    return best;
  }

  void grow(const std::vector<std::size_t>& idx, int depth,
            const std::vector<AdviceCondition>& path) {
    std::optional<Split> split;
    if (depth < params_.max_depth) split = bestSplit(idx);
    const double needed = std::max(params_.min_gain * root_loss_, 1e-9);
    if (!split || split->gain < needed) {
      AdviceRule leaf = leafOf(idx);
      leaf.conditions = simplified(path);
      leaves_.push_back(std::move(leaf));
      return;
    }
    std::vector<std::size_t> left, right;
    for (const std::size_t i : idx) {
      (items_[i].x[split->feature] <= split->threshold ? left : right).push_back(i);
    }
    std::vector<AdviceCondition> p = path;
    p.push_back({split->feature, false, split->threshold});
    grow(left, depth + 1, p);
    p.back().greater = true;
    grow(right, depth + 1, p);
  }

  /// The tightest bound per feature and direction, in order of first appearance.
  static std::vector<AdviceCondition> simplified(const std::vector<AdviceCondition>& path) {
    std::vector<AdviceCondition> out;
    for (const AdviceCondition& c : path) {
      auto same = std::find_if(out.begin(), out.end(), [&](const AdviceCondition& o) {
        return o.feature == c.feature && o.greater == c.greater;
      });
      if (same == out.end()) {
        out.push_back(c);
      } else {
        same->threshold = c.greater ? std::max(same->threshold, c.threshold)
                                    : std::min(same->threshold, c.threshold);
      }
    }
    return out;
  }

  AdviceFitParams params_;
  std::vector<Item> items_;
  std::size_t maps_ = 0;
  double root_loss_ = 0.0;
  std::vector<AdviceRule> leaves_;
};

std::string conditionText(const AdviceCondition& c) {
  return adviceFeatureNames()[c.feature] + (c.greater ? " > " : " <= ") + shortest(c.threshold);
}

std::string ruleComment(const AdviceRule& r) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "  # %zu cases of %zu maps, mean loss %.3f", r.cases, r.maps,
                r.mean_loss);
  return r.cases ? buf : "";
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

}  // namespace

AdviceModel fitAdviceModel(const std::vector<AdviceCase>& cases, const AdviceFitParams& params) {
  if (params.max_depth < 0) throw InputError("advice model: max_depth must not be negative");
  AdviceModel m = TreeFitter(cases, params).fit();
  std::set<std::string> maps;
  for (const AdviceCase& c : cases) maps.insert(c.map);
  m.maps.assign(maps.begin(), maps.end());
  return m;
}

Advice AdviceModel::advise(const AdviceInput& input) const {
  const std::vector<double> x = adviceFeatures(input);
  const auto& names = adviceFeatureNames();
  Advice a;
  a.policy = "model";
  for (std::size_t r = 0; r < rules.size(); ++r) {
    const AdviceRule& rule = rules[r];
    const bool match =
        std::all_of(rule.conditions.begin(), rule.conditions.end(), [&](const auto& c) {
          return c.greater ? x[c.feature] > c.threshold : x[c.feature] <= c.threshold;
        });
    if (!match) continue;
    for (const AdviceCondition& c : rule.conditions) {
      a.path.push_back({conditionText(c) + "?",
                        "(" + names[c.feature] + " " + shortest(x[c.feature]) + ")", true});
    }
    a.choice = rule.choice;
    a.reason = "rule " + std::to_string(r + 1) + " of the model";
    return a;
  }
  a.choice = otherwise.choice;
  a.reason = "no rule of the model matches: its fallback";
  return a;
}

std::string adviceModelText(const AdviceModel& m) {
  std::string out =
      "# mrmp advice model: a decision tree over topology statistics, agent density and\n"
      "# resolution (analysis/advice.hpp). Rules are tried in order; the first whose conditions\n"
      "# all hold picks the solver, else `otherwise`. Loss per case: 1 when the pick did not\n"
      "# solve it, 0.5 when it solved it more slowly than the other solver, 0 when faster.\n";
  if (!m.source.empty()) out += "# fitted on " + m.source + "\n";
  out += "# " + std::to_string(m.cases) + " cases of " + std::to_string(m.maps.size()) + " maps\n";
  out += std::string(kHeader) + " " + std::to_string(kVersion) + "\n";
  if (!m.maps.empty()) {
    out += "maps";
    for (const std::string& name : m.maps) out += " " + name;
    out += "\n";
  }
  for (const AdviceRule& r : m.rules) {
    out += "rule";
    for (std::size_t i = 0; i < r.conditions.size(); ++i) {
      out += (i ? " and " : " ") + conditionText(r.conditions[i]);
    }
    out += " -> " + solverChoiceName(r.choice) + ruleComment(r) + "\n";
  }
  out += "otherwise " + solverChoiceName(m.otherwise.choice) + ruleComment(m.otherwise) + "\n";
  return out;
}

AdviceModel parseAdviceModel(const std::string& text, const std::string& file) {
  AdviceModel m;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header = false, otherwise = false;
  const auto& names = adviceFeatureNames();
  const auto solver = [&](const std::string& t) {
    const auto c = parseSolverChoice(t);
    if (!c) throw ParseError(file, number, "unknown solver '" + t + "' (expected cbs or cbswp)");
    return *c;
  };
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    const std::vector<std::string> t =
        tokens(hash == std::string::npos ? line : line.substr(0, hash));
    if (t.empty()) continue;
    if (!header) {
      if (t.size() != 2 || t[0] != kHeader || t[1] != std::to_string(kVersion)) {
        throw ParseError(file, number,
                         "not an advice model: expected '" + std::string(kHeader) + " " +
                             std::to_string(kVersion) + "'");
      }
      header = true;
      continue;
    }
    if (otherwise) throw ParseError(file, number, "nothing may follow the 'otherwise' line");
    if (t[0] == "maps") {
      m.maps.assign(t.begin() + 1, t.end());
    } else if (t[0] == "otherwise") {
      if (t.size() != 2) throw ParseError(file, number, "expected 'otherwise cbs|cbswp'");
      m.otherwise.choice = solver(t[1]);
      otherwise = true;
    } else if (t[0] == "rule") {
      AdviceRule r;
      std::size_t i = 1;
      while (i < t.size() && t[i] != "->") {
        if (i + 2 >= t.size()) {
          throw ParseError(file, number, "expected 'FEATURE <= NUMBER' or 'FEATURE > NUMBER'");
        }
        const auto f = std::find(names.begin(), names.end(), t[i]);
        if (f == names.end()) throw ParseError(file, number, "unknown feature '" + t[i] + "'");
        AdviceCondition c;
        c.feature = std::size_t(f - names.begin());
        if (t[i + 1] != "<=" && t[i + 1] != ">") {
          throw ParseError(file, number,
                           "expected <= or > after " + t[i] + ", got '" + t[i + 1] + "'");
        }
        c.greater = t[i + 1] == ">";
        char* end = nullptr;
        c.threshold = std::strtod(t[i + 2].c_str(), &end);
        if (end == t[i + 2].c_str() || *end != '\0' || !std::isfinite(c.threshold)) {
          throw ParseError(file, number, "expected a finite number, got '" + t[i + 2] + "'");
        }
        r.conditions.push_back(c);
        i += 3;
        if (i < t.size() && t[i] == "and")
          ++i;
        else if (i < t.size() && t[i] != "->") {
          throw ParseError(file, number, "expected 'and' or '->', got '" + t[i] + "'");
        }
      }
      if (i + 2 != t.size()) throw ParseError(file, number, "expected '-> cbs|cbswp' at the end");
      r.choice = solver(t[i + 1]);
      m.rules.push_back(std::move(r));
    } else {
      throw ParseError(file, number,
                       "unknown line '" + t[0] + "' (expected maps, rule or otherwise)");
    }
  }
  if (!header) throw ParseError(file, 0, "empty advice model");
  if (!otherwise) throw ParseError(file, number, "the model has no 'otherwise' line");
  return m;
}

AdviceModel loadAdviceModel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot read advice model");
  std::ostringstream text;
  text << in.rdbuf();
  return parseAdviceModel(text.str(), path);
}

}  // namespace mrmp
