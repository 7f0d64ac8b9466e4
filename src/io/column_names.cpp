#include "column_names.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <unordered_map>

#include "imutk/core/error.hpp"
#include "text_tokens.hpp"

namespace imutk::io::detail {
namespace {

std::string_view trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

// The base name and unit suffix of names like "time_ms" or "timestamp_ns".
struct SuffixedName {
  std::string base;
  std::optional<TimeUnit> unit;
};

SuffixedName split_unit_suffix(std::string_view name) {
  const std::string text = lower(name);
  constexpr std::array<std::pair<std::string_view, TimeUnit>, 4> suffixes{
      {{"_ms", TimeUnit::ms}, {"_us", TimeUnit::us}, {"_ns", TimeUnit::ns}, {"_s", TimeUnit::s}}};
  for (const auto& [suffix, unit] : suffixes)
    if (text.size() > suffix.size() && text.ends_with(suffix)) return {text.substr(0, text.size() - suffix.size()), unit};
  return {text, std::nullopt};
}

}  // namespace

ColumnNames name_columns(const std::vector<std::string_view>& header, std::size_t fields, const std::string& source,
                         std::size_t header_line) {
  ColumnNames out;
  if (header.empty()) {
    for (std::size_t i = 0; i < fields; ++i) out.names.push_back(default_name(i));
    out.units.assign(fields, "");
    return out;
  }
  std::unordered_map<std::string, std::size_t> first_use;  // name -> column
  for (std::size_t i = 0; i < header.size(); ++i) {
    auto column = split_column_name(header[i]);
    if (column.name.empty()) column.name = default_name(i);
    if (const auto [at, added] = first_use.emplace(column.name, i); !added)
      throw InputError(
          source, header_line, i + 1,
          "duplicate column name '" + column.name + "' (also column " + std::to_string(at->second + 1) + ")");
    out.names.push_back(std::move(column.name));
    out.units.push_back(std::move(column.units));
  }
  return out;
}

std::string_view trim_text(std::string_view text) { return trim(text); }

namespace {

// A field quoted per RFC 4180: the text between its quotes with each "" read as one quote, then whatever follows
// the closing quote; a quote that is never closed runs to the end. Unquoted fields are returned as they are.
std::string unquote(std::string_view field) {
  if (field.empty() || field.front() != '"') return std::string(field);
  std::string text;
  std::size_t i = 1;
  for (; i < field.size(); ++i) {
    if (field[i] != '"') {
      text += field[i];
    } else if (i + 1 < field.size() && field[i + 1] == '"') {
      text += '"';
      ++i;
    } else {
      break;
    }
  }
  return i < field.size() ? text.append(field.substr(i + 1)) : text;
}

}  // namespace

ColumnName split_column_name(std::string_view quoted_field) {
  const std::string unquoted = unquote(trim(quoted_field));
  std::string_view field = trim(unquoted);
  if (!field.empty() && field.front() == '#') field = trim(field.substr(1));
  ColumnName column;
  const auto open = field.find('[');
  const auto close = field.rfind(']');
  if (open != std::string_view::npos && close != std::string_view::npos && close > open) {
    column.units = std::string(trim(field.substr(open + 1, close - open - 1)));
    column.name = std::string(trim(field.substr(0, open)));
  } else {
    column.name = std::string(field);
  }
  return column;
}

bool is_time_name(std::string_view name) {
  const auto [base, unit] = split_unit_suffix(name);
  if (base == "t" || base == "time" || base == "timestamp") return true;
  if (unit) return false;
  return base == "times" || base == "sec" || base == "secs" || base == "seconds";
}

std::optional<TimeUnit> time_unit_from_name(std::string_view name) {
  auto split = split_unit_suffix(name);
  return is_time_name(name) ? split.unit : std::nullopt;
}

std::optional<TimeUnit> time_unit_from_text(std::string_view text) {
  const std::string unit = lower(trim(text));
  if (unit == "s" || unit == "sec" || unit == "secs" || unit == "second" || unit == "seconds") return TimeUnit::s;
  if (unit == "ms" || unit == "msec") return TimeUnit::ms;
  if (unit == "us" || unit == "\xC2\xB5s" || unit == "usec") return TimeUnit::us;
  if (unit == "ns" || unit == "nsec") return TimeUnit::ns;
  return std::nullopt;
}

double seconds_per(TimeUnit unit) noexcept {
  switch (unit) {
    case TimeUnit::s: return 1.0;
    case TimeUnit::ms: return 1e-3;
    case TimeUnit::us: return 1e-6;
    case TimeUnit::ns: return 1e-9;
  }
  return 1.0;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "(none)" : out;
}

}  // namespace imutk::io::detail
