#include "imutk/report/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imutk::report {

namespace {

// More digits than a double holds are noise; the bound also keeps "%.*f" from formatting billions of them.
constexpr int max_digits = 40;

// printf into a string of the size it needs (a fixed buffer would cut 1e300 printed in full).
std::string print(const char* format, int precision, double value) {
  precision = std::clamp(precision, 0, max_digits);
  const int size = std::snprintf(nullptr, 0, format, precision, value);
  std::string text(static_cast<std::size_t>(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, precision, value);
  text.pop_back();
  return text;
}

}  // namespace

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return std::isnan(value) ? "n/a" : (value > 0 ? "inf" : "-inf");
  std::string out = print("%.*f", decimals, value);
  if (out.find_first_not_of("-0.") == std::string::npos && out.front() == '-') out.erase(0, 1);  // no "-0.00"
  return out;
}

std::string significant(double value, int digits) {
  if (!std::isfinite(value)) return fixed(value, 0);
  return print("%.*g", digits, value);
}

std::string p_value(double p) {
  if (!(p > 0.0)) return "< 1e-300";
  if (p >= 0.001) return significant(p, 3);
  return significant(p, 2);
}

std::string p_phrase(double p) { return p > 0.0 ? "p = " + p_value(p) : "p " + p_value(p); }

}  // namespace imutk::report
