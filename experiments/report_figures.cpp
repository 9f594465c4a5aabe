#include "mrmp/experiments/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace mrmp {
namespace {

const char* const kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                               "#E69F00", "#56B4E9", "#000000"};
const Marker kMarkers[] = {Marker::Circle,       Marker::Square, Marker::Triangle, Marker::Diamond,
                           Marker::TriangleDown, Marker::Cross,  Marker::Plus};
constexpr std::size_t kSlots = sizeof kColors / sizeof *kColors;
const char* const kDashes[] = {"", "4,2", "1.2,1.6", "6,1.5,1.2,1.5"};

/// The registry's solvers keep their places whatever else a report holds.
int fixedSlot(const std::string& label) {
  const char* const kFixed[] = {"cbs", "cbswp", "pbs", "pp"};
  for (int i = 0; i < 4; ++i) {
    if (label == kFixed[i]) return i;
  }
  return -1;
}

const char* resolutionDash(std::size_t i) {
  return kDashes[i % (sizeof kDashes / sizeof *kDashes)];
}

std::vector<int> resolutionsOf(const std::vector<const ReportRecord*>& records) {
  std::set<int> rs;
  for (const ReportRecord* r : records) rs.insert(r->resolution);
  return {rs.begin(), rs.end()};
}

/// "CBS r=2"; for another representation than a grid (the figure's title names it) "CBS".
std::string seriesLabel(const std::string& solver, int r,
                        const std::vector<const ReportRecord*>& records) {
  if (!records.empty() && !records.front()->roadmap.empty()) return solverDisplayName(solver);
  return solverDisplayName(solver) + " r=" + std::to_string(r);
}

/// Sideways shift (pt) of series `k` of `n`, at most 6 pt either way.
double offset(std::size_t k, std::size_t n, double step) {
  if (n < 2) return 0.0;
  step = std::min(step, 12.0 / double(n - 1));
  return (double(k) - double(n - 1) / 2.0) * step;
}

SolverStyle styleOf(const std::map<std::string, SolverStyle>& styles, const std::string& label) {
  const auto it = styles.find(label);
  return it == styles.end() ? SolverStyle{kColors[0], kMarkers[0]} : it->second;
}

SvgPlot newPlot(const std::string& title, const std::string& x, const std::string& y,
                const FigureOptions& options) {
  SvgPlot plot(title, x, y);
  plot.setWidthInches(options.width_in);
  plot.setShowTitle(options.titles);
  return plot;
}

}  // namespace

std::map<std::string, SolverStyle> solverStyles(const std::vector<std::string>& solvers) {
  std::map<std::string, SolverStyle> out;
  std::size_t next = 4;  // after the registry's four
  for (const std::string& s : solvers) {
    const int fixed = fixedSlot(s);
    const std::size_t slot = fixed >= 0 ? std::size_t(fixed) : next++;
    out[s] = {kColors[slot % kSlots], kMarkers[(slot + slot / kSlots) % kSlots]};
  }
  return out;
}

std::string optimalSolver(const std::vector<std::string>& solvers) {
  if (std::find(solvers.begin(), solvers.end(), "cbs") != solvers.end()) return "cbs";
  for (const std::string& s : solvers) {
    if (s.rfind("cbs[", 0) == 0) return s;
  }
  return {};
}

SvgPlot runtimePlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers,
                    const std::map<std::string, SolverStyle>& styles, const std::string& title,
                    const FigureOptions& options) {
  SvgPlot plot =
      newPlot(title + ": instances solved within a time", "time (s)", "instances solved", options);
  plot.setLogX(true);
  const std::vector<int> rs = resolutionsOf(records);
  for (std::size_t si = 0; si < solvers.size(); ++si) {
    const SolverStyle style = styleOf(styles, solvers[si]);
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
      s.label = seriesLabel(solvers[si], rs[ri], records);
      s.color = style.color;
      s.marker = style.marker;
      s.max_markers = 6;
      s.dash = resolutionDash(ri);
      s.style = PlotStyle::Step;
      s.x_offset_pt = offset(si, solvers.size(), 1.0);
      for (std::size_t i = 0; i < times.size(); ++i) s.points.emplace_back(times[i], double(i + 1));
      plot.add(std::move(s));
    }
  }
  return plot;
}

SvgPlot successPlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers,
                    const std::map<std::string, SolverStyle>& styles, const std::string& title,
                    const FigureOptions& options) {
  SvgPlot plot =
      newPlot(title + ": success rate", "agents", "fraction of scenarios solved", options);
  plot.setYRange(-0.04, 1.04);
  const std::vector<int> rs = resolutionsOf(records);
  // Scenarios present at each resolution, per map, and the agent counts seen.
  std::vector<std::set<std::pair<std::string, std::string>>> units(rs.size());
  std::vector<std::set<int>> counts(rs.size());
  for (const ReportRecord* r : records) {
    const auto ri = std::size_t(std::find(rs.begin(), rs.end(), r->resolution) - rs.begin());
    units[ri].emplace(r->map, r->unit);
    counts[ri].insert(r->agents);
  }
  // Solver by solver, as in every figure, each resolution a dash.
  const std::size_t series = rs.size() * solvers.size();
  for (std::size_t si = 0; si < solvers.size(); ++si) {
    const SolverStyle style = styleOf(styles, solvers[si]);
    for (std::size_t ri = 0; ri < rs.size(); ++ri) {
      std::map<int, std::set<std::pair<std::string, std::string>>> solved_at;
      for (const ReportRecord* r : records) {
        if (r->solved && r->solver == solvers[si] && r->resolution == rs[ri]) {
          solved_at[r->agents].emplace(r->map, r->unit);
        }
      }
      if (solved_at.empty()) continue;
      PlotSeries s;
      s.label = seriesLabel(solvers[si], rs[ri], records);
      s.color = style.color;
      s.marker = style.marker;
      s.dash = resolutionDash(ri);
      s.style = PlotStyle::LinePoints;
      s.x_offset_pt = offset(si * rs.size() + ri, series, 1.6);
      for (const int k : counts[ri]) {
        s.points.emplace_back(k, double(solved_at[k].size()) / double(units[ri].size()));
      }
      plot.add(std::move(s));
    }
  }
  return plot;
}

SvgPlot costRatioPlot(const std::vector<const ReportRecord*>& records, const std::string& solver,
                      const std::string& optimal, const std::map<std::string, SolverStyle>& styles,
                      const std::string& title, const FigureOptions& options) {
  const std::string name = solverDisplayName(solver) + " / " + solverDisplayName(optimal);
  SvgPlot plot = newPlot(title + ": " + name + " sum of costs", "agents",
                         "sum-of-costs ratio (" + name + ")", options);
  plot.addReferenceLine(1.0);
  // (map, r, scenario, agents) -> cost of each solver.
  using Key = std::tuple<std::string, int, std::string, int>;
  std::map<Key, double> base;
  std::map<Key, double> other;
  for (const ReportRecord* r : records) {
    if (!r->solved || !r->cost || !std::isfinite(*r->cost)) continue;
    const Key key{r->map, r->resolution, r->unit, r->agents};
    if (r->solver == optimal) base[key] = *r->cost;
    if (r->solver == solver) other[key] = *r->cost;
  }
  const SolverStyle style = styleOf(styles, solver);
  const std::vector<int> rs = resolutionsOf(records);
  std::size_t pairs = 0;
  for (std::size_t ri = 0; ri < rs.size(); ++ri) {
    PlotSeries points;
    points.color = style.color;
    points.marker = style.marker;
    points.style = PlotStyle::Points;
    points.opacity = 0.35;
    // Resolutions side by side around each agent count.
    points.x_offset_pt = offset(ri, rs.size(), 3.0);
    std::map<int, std::pair<double, int>> sums;
    for (const auto& [key, c] : base) {
      if (std::get<1>(key) != rs[ri] || c <= 0) continue;
      const auto w = other.find(key);
      if (w == other.end()) continue;
      const double ratio = w->second / c;
      points.points.emplace_back(std::get<3>(key), ratio);
      sums[std::get<3>(key)].first += ratio;
      ++sums[std::get<3>(key)].second;
      ++pairs;
    }
    if (points.points.empty()) continue;
    PlotSeries mean;
    mean.label = "mean r=" + std::to_string(rs[ri]);
    mean.color = points.color;
    mean.marker = style.marker;
    mean.dash = resolutionDash(ri);
    mean.style = PlotStyle::LinePoints;
    mean.x_offset_pt = points.x_offset_pt;
    for (const auto& [k, s] : sums) mean.points.emplace_back(k, s.first / s.second);
    plot.add(std::move(points));
    plot.add(std::move(mean));
  }
  plot.setNote(std::to_string(pairs) + " instances solved by both (dots: one instance each)");
  return plot;
}

}  // namespace mrmp
