#pragma once
/// \file
/// A sweep's results.csv: rows appended atomically, readable after any crash.

#include <string>
#include <vector>

#include "mrmp/experiments/result_row.hpp"

namespace mrmp {

/// An append-only results file.
///
/// Opening it creates the file with its header when new, or checks the header and drops a
/// trailing partial line (a row cut short by a killed writer) when it exists, under an exclusive
/// flock so concurrent openers do not race. Every row is then one write() of the whole line on a
/// descriptor opened with O_APPEND: a reader never sees a partial row and a killed sweep loses at
/// most the rows it had not yet written.
class ResultsFile {
 public:
  /// Opens (creating) `path`. Throws InputError naming the file when it cannot be opened, or
  /// ParseError when it holds another header or a malformed row. A file of an older version
  /// (gridResultColumns()) is read and appended to in its own columns.
  explicit ResultsFile(std::string path);
  /// Closes the file.
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  /// The file.
  const std::string& path() const noexcept { return path_; }
  /// The rows the file held when opened.
  const std::vector<ResultRow>& existing() const noexcept { return existing_; }
  /// Appends `row` with a single write(). Throws InputError when the write fails, or when the
  /// file has the older columns and the row's representation is not a grid.
  void append(const ResultRow& row);

 private:
  std::string path_;
  int fd_ = -1;
  std::size_t columns_ = resultColumns().size();  // of the file's header
  std::vector<ResultRow> existing_;
};

}  // namespace mrmp
