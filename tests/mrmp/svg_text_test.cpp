#include "mrmp/svg_text.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace mrmp {
namespace {

TEST(SvgText, EscapesTheFiveXmlSpecialCharacters) {
  EXPECT_EQ(xmlEscape("a & b <c> \"d\" 'e'"), "a &amp; b &lt;c&gt; &quot;d&quot; &#39;e&#39;");
  EXPECT_EQ(xmlEscape("plain text"), "plain text");
  EXPECT_EQ(xmlEscape(""), "");
}

TEST(SvgText, NumbersAreShortFiniteAndNeverMinusZero) {
  EXPECT_EQ(svgNumber(2.0, 4), "2");
  EXPECT_EQ(svgNumber(0.25, 4), "0.25");
  EXPECT_EQ(svgNumber(-1.5, 2), "-1.5");
  EXPECT_EQ(svgNumber(1.23456, 4), "1.2346");
  EXPECT_EQ(svgNumber(1.23456, 2), "1.23");
  EXPECT_EQ(svgNumber(-0.00001, 4), "0");
  EXPECT_EQ(svgNumber(-0.0, 2), "0");
  EXPECT_EQ(svgNumber(120.0, 0), "120");
  EXPECT_EQ(svgNumber(std::numeric_limits<double>::quiet_NaN(), 4), "0");
  EXPECT_EQ(svgNumber(std::numeric_limits<double>::infinity(), 4), "0");
  EXPECT_EQ(svgNumber(-std::numeric_limits<double>::infinity(), 2), "0");
  // Every digit of a large value, not a truncated one.
  const std::string big = svgNumber(1e300, 4);
  EXPECT_EQ(big.size(), 301u);
  EXPECT_EQ(big.substr(0, 2), "10");
}

}  // namespace
}  // namespace mrmp
