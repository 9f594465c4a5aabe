#pragma once
/// \file
/// A results CSV as an OMPL benchmark log, the text format that OMPL's Benchmark class writes
/// and Planner Arena's `ompl_benchmark_statistics.py` (Debian: /usr/bin/ompl_benchmark_statistics
/// in ompl-demos) turns into its SQLite database.
///
/// The script reads one experiment per log file, so the whole results file is one experiment,
/// named after the file: planners are the solvers (their labels, ReportData::solvers, with their
/// parameters as common properties), runs are the instances, each with the properties
///
///     time REAL, solved BOOLEAN, cost REAL, status ENUM, map ENUM, resolution INTEGER,
///     scenario INTEGER, agents INTEGER, evaluated_nodes INTEGER, total_nodes INTEGER,
///     makespan INTEGER, memory REAL
///
/// (cost: sum of costs in cells, empty when unsolved; status: the row's status, "invalid" for a
/// solution the validator rejected, "unsolved" for the study's files; memory: the instance's
/// peak resident set in MB, empty when not recorded). The experiment's time limit, seed, host,
/// start date and version (mrmp and the git revision) come from the rows' provenance columns; the
/// memory limit is not recorded (0).

#include <string>

namespace mrmp {

/// Writes the OMPL benchmark log of the results CSV `results` to `path`. Throws ParseError for a
/// bad results file (see loadReportData) and InputError when `path` cannot be written.
void writeOmplBenchmarkLog(const std::string& results, const std::string& path);

}  // namespace mrmp
