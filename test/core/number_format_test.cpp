#include "imutk/core/number_format.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <limits>
#include <string>

namespace imutk {
namespace {

std::string printf_g(int precision, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", precision, value);
  return text;
}

// The formatters that format_number replaced were ostream-with-precision and printf "%g"/"%.3g"/"%.4g"; every
// one of them must read the same through it, or a message or report changes.
TEST(NumberFormat, SignificantDigitsAreThoseOfPrintfG) {
  for (const double value : {0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 2.0 / 3.0, 123456.5, 1234567.0, 1e-5, 9.9996e-5,
                             -42.125, 95.0, 1e300, 5e-324, 0.15, 2.5, 0.000123456})
    for (const int precision : {1, 2, 3, 4, 5, 6, 10})
      EXPECT_EQ(format_number(value, precision), printf_g(precision, value)) << value << " at " << precision;
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_number(1.0 / 3.0, 2147483647).size(), 42u);  // "0." and 40 digits
}

TEST(NumberFormat, FixedDecimalsRoundAsPrintfAndDropTheSignOfZero) {
  EXPECT_EQ(format_fixed(0.91988, 2), "0.92");
  EXPECT_EQ(format_fixed(12.5, 0), "12");  // round half to even, as printf
  EXPECT_EQ(format_fixed(-1.25, 1), "-1.2");
  EXPECT_EQ(format_fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(format_fixed(-0.0, 0), "0");
  EXPECT_EQ(format_fixed(-0.4, 0), "0");
  EXPECT_EQ(format_fixed(-std::numeric_limits<double>::infinity(), 2), "-inf");
  EXPECT_EQ(format_fixed(0.5, 2147483647).size(), 42u);
  EXPECT_EQ(format_fixed(0.5, -3), "0");
  EXPECT_EQ(format_fixed(1e300, 2).size(), 304u);  // in full, not cut at a buffer
}

TEST(NumberFormat, ShortestReadsBackExactly) {
  EXPECT_EQ(format_shortest(0.1), "0.1");
  EXPECT_EQ(format_shortest(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_shortest(95.0), "95");
  for (const double value : {5e-324, 0.1 + 0.2, 1e300, -2.0 / 3.0}) {
    const std::string text = format_shortest(value);
    double back = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, value) << text;
  }
}

}  // namespace
}  // namespace imutk
