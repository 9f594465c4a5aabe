#pragma once
/// \file
/// Joining the results files of shards (or of several runs) into one.

#include <string>
#include <vector>

#include "mrmp/experiments/csv_table.hpp"

namespace mrmp {

/// The instance-key columns of `table` present in it, in sort order: map_name, resolution,
/// scenario, algorithm, params, seed, roadmap, roadmap_params, agents (the optional ones only
/// when present). Throws
/// ParseError naming the file when map_name, resolution, scenario, algorithm or agents is
/// missing.
std::vector<std::size_t> instanceKeyColumns(const CsvTable& table);

/// Orders rows by their key columns, comparing fields numerically when both are numbers.
bool keyLess(const std::vector<std::string>& a, const std::vector<std::string>& b,
             const std::vector<std::size_t>& key_columns);

/// The rows of every table, each instance key once (its first occurrence in argument order),
/// sorted by key. All tables must have the same header, except that results files of an older
/// version (gridResultColumns()) join current ones, their rows given a grid representation
/// (gridRepresentationFields); throws InputError naming the file whose header differs otherwise,
/// and ParseError naming the file, line and column of a field checkResultTable rejects.
CsvTable mergeResultTables(const std::vector<CsvTable>& tables);

}  // namespace mrmp
