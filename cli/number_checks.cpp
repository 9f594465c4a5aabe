#include "cli/number_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace mrmp::cli {
namespace {

/// The option's text for a message, cut short when long.
std::string got(const std::string& text) {
  constexpr std::size_t kMax = 40;
  return " (got " + (text.size() > kMax ? text.substr(0, kMax) + "..." : text) + ")";
}

/// `v` in %g form ("1e+07", "0.5").
std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Parses the whole of `text` as a decimal T; `ec` tells a range error from a malformed one.
template <class T>
bool parseWhole(const std::string& text, T& value, std::errc& ec) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  ec = r.ec;
  return r.ptr == end && !text.empty();
}

/// Whether `text` starts with a zero followed by more digits ("010", "-07"): CLI11 would read
/// such text as octal after the check passed it.
bool leadingZero(const std::string& text) {
  const std::size_t i = !text.empty() && text[0] == '-' ? 1 : 0;
  return text.size() > i + 1 && text[i] == '0';
}

/// numberIn with `what` naming the value in messages ("a number", "a number of seconds").
CLI::Validator rangeCheck(double lo, double hi, bool lo_open, const std::string& what,
                          const std::string& desc_prefix) {
  const std::string range =
      std::string(lo_open ? "(" : "[") + numberText(lo) + ", " + numberText(hi) + "]";
  return CLI::Validator(
      [lo, hi, lo_open, what, range](std::string& text) -> std::string {
        double v = 0;
        std::errc ec{};
        const bool whole = parseWhole(text, v, ec);
        const bool inside = whole && ec == std::errc() && std::isfinite(v) &&
                            (lo_open ? v > lo : v >= lo) && v <= hi;
        if (inside) return {};
        return "must be " + what + " in " + range + got(text);
      },
      desc_prefix + range);
}

}  // namespace

CLI::Validator integerIn(long long lo, long long hi) {
  const bool open_top = hi == std::numeric_limits<int>::max();
  const std::string desc = open_top ? ">= " + std::to_string(lo)
                                    : "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        long long v = 0;
        std::errc ec{};
        const bool whole = parseWhole(text, v, ec);
        if (whole && ec == std::errc::result_out_of_range) {
          return text[0] == '-' ? "must be at least " + std::to_string(lo) + got(text)
                                : "must be at most " + std::to_string(hi) + got(text);
        }
        if (!whole || ec != std::errc()) return "must be a whole number" + got(text);
        if (leadingZero(text)) return "must be written without leading zeros" + got(text);
        if (v < lo) return "must be at least " + std::to_string(lo) + got(text);
        if (v > hi) return "must be at most " + std::to_string(hi) + got(text);
        return {};
      },
      desc);
}

CLI::Validator nonNegativeInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!text.empty() && text[0] == '-') return "must not be negative" + got(text);
        unsigned long long v = 0;
        std::errc ec{};
        const bool whole = parseWhole(text, v, ec);
        if (whole && ec == std::errc::result_out_of_range) {
          return "must be at most " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
                 got(text);
        }
        if (!whole || ec != std::errc()) return "must be a whole number" + got(text);
        if (leadingZero(text)) return "must be written without leading zeros" + got(text);
        return {};
      },
      ">= 0");
}

CLI::Validator numberIn(double lo, double hi, bool lo_open) {
  return rangeCheck(lo, hi, lo_open, "a number", "");
}

CLI::Validator positiveSeconds(double max_seconds) {
  return rangeCheck(0.0, max_seconds, true, "a number of seconds", "SECONDS in ");
}

}  // namespace mrmp::cli
