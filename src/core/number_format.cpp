#include "imutk/core/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

namespace imutk {
namespace {

// More digits than a double holds are noise; the bound also keeps a requested precision of INT_MAX from writing
// billions of them.
constexpr int max_digits = 40;

}  // namespace

std::string format_number(double value, int significant) {
  std::ostringstream out;
  out.precision(std::clamp(significant, 0, max_digits));
  out << value;
  return out.str();
}

std::string format_fixed(double value, int decimals) {
  // Sized by a first snprintf: a fixed buffer would cut 1e300 written in full.
  decimals = std::clamp(decimals, 0, max_digits);
  const int size = std::snprintf(nullptr, 0, "%.*f", decimals, value);
  std::string text(static_cast<std::size_t>(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), "%.*f", decimals, value);
  text.pop_back();
  if (!text.empty() && text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string format_shortest(double value) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

}  // namespace imutk
