#include "column_choice.hpp"

#include <algorithm>

#include "column_names.hpp"
#include "imutk/core/error.hpp"

namespace imutk::io::detail {
namespace {

std::size_t find(const ColumnTable& table, const std::string& name) {
  const auto found = std::find(table.names.begin(), table.names.end(), name);
  return found == table.names.end() ? no_column : static_cast<std::size_t>(found - table.names.begin());
}

// The problem, and the names to choose from: the first 20 of them (a header of 100 000 names is no help in one
// line), none when the file does not look like a log (its first line is then not shown).
[[noreturn]] void fail_unknown(const ColumnTable& table, const std::string& problem) {
  constexpr std::size_t shown = 20;
  if (!table.looks_like_log)
    throw InputError(table.source, 0, 0,
                     problem + "; no number in the first data row: not a delimited numeric log (its " + table.noun +
                         " names are not shown)");
  std::vector<std::string> names(table.names.begin(),
                                 table.names.begin() + static_cast<std::ptrdiff_t>(std::min(shown, table.names.size())));
  std::string list = join_names(names);
  if (table.names.size() > shown) list += " and " + std::to_string(table.names.size() - shown) + " more";
  throw InputError(table.source, 0, 0, problem + "; the " + table.noun + "s are: " + list);
}

void choose_time(const ColumnTable& table, const ReadOptions& options, ColumnChoice& choice) {
  const std::string& wanted = options.time_column;
  if (wanted == "none") return;
  if (wanted.empty()) {
    if (!table.names_stated) return;
    for (std::size_t i = 0; i < table.names.size() && choice.time == no_column; ++i)
      if (is_time_name(table.names[i])) choice.time = i;
    return;
  }
  choice.time = find(table, wanted);
  if (choice.time == no_column && wanted.front() == '#') choice.time = find(table, wanted.substr(1));
  if (choice.time != no_column) return;
  if (!table.time_may_be_elsewhere) fail_unknown(table, "time " + table.noun + " '" + wanted + "' not found");
  choice.time_elsewhere = wanted;
}

void choose_channels(const ColumnTable& table, const ReadOptions& options,
                     const std::function<bool(std::size_t)>& is_text_column, ColumnChoice& choice) {
  if (!options.columns.empty()) {
    for (const auto& name : options.columns) {
      const std::size_t index = find(table, name);
      if (index == no_column) fail_unknown(table, table.noun + " '" + name + "' not found");
      if (std::find(choice.channels.begin(), choice.channels.end(), index) != choice.channels.end())
        throw UsageError(table.noun + " '" + name + "' selected twice");
      choice.channels.push_back(index);
    }
    return;
  }
  for (std::size_t i = 0; i < table.names.size(); ++i) {
    if (i == choice.time) continue;
    if (is_text_column && is_text_column(i)) {
      choice.skipped.push_back(table.names[i]);
      continue;
    }
    choice.channels.push_back(i);
  }
  if (choice.channels.empty())
    fail_unknown(table, "no numeric data " + table.noun + "s" +
                            std::string(choice.time != no_column ? " besides the time " + table.noun : ""));
}

}  // namespace

ColumnChoice choose_columns(const ColumnTable& table, const ReadOptions& options,
                            const std::function<bool(std::size_t)>& is_text_column) {
  ColumnChoice choice;
  choose_time(table, options, choice);
  for (const auto& [name, scale] : options.channel_scale)
    if (find(table, name) == no_column) fail_unknown(table, "'" + name + "' given a scale is not a " + table.noun);
  choose_channels(table, options, is_text_column, choice);
  return choice;
}

TimeUnit time_column_unit(const ColumnTable& table, std::size_t column, const std::string& name,
                          const ReadOptions& options) {
  if (options.time_unit) return *options.time_unit;
  if (column < table.units.size() && !table.units[column].empty()) {
    const auto stated = time_unit_from_text(table.units[column]);
    if (!stated)
      throw InputError(table.source, table.header_line, column + 1,
                       "time " + table.noun + " unit [" + table.units[column] +
                           "] not understood (s, ms, us or ns); state the time unit");
    return *stated;
  }
  return time_unit_from_name(name).value_or(TimeUnit::s);
}

}  // namespace imutk::io::detail
