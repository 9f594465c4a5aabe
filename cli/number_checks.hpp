#pragma once
// Range checks for numeric command-line options. Each returns a CLI::Validator that reads the
// option's text itself (decimal only: no hex, octal, leading '+' or spaces) and fails with one
// short line, e.g. "--jobs: must be at least 1 (got 0)", instead of CLI11's own range dump.
// Integers with leading zeros are rejected, as CLI11's conversion would read "010" as octal 8
// after the check saw 10. Non-finite numbers ("nan", "inf") are always rejected.

#include <cstdint>
#include <limits>

#include <CLI/CLI.hpp>

namespace mrmp::cli {

/// A whole number in [lo, hi], for int and long options.
CLI::Validator integerIn(long long lo, long long hi);

/// A whole number >= lo (and representable as an int).
inline CLI::Validator integerAtLeast(long long lo) {
  return integerIn(lo, std::numeric_limits<int>::max());
}

/// A whole number in [0, 2^64 - 1], for std::uint64_t options (seeds, node limits): "-1" is an
/// error, not 2^64 - 1.
CLI::Validator nonNegativeInteger();

/// A finite number in [lo, hi] (in (lo, hi] when `lo_open`).
CLI::Validator numberIn(double lo, double hi, bool lo_open = false);

/// A finite positive number of seconds, at most `max_seconds`.
CLI::Validator positiveSeconds(double max_seconds);

}  // namespace mrmp::cli
