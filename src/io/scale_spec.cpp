#include "imutk/io/scale_spec.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

#include "imutk/core/error.hpp"

namespace imutk::io {
namespace {

// A number, or a ratio of two ("1/131").
double parse_factor(std::string_view text, const std::string& what) {
  const auto number = [&](std::string_view part, double& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return !part.empty() && error == std::errc() && end == part.data() + part.size() && std::isfinite(value);
  };
  double value = 0.0;
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) {
    if (number(text, value) && value > 0.0) return value;
  } else {
    double numerator = 0.0, denominator = 0.0;
    if (number(text.substr(0, slash), numerator) && number(text.substr(slash + 1), denominator) &&
        numerator > 0.0 && denominator > 0.0)
      return numerator / denominator;
  }
  throw UsageError(what + ": '" + std::string(text) + "' is not a positive number or ratio (e.g. 0.5 or 1/131)");
}

}  // namespace

void parse_scale(const std::string& text, ReadOptions& read) {
  if (text.empty()) return;
  if (text.find('=') == std::string::npos) {
    read.scale = parse_factor(text, "--scale");
    return;
  }
  std::string_view rest = text;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const auto equals = item.find('=');
    if (equals == std::string_view::npos || equals == 0)
      throw UsageError("--scale '" + text + "': expected F or col=F,... (e.g. gx=1/131,gy=1/131)");
    read.channel_scale[std::string(item.substr(0, equals))] =
        parse_factor(item.substr(equals + 1), "--scale " + std::string(item));
  }
}

}  // namespace imutk::io
