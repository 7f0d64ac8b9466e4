#include "parse_number.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace imutk::io::detail {
namespace {

double parsed(const std::string& text, std::size_t* length = nullptr) {
  double value = -12345.0;
  const char* end = parse_double(text.data(), text.data() + text.size(), value);
  EXPECT_NE(end, nullptr) << text;
  if (length != nullptr) *length = end != nullptr ? static_cast<std::size_t>(end - text.data()) : 0;
  return value;
}

// Every digit count up to 22 on either side of the point (the exact path to 19 digits, fast_float beyond), ending
// at the buffer's end or before a delimiter, must give strtod's correctly rounded value and stop at the number's end.
TEST(ParseNumber, AgreesWithStrtodAtEveryDigitCountAndEnd) {
  std::mt19937_64 random(7);
  for (int whole = 0; whole <= 19; ++whole)
    for (int fraction = 0; fraction + whole <= 22; ++fraction) {
      if (whole + fraction == 0) continue;
      for (int trial = 0; trial < 20; ++trial) {
        std::string number = trial % 2 ? "-" : "";
        for (int i = 0; i < whole; ++i) number += static_cast<char>('0' + random() % 10);
        if (whole == 0) number += '0';  // "0.123": a point needs a digit before it
        if (fraction > 0) number += '.';
        for (int i = 0; i < fraction; ++i) number += static_cast<char>('0' + random() % 10);
        const double expected = std::strtod(number.c_str(), nullptr);
        for (const std::string tail : {"", ",", ",1.5\n", "\n0123456789"}) {
          std::size_t length = 0;
          EXPECT_EQ(parsed(number + tail, &length), expected) << number + tail;
          EXPECT_EQ(length, number.size()) << number + tail;
        }
      }
    }
}

TEST(ParseNumber, DigitRunsEndAtAnyByte) {
  // Bytes just outside '0'..'9', and bytes with the high bit set, end a run.
  for (const char stop : {'/', ':', '.', ' ', '\t', 'x', '\x80', '\xff', '\0'}) {
    const std::string text = std::string("12345") + stop + "6789012";
    double value = 0;
    const char* end = parse_double(text.data(), text.data() + text.size(), value);
    ASSERT_NE(end, nullptr);
    if (stop == '.') {
      EXPECT_EQ(value, 12345.6789012);
    } else {
      EXPECT_EQ(value, 12345.0) << static_cast<int>(stop);
      EXPECT_EQ(end, text.data() + 5);
    }
  }
}

TEST(ParseNumber, ExponentsSignsAndFailures) {
  EXPECT_EQ(parsed("1.5e3"), 1500.0);
  EXPECT_EQ(parsed("+2.25"), 2.25);
  EXPECT_EQ(parsed("-0.00000000000000000001"), -1e-20);
  EXPECT_EQ(parsed("12345678901234567890123"), 12345678901234567890123.0);
  double value = 0;
  const std::string bad = "abc";
  EXPECT_EQ(parse_double(bad.data(), bad.data() + bad.size(), value), nullptr);
  EXPECT_TRUE(is_number("0.001234"));
  EXPECT_FALSE(is_number("0.001234x"));
  EXPECT_FALSE(is_number(""));
}

}  // namespace
}  // namespace imutk::io::detail
