#pragma once
// The --scale option of the commands that read logs: "F" (every channel) or "col=F,..." (per channel), where F is a
// positive number or a ratio of two ("1/131", raw counts to deg/s).
#include <string>

#include "imutk/io/reader.hpp"

namespace imutk::io {

// Sets read.scale or read.channel_scale from `text` (empty: unchanged); throws UsageError naming the bad item.
void parse_scale(const std::string& text, ReadOptions& read);

}  // namespace imutk::io
