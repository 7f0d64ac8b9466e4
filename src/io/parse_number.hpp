#pragma once
// Decimal numbers of delimited text, the reader's hottest code: inline, so that the row parser keeps them in its
// loop.
#include <fast_float/fast_float.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <system_error>

namespace imutk::io::detail {

// Appends the run of decimal digits at p (up to `end`) to `mantissa`; returns the end of the run. Digit by digit,
// for the short runs before a point (one digit in most of a log's values): the word step below measured 42 %
// slower there, as two of them in a row lengthen the chain that decides where the next field starts.
inline const char* append_digits(const char* p, const char* end, std::uint64_t& mantissa) {
  while (p < end && static_cast<unsigned>(*p - '0') < 10) mantissa = mantissa * 10 + static_cast<unsigned>(*p++ - '0');
  return p;
}

// The same for the longer runs after a point, eight bytes at a time where eight remain (SWAR, as in Lemire's
// "Parsing series of integers with SIMD"): the run's length in the word is the first byte that is not a digit, and
// the word's leading digits are combined by three multiplications instead of one dependent step per digit (the
// row parser alone: 0.95 to 1.09 GB/s per core on the 12 h log under load, README Benchmarks). The
// mantissa wraps like the digit loop's when a run is long; callers check the digit count before using it.
inline const char* append_digit_words(const char* p, const char* end, std::uint64_t& mantissa) {
  if constexpr (std::endian::native == std::endian::little) {
    constexpr std::uint64_t ones = 0x0101010101010101;
    static constexpr std::uint64_t powers[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
    while (end - p >= 8) {
      std::uint64_t word = 0;
      std::memcpy(&word, p, 8);
      // A byte is a digit when its high nibble is 3 and adding 6 keeps it so; a carry out of a byte >= 0xFA only
      // disturbs the bytes after that non-digit, which are not used.
      const std::uint64_t not_digit =
          ((word & (0xF0 * ones)) ^ (0x30 * ones)) | (((word + 0x06 * ones) & (0xF0 * ones)) ^ (0x30 * ones));
      const int digits = not_digit == 0 ? 8 : std::countr_zero(not_digit) / 8;
      if (digits == 0) return p;
      // The digits' values, the first in the lowest byte, moved up so that the bytes after them drop out and zero
      // bytes (leading zeros) come first; then pairs, fours and the eight combined.
      std::uint64_t value = (word - 0x30 * ones) << (8 * (8 - digits));
      value = value * 10 + (value >> 8);
      value = (((value & 0x000000FF000000FF) * (100 + (1000000ULL << 32))) +
               (((value >> 16) & 0x000000FF000000FF) * (1 + (10000ULL << 32)))) >>
              32;
      mantissa = mantissa * powers[digits] + value;
      p += digits;
      if (digits < 8) return p;
    }
  }
  return append_digits(p, end, mantissa);
}

// Any other number (exponents, more than 19 digits, inf and nan): fast_float, out of the row parser's loop.
[[gnu::noinline, gnu::cold]] inline const char* parse_double_in_general(const char* p, const char* end, double& value) {
  const auto result = fast_float::from_chars(p, end, value);
  return result.ec == std::errc() ? result.ptr : nullptr;
}

// The digits of a plain decimal as parse_double read them: value = (negative ? -1 : 1) * mantissa / 10^fraction.
struct PlainDecimal {
  std::uint64_t mantissa = 0;
  int fraction = 0;
  bool negative = false;
  bool point = false;  // the text had a decimal point
  bool plain = false;  // false: the number took fast_float's general path, the other fields are unset
};

// Plain decimals as loggers print them ("-0.001234"), with at most 19 digits and no exponent, take Clinger's
// exact fast path: an integer mantissa below 2^53 divided by an exactly representable 10^k is one correctly
// rounded IEEE division, so the result equals the correctly rounded decimal. Everything else goes to fast_float.
// A leading '+' is accepted. Returns the end of the number or nullptr; `digits` tells what was read (a plain
// decimal is always finite).
[[gnu::always_inline]] inline const char* parse_double(const char* p, const char* end, double& value,
                                                       PlainDecimal& digits) {
  static constexpr double powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,
                                             1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19};
  if (p < end && *p == '+' && p + 1 < end && *(p + 1) != '-' && *(p + 1) != '+') ++p;
  const char* q = p;
  const bool negative = q < end && *q == '-';
  q += negative;
  std::uint64_t mantissa = 0;
  const char* digits_begin = q;
  q = append_digits(q, end, mantissa);
  std::ptrdiff_t count = q - digits_begin, fraction = 0;
  const bool point = q < end && *q == '.';
  if (point) {
    const char* first = ++q;
    q = append_digit_words(q, end, mantissa);
    fraction = q - first;
    count += fraction;
  }
  if (count > 0 && count <= 19 && mantissa <= (std::uint64_t{1} << 53) && !(q < end && (*q == 'e' || *q == 'E'))) {
    const double magnitude = static_cast<double>(mantissa) / powers_of_ten[fraction];
    value = negative ? -magnitude : magnitude;
    digits = {mantissa, static_cast<int>(fraction), negative, point, true};
    return q;
  }
  digits.plain = false;
  return parse_double_in_general(p, end, value);
}

[[gnu::always_inline]] inline const char* parse_double(const char* p, const char* end, double& value) {
  PlainDecimal unused;
  return parse_double(p, end, value, unused);
}

inline bool is_number(std::string_view field) {
  double value = 0;
  const char* end = parse_double(field.data(), field.data() + field.size(), value);
  return end == field.data() + field.size() && !field.empty();
}

}  // namespace imutk::io::detail
