#pragma once
// Process-level measurements for the CLI's reports.

#include <cstddef>

namespace mrmp::cli {

/// Peak resident set size of this process so far, in bytes (0 if unknown).
std::size_t peakRssBytes();

}  // namespace mrmp::cli
