#pragma once
/// \file
/// Quoting input text in one-line error messages.

#include <cstdio>
#include <string>

namespace mrmp {

/// `text` with control characters written as \xNN, so a message that quotes keys, values or a
/// parser's own words stays on one line.
inline std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", unsigned(u));
      out += hex;
    }
  }
  return out;
}

}  // namespace mrmp
