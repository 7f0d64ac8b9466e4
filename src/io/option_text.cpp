#include "imutk/io/option_text.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "column_names.hpp"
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

// "a=1,b=2" as trimmed (name, value) pairs; nullopt when an item has no '=' or an empty name or value.
std::optional<std::vector<std::pair<std::string, std::string_view>>> per_channel_items(std::string_view rest) {
  std::vector<std::pair<std::string, std::string_view>> items;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = detail::trim_text(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const auto equals = item.find('=');
    if (equals == std::string_view::npos) return std::nullopt;
    const std::string_view name = detail::trim_text(item.substr(0, equals));
    const std::string_view value = detail::trim_text(item.substr(equals + 1));
    if (name.empty() || value.empty()) return std::nullopt;
    items.emplace_back(std::string(name), value);
  }
  return items;
}

}  // namespace

void parse_scale(const std::string& text, ReadOptions& read) {
  if (text.empty()) return;
  if (text.find('=') == std::string::npos) {
    read.scale = parse_factor(text, "--scale");
    return;
  }
  const auto items = per_channel_items(text);
  if (!items) throw UsageError("--scale '" + text + "': expected F or col=F,... (e.g. gx=1/131,gy=1/131)");
  for (const auto& [name, factor] : *items)
    read.channel_scale[name] = parse_factor(factor, "--scale " + name + "=" + std::string(factor));
}

void parse_units(const std::string& text, ReadOptions& options) {
  if (text.find('=') == std::string::npos) {
    options.units = text;
    return;
  }
  const auto items = per_channel_items(text);
  if (!items) throw UsageError("--units '" + text + "': expected one unit or col=unit,... (e.g. gx=deg/s,ax=g)");
  for (const auto& [name, unit] : *items) options.channel_units[name] = std::string(unit);
}

TimeUnit parse_time_unit(const std::string& text) {
  if (const auto unit = detail::time_unit_from_text(text)) return *unit;
  throw UsageError("time unit '" + text + "' not understood: use s, ms, us or ns");
}

}  // namespace imutk::io
