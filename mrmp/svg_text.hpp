#pragma once
/// \file
/// The text of SVG and HTML files: escaped strings and short, finite numbers. Shared by every
/// writer of pictures (the report's charts, the plan pictures and animations), so that they
/// escape and print numbers alike.

#include <string>

namespace mrmp {

/// `text` with &, <, >, " and ' escaped for XML (and HTML): fit for element text and for
/// attribute values in either kind of quotes.
std::string xmlEscape(const std::string& text);

/// `v` with at most `decimals` decimals (0 to 17) and no trailing zeros ("2", "0.25", "-1.5"):
/// never "-0", and "0" for NaN and infinities, which no SVG reader accepts.
std::string svgNumber(double v, int decimals);

}  // namespace mrmp
