#include "experiments/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace mrmp {
namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                               "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
const char* const kDashes[] = {"", "7,4", "2,3", "10,3,2,3"};

const char* solverColor(std::size_t i) { return kColors[i % (sizeof kColors / sizeof *kColors)]; }
const char* resolutionDash(std::size_t i) {
  return kDashes[i % (sizeof kDashes / sizeof *kDashes)];
}

std::vector<int> resolutionsOf(const std::vector<const ReportRecord*>& records) {
  std::set<int> rs;
  for (const ReportRecord* r : records) rs.insert(r->resolution);
  return {rs.begin(), rs.end()};
}

std::string seriesLabel(const std::string& solver, int r) {
  return solverDisplayName(solver) + " r=" + std::to_string(r);
}

}  // namespace

SvgPlot runtimePlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers, const std::string& title) {
  SvgPlot plot(title + ": instances solved within a time", "time (s)", "instances solved");
  plot.setLogX(true);
  const std::vector<int> rs = resolutionsOf(records);
  for (std::size_t si = 0; si < solvers.size(); ++si) {
    for (std::size_t ri = 0; ri < rs.size(); ++ri) {
      std::vector<double> times;
      for (const ReportRecord* r : records) {
        // A NaN would break the sort's ordering; loadReportData never gives one.
        if (r->solved && r->solver == solvers[si] && r->resolution == rs[ri] &&
            std::isfinite(r->time_s)) {
          times.push_back(std::max(r->time_s, 1e-6));
        }
      }
      if (times.empty()) continue;
      std::sort(times.begin(), times.end());
      PlotSeries s;
      s.label = seriesLabel(solvers[si], rs[ri]);
      s.color = solverColor(si);
      s.dash = resolutionDash(ri);
      s.style = PlotStyle::Step;
      for (std::size_t i = 0; i < times.size(); ++i) s.points.emplace_back(times[i], double(i + 1));
      plot.add(std::move(s));
    }
  }
  return plot;
}

SvgPlot successPlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers, const std::string& title) {
  SvgPlot plot(title + ": success rate", "agents", "fraction of scenarios solved");
  plot.setYRange(-0.03, 1.03);
  const std::vector<int> rs = resolutionsOf(records);
  for (std::size_t ri = 0; ri < rs.size(); ++ri) {
    // Scenarios present at this resolution, per map, and the agent counts seen.
    std::set<std::pair<std::string, std::string>> units;
    std::set<int> counts;
    for (const ReportRecord* r : records) {
      if (r->resolution != rs[ri]) continue;
      units.emplace(r->map, r->unit);
      counts.insert(r->agents);
    }
    for (std::size_t si = 0; si < solvers.size(); ++si) {
      std::map<int, std::set<std::pair<std::string, std::string>>> solved_at;
      for (const ReportRecord* r : records) {
        if (r->solved && r->solver == solvers[si] && r->resolution == rs[ri]) {
          solved_at[r->agents].emplace(r->map, r->unit);
        }
      }
      if (solved_at.empty()) continue;
      PlotSeries s;
      s.label = seriesLabel(solvers[si], rs[ri]);
      s.color = solverColor(si);
      s.dash = resolutionDash(ri);
      s.style = PlotStyle::LinePoints;
      for (const int k : counts) {
        s.points.emplace_back(k, double(solved_at[k].size()) / double(units.size()));
      }
      plot.add(std::move(s));
    }
  }
  return plot;
}

SvgPlot costRatioPlot(const std::vector<const ReportRecord*>& records, const std::string& title) {
  SvgPlot plot(title + ": CBSw/P / CBS sum of costs", "agents",
               "sum-of-costs ratio (CBSw/P / CBS)");
  plot.addReferenceLine(1.0);
  // (map, r, scenario, agents) -> cost of each solver.
  using Key = std::tuple<std::string, int, std::string, int>;
  std::map<Key, double> cbs;
  std::map<Key, double> cbswp;
  for (const ReportRecord* r : records) {
    if (!r->solved || !r->cost || !std::isfinite(*r->cost)) continue;
    const Key key{r->map, r->resolution, r->unit, r->agents};
    if (r->solver == "cbs") cbs[key] = *r->cost;
    if (r->solver == "cbswp") cbswp[key] = *r->cost;
  }
  const std::vector<int> rs = resolutionsOf(records);
  std::size_t pairs = 0;
  for (std::size_t ri = 0; ri < rs.size(); ++ri) {
    PlotSeries points;
    points.color = solverColor(ri + 2);
    points.style = PlotStyle::Points;
    points.opacity = 0.45;
    std::map<int, std::pair<double, int>> sums;
    // Resolutions side by side around each agent count.
    const double offset = (double(ri) - double(rs.size() - 1) / 2.0) * 0.6;
    for (const auto& [key, c] : cbs) {
      if (std::get<1>(key) != rs[ri] || c <= 0) continue;
      const auto w = cbswp.find(key);
      if (w == cbswp.end()) continue;
      const double ratio = w->second / c;
      points.points.emplace_back(std::get<3>(key) + offset, ratio);
      sums[std::get<3>(key)].first += ratio;
      ++sums[std::get<3>(key)].second;
      ++pairs;
    }
    if (points.points.empty()) continue;
    PlotSeries mean;
    mean.label = "mean r=" + std::to_string(rs[ri]);
    mean.color = points.color;
    mean.dash = resolutionDash(ri);
    mean.style = PlotStyle::LinePoints;
    for (const auto& [k, s] : sums) mean.points.emplace_back(k + offset, s.first / s.second);
    plot.add(std::move(points));
    plot.add(std::move(mean));
  }
  plot.setNote(std::to_string(pairs) + " instances solved by both (dots: one instance each)");
  return plot;
}

}  // namespace mrmp
