#pragma once
// A number given to a benchmark program's option, checked.

#include <optional>
#include <sstream>
#include <string>

#include "mrmp/error.hpp"
#include "mrmp/number_text.hpp"

namespace mrmp::bench {

/// `text` as a number in [lo, hi] (a whole number when `whole`); throws InputError naming
/// `option` for anything else (text after the number, NaN, infinities, out of range).
inline double optionNumber(const std::string& option, const std::string& text, double lo, double hi,
                           bool whole) {
  const std::optional<double> number = wholeNumber(text);
  const double v = number.value_or(0);
  if (!number || !(v >= lo && v <= hi) || (whole && v != double(static_cast<long long>(v)))) {
    std::ostringstream s;
    s << option << ": expected " << (whole ? "a whole number" : "a number") << " in [" << lo << ", "
      << hi << "] (got '" << text << "')";
    throw InputError(s.str());
  }
  return v;
}

}  // namespace mrmp::bench
