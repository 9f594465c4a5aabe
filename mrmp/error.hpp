#pragma once
/// \file
/// Exceptions thrown for bad input at the edges of the library, and for work stopped by its
/// Termination.

#include <stdexcept>
#include <string>
#include <utility>

#include "mrmp/termination.hpp"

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

/// A build (roadmap, conflict tables, problem file...) stopped because its Termination said so:
/// the deadline passed or the stop flag was set. Not bad input: a caller reports it as a result
/// with status timeout or interrupted. The message names the step that was stopped.
class Interrupted : public std::runtime_error {
 public:
  /// `reason` is StopReason::Deadline or StopReason::Interrupted.
  Interrupted(StopReason reason, std::string step)
      : std::runtime_error(
            step + (reason == StopReason::Interrupted ? ": interrupted" : ": time limit reached")),
        reason_(reason),
        step_(std::move(step)) {}

  /// Why the build stopped.
  StopReason reason() const noexcept { return reason_; }
  /// The step that was stopped ("hybrid grid roadmap", "conflict tables"...).
  const std::string& step() const noexcept { return step_; }

 private:
  StopReason reason_;
  std::string step_;
};

/// Throws Interrupted naming `step` when `termination` (may be null) says stop. Reads the clock:
/// call it at coarse intervals (every lattice row, every few thousand vertices).
inline void throwIfStopped(const Termination* termination, const char* step) {
  if (termination == nullptr) return;
  const StopReason reason = termination->check();
  if (reason != StopReason::None) throw Interrupted(reason, step);
}

}  // namespace mrmp
