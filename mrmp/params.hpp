#pragma once
/// \file
/// Parameters as key/value pairs, so sweeps can set them and results can record them.

#include <string>
#include <utility>
#include <vector>

namespace mrmp {

/// An ordered list of (key, value) parameter settings.
using ParamList = std::vector<std::pair<std::string, std::string>>;

}  // namespace mrmp
