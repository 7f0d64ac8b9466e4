#pragma once
// What every reader does after decoding: timing analysis, rate, the gap policy, segment cutting and the
// minimum-length check. Shared so that text and MAT files follow the same rules.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "imutk/io/log.hpp"
#include "imutk/io/reader.hpp"
#include "time_column.hpp"

namespace imutk::io::detail {

struct DecodedLog {
  std::string source;
  std::vector<Channel> channels;         // equal lengths, scale applied
  TimeColumn time_s;                     // seconds from the first sample; empty: no time column
  double time_origin_s = 0.0;            // the first sample's own time stamp in seconds (time_s counts from it)
  std::vector<std::string> skipped_columns;
};

// Where sample k (0-based) came from, for error messages: its text line, or 0 when there are no lines (MAT).
using SampleLine = std::function<std::size_t(std::size_t sample)>;

// Throws UsageError for a non-positive or non-finite rate or scale.
void validate_options(const ReadOptions& options);

// The scale for a channel: its channel_scale entry, else options.scale, else 1.
[[nodiscard]] double scale_for(const ReadOptions& options, const std::string& channel);

[[nodiscard]] ImuLog finish_log(DecodedLog decoded, const ReadOptions& options, const SampleLine& line_of_sample);

}  // namespace imutk::io::detail
