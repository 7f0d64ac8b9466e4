#pragma once
// Column headers: naming a table's columns from its header, "name [units]" splitting, recognising time columns by
// name, and time units.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/io/reader.hpp"

namespace imutk::io::detail {

struct ColumnNames {
  std::vector<std::string> names;  // one per column, unique
  std::vector<std::string> units;  // bracketed units, "" where none
};

// The names and units from a header's fields (an empty name becomes c<k>), else c1, c2, ... for `fields`
// columns when `header` is empty. Throws InputError naming `source` and `header_line` for a duplicate name.
[[nodiscard]] ColumnNames name_columns(const std::vector<std::string_view>& header, std::size_t fields,
                                       const std::string& source, std::size_t header_line);

struct ColumnName {
  std::string name;   // trimmed, without quotes, a leading '#' or the bracketed unit
  std::string units;  // the text inside [...], trimmed; empty when absent
};

// "#timestamp [ns]" -> {"timestamp", "ns"}; "\"gx\"" -> {"gx", ""}; quoted per RFC 4180: "\"c,d\"" -> {"c,d", ""},
// "\"a\"\"b\"" -> {"a\"b", ""}.
[[nodiscard]] ColumnName split_column_name(std::string_view field);

// t, time, timestamp (optionally with a _s/_ms/_us/_ns suffix), times, sec, secs, seconds; case-insensitive.
[[nodiscard]] bool is_time_name(std::string_view name);

// The unit a time column's name implies by its suffix ("time_ms" -> ms), if any.
[[nodiscard]] std::optional<TimeUnit> time_unit_from_name(std::string_view name);

// s, sec, seconds, ms, us, µs, ns (case-insensitive); nullopt otherwise.
[[nodiscard]] std::optional<TimeUnit> time_unit_from_text(std::string_view text);

[[nodiscard]] double seconds_per(TimeUnit unit) noexcept;

// "a, b, c" for error messages.
[[nodiscard]] std::string join_names(const std::vector<std::string>& names);

// Text without leading and trailing white space.
std::string_view trim_text(std::string_view text);

}  // namespace imutk::io::detail
