#pragma once
// Which columns of a table are the time and which are the channels: the one set of rules that every tabular
// reader (delimited text, MATLAB matrices) applies to ReadOptions' time_column, time_unit, columns and
// channel_scale, so that the same flags mean the same thing whatever the file.
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "imutk/io/reader.hpp"

namespace imutk::io::detail {

inline constexpr std::size_t no_column = std::numeric_limits<std::size_t>::max();

struct ColumnTable {
  std::string source;               // for errors
  std::string noun = "column";      // "column", or "channel" where a matrix's rows may be the channels
  std::vector<std::string> names;   // one per column, unique
  std::vector<std::string> units;   // bracketed units from a header, "" where none; empty: none at all
  bool names_stated = false;        // names from a header or the user (not c1, c2, ...): a time column is found by name
  std::size_t header_line = 0;      // where the names were read, for errors; 0: not from a file's line
  // Time may come from outside the table (a MATLAB time variable): a --time-column that names no column is then
  // handed back in ColumnChoice::time_elsewhere instead of refused.
  bool time_may_be_elsewhere = false;
  // False when the first data row holds no number: the file may be anything (a manifest naming /etc/shadow), so
  // errors say what is wrong without quoting its names.
  bool looks_like_log = true;
};

struct ColumnChoice {
  std::size_t time = no_column;        // the time column, if any
  std::string time_elsewhere;          // a stated time name that is no column (only with time_may_be_elsewhere)
  std::vector<std::size_t> channels;   // in the order they are reported
  std::vector<std::string> skipped;    // text columns left out
};

// Rules: --time-column "none" means no time; a stated name is that column ("#timestamp" also matches
// "timestamp"); otherwise, when the names are stated, the first with a time name (is_time_name). --columns
// selects channels in its order, each once; otherwise every column but the time and the text columns.
// Every --scale name must be a column. `is_text_column` marks columns that are not channels unless asked for by
// name (dates, status words). Throws InputError (UsageError for a column selected twice).
[[nodiscard]] ColumnChoice choose_columns(const ColumnTable& table, const ReadOptions& options,
                                          const std::function<bool(std::size_t)>& is_text_column = {});

// The time column's unit: --time-unit, else its bracketed unit (refused when not a time unit), else its name's
// suffix (time_ms), else seconds. `column` indexes table.units; pass no_column for a time found elsewhere.
[[nodiscard]] TimeUnit time_column_unit(const ColumnTable& table, std::size_t column, const std::string& name,
                                        const ReadOptions& options);

}  // namespace imutk::io::detail
