#pragma once
/// \file
/// A small CSV reader and writer (RFC 4180 quoting) for result files.

#include <cstddef>
#include <string>
#include <vector>

namespace mrmp {

/// A CSV file read into memory: its header and its rows of text fields.
struct CsvTable {
  std::string file;                            ///< where it was read from (for messages)
  std::vector<std::string> header;             ///< column names
  std::vector<std::vector<std::string>> rows;  ///< every row has header.size() fields
  std::vector<int> lines;                      ///< 1-based line of each row in the file

  /// Index of column `name`, or -1 when absent.
  int column(const std::string& name) const;
  /// Index of column `name`; throws InputError naming the file when absent.
  std::size_t requireColumn(const std::string& name) const;
};

/// Splits one CSV record (without its line end) into fields; quoted fields may hold commas and
/// doubled quotes. Throws InputError for an unterminated quote.
std::vector<std::string> splitCsvLine(const std::string& line);

/// Reads a CSV file with a header line. Rows with a field count other than the header's are an
/// error naming the file and line; a final line without '\n' (a row being written when its
/// writer died) is ignored. Throws ParseError for a missing or empty file.
CsvTable readCsv(const std::string& path);

/// One field, quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& value);

/// The fields joined into one record, terminated by '\n'.
std::string csvLine(const std::vector<std::string>& fields);

/// Writes `table` (header and rows) to `path` through a temporary file renamed into place, so
/// readers never see a half-written file. Throws InputError when it cannot be written.
void writeCsv(const CsvTable& table, const std::string& path);

}  // namespace mrmp
