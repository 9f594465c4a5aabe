// `mrmp merge`: joins results CSVs (e.g. of shards) into one, without duplicate instances.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/results_merge.hpp"

namespace mrmp::cli {
namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> inputs;
};

int run(const MergeOptions& o) {
  std::vector<CsvTable> tables;
  std::size_t rows = 0;
  for (const std::string& in : o.inputs) {
    tables.push_back(readCsv(in));
    rows += tables.back().rows.size();
  }
  const CsvTable merged = mergeResultTables(tables);
  writeCsv(merged, o.out);
  std::cout << "merged " << o.inputs.size() << " files (" << rows << " rows) into " << o.out << ": "
            << merged.rows.size() << " rows, " << rows - merged.rows.size()
            << " duplicates dropped\n";
  return kExitOk;
}

}  // namespace

Command addMergeCommand(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* sub =
      app.add_subcommand("merge", "Join results CSVs (e.g. shards) into one, sorted, deduplicated");
  sub->add_option("out", o->out, "Output CSV")->required();
  sub->add_option("inputs", o->inputs, "Input CSVs (same header)")
      ->required()
      ->check(CLI::ExistingFile);
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
