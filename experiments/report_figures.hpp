#pragma once
/// \file
/// The study's three figures for a set of instances (one map or one topology group).

#include <string>
#include <vector>

#include "experiments/report_data.hpp"
#include "experiments/svg_plot.hpp"

namespace mrmp {

/// Instances solved within a time (x: time, log scale; y: instances solved), one line per
/// solver and resolution.
SvgPlot runtimePlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers, const std::string& title);

/// Success rate vs. agents: per solver and resolution, the fraction of the scenarios present
/// (per map) that solved k agents.
SvgPlot successPlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers, const std::string& title);

/// CBSw/P / CBS sum-of-costs ratio on the instances both solved, per agent count: one point per
/// instance and the mean per resolution. Empty when either solver is missing.
SvgPlot costRatioPlot(const std::vector<const ReportRecord*>& records, const std::string& title);

}  // namespace mrmp
