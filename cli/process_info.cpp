#include "cli/process_info.hpp"

#include <sys/resource.h>

namespace mrmp::cli {

std::size_t peakRssBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace mrmp::cli
