#pragma once
/// \file
/// Reading a number from text that must be nothing else.

#include <optional>
#include <stdexcept>
#include <string>

namespace mrmp {

/// The number that the whole of `text` spells in std::stod's syntax (so "inf" and "nan" too;
/// callers check the range they accept), or nothing for empty text, text after the number or
/// a value out of double's range.
inline std::optional<double> wholeNumber(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::logic_error&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return v;
}

}  // namespace mrmp
