#pragma once
/// \file
/// Exceptions thrown for bad input at the edges of the library.

#include <stdexcept>
#include <string>

namespace mrmp {

/// Bad input of any kind (invalid instance, unknown option, unreachable goal...).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file could not be read or parsed. The message names the file and, when known, the line.
class ParseError : public InputError {
 public:
  /// `line` is 1-based; 0 means the whole file (missing, empty...).
  ParseError(std::string file, int line, const std::string& what)
      : InputError(line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what),
        file_(std::move(file)),
        line_(line) {}

  /// The file that failed.
  const std::string& file() const noexcept { return file_; }
  /// The 1-based line that failed, or 0.
  int line() const noexcept { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace mrmp
