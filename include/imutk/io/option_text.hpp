#pragma once
// The text of the reading options a command takes: --scale "F" or "col=F,..." (F a positive number or a ratio of
// two, "1/131": raw counts to deg/s), --units "U" or "col=U,...", and --time-unit. Each throws UsageError naming
// the bad item.
#include <string>

#include "imutk/io/reader.hpp"

namespace imutk::io {

// Sets read.scale or read.channel_scale from `text` (empty: unchanged).
void parse_scale(const std::string& text, ReadOptions& read);

// One unit for every channel ("deg/s") or per channel ("gx=deg/s,gy=deg/s,ax=g"); fills options.units or
// options.channel_units.
void parse_units(const std::string& text, ReadOptions& options);

// s, ms, us or ns.
[[nodiscard]] TimeUnit parse_time_unit(const std::string& text);

}  // namespace imutk::io
