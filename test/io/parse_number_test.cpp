#include "parse_number.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "sanitized_build.hpp"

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

// A random decimal string of the kinds a log or a hostile file holds: an optional sign, leading zeros, 0 to 24
// digits before and after an optional point (so runs at, below and beyond the exact path's 19 digits and its eight
// digit words), an optional exponent reaching subnormals and overflow, and a delimiter or other byte after it.
std::string random_decimal(std::mt19937_64& random) {
  const auto pick = [&](std::uint64_t n) { return random() % n; };
  const auto digits = [&](std::size_t n, std::string& out) {
    for (std::size_t i = 0; i < n; ++i) out += static_cast<char>('0' + pick(10));
  };
  std::string text;
  const std::uint64_t sign = pick(8);
  if (sign < 3) text += '-';
  if (sign == 3) text += '+';
  if (pick(6) == 0) text.append(pick(4), '0');
  // Mostly the short lengths loggers print, sometimes up to 24 digits.
  const auto length = [&] { return pick(3) == 0 ? pick(25) : pick(9); };
  digits(length(), text);
  if (pick(4) != 0) {
    text += '.';
    if (pick(5) == 0) text.append(pick(6), '0');
    digits(length(), text);
  }
  if (pick(10) == 0) {
    text += pick(2) ? 'e' : 'E';
    if (pick(2)) text += pick(2) ? '-' : '+';
    text += std::to_string(pick(2) ? pick(30) : pick(340));
  }
  static constexpr const char* tails[] = {"", ",", "\n", "\r\n", " ", ".", "x", "e", "5"};
  text += tails[pick(std::size(tails))];
  return text;
}

// Strings at the edges of the exact path: mantissas at and around 2^53 (where ties to even decide), every
// fraction length to 23 digits around them, all-nines and all-zero runs, and exact halfway decimals.
std::vector<std::string> edge_decimals() {
  std::vector<std::string> out;
  const std::uint64_t two53 = std::uint64_t{1} << 53;
  for (std::uint64_t m = two53 - 4; m <= two53 + 4; ++m)
    for (int fraction = 0; fraction <= 23; ++fraction) {
      std::string digits = std::to_string(m);
      const auto point = static_cast<std::size_t>(fraction);
      if (point > 0) {
        if (digits.size() <= point) digits = std::string(point + 1 - digits.size(), '0') + digits;
        digits = digits.substr(0, digits.size() - point) + "." + digits.substr(digits.size() - point);
      }
      out.push_back(digits);
      out.push_back("-" + digits);
    }
  for (int n = 1; n <= 24; ++n) {
    out.push_back(std::string(static_cast<std::size_t>(n), '9'));
    out.push_back("0." + std::string(static_cast<std::size_t>(n), '9'));
    out.push_back("9." + std::string(static_cast<std::size_t>(n), '9') + ",");
    out.push_back("0." + std::string(static_cast<std::size_t>(n), '0'));
    out.push_back("-0." + std::string(static_cast<std::size_t>(n), '0') + "1");
    out.push_back(std::string(static_cast<std::size_t>(n), '0') + "1.5");
  }
  // Halfway between two doubles, written out exactly: 1 + 2^-53 and 2^53 + 1 (ties to even), and one digit more.
  for (const char* text : {"1.00000000000000011102230246251565404236316680908203125",
                           "9007199254740993",
                           "9007199254740993.0",
                           "9007199254740995",
                           "0.1",
                           "0.2",
                           "0.3",
                           "-0",
                           "-0.0",
                           "0.",
                           "1.",
                           ".5",
                           "-.5",
                           "4.9e-324",
                           "2.4703282292062327e-324",
                           "2.2250738585072011e-308",
                           "1.7976931348623157e308",
                           "1.7976931348623159e308",
                           "1e23",
                           "8.589973e9",
                           "123456789012345678"})
    out.emplace_back(text);
  return out;
}

// The parser's value and end equal fast_float's (correctly rounded, Eisel-Lemire with its exact fallback) for
// every string, and strtod's value where both read the same whole number: millions of strings in Release, fewer
// under the sanitizers.
TEST(ParseNumber, AgreesWithFastFloatAndStrtodOnMillionsOfDecimals) {
  std::mt19937_64 random(2025);
  std::vector<std::string> cases = edge_decimals();
  const std::size_t random_cases = imutk::test::sanitized_build ? 200'000 : 4'000'000;
  std::size_t compared_with_strtod = 0, plain = 0;
  for (std::size_t i = 0; i < cases.size() + random_cases; ++i) {
    const std::string text = i < cases.size() ? cases[i] : random_decimal(random);
    const char* begin = text.data();
    const char* end = begin + text.size();
    double value = -12345.0;
    PlainDecimal digits;
    const char* stop = parse_double(begin, end, value, digits);
    plain += digits.plain;
    // fast_float reads no leading '+'; parse_double skips one not followed by a sign.
    const char* from = begin + (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+');
    double expected = -12345.0;
    const auto reference = fast_float::from_chars(from, end, expected);
    if (reference.ec != std::errc() && reference.ec != std::errc::result_out_of_range) {
      ASSERT_EQ(stop, nullptr) << text;
      continue;
    }
    ASSERT_EQ(stop, reference.ptr) << text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(value), std::bit_cast<std::uint64_t>(expected)) << text;
    char* strtod_end = nullptr;
    const std::string number(from, reference.ptr);
    const double by_strtod = std::strtod(number.c_str(), &strtod_end);
    if (strtod_end == number.c_str() + number.size()) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(value), std::bit_cast<std::uint64_t>(by_strtod)) << text;
      ++compared_with_strtod;
    }
  }
  // Both paths were taken often, and strtod confirmed nearly every case.
  EXPECT_GT(plain, random_cases / 3);
  EXPECT_LT(plain, random_cases);
  EXPECT_GT(compared_with_strtod, random_cases * 9 / 10);
}

}  // namespace
}  // namespace imutk::io::detail
