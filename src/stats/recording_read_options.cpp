#include "imutk/stats/recording_read_options.hpp"

#include <algorithm>

namespace imutk::stats {

io::ReadOptions recording_read_options(const Manifest& manifest, const RecordingEntry& entry) {
  io::ReadOptions options;
  options.rate_hz = entry.rate_hz;
  options.allow_outside_paths = manifest.allow_outside_paths;
  if (entry.is_mat) {
    options.variable = entry.variable;
    options.channel_names = entry.layout_names;
    options.mat_layout = entry.layout;
    const bool has_time =
        std::find(entry.layout_names.begin(), entry.layout_names.end(), "time") != entry.layout_names.end();
    options.time_column = has_time ? "time" : "none";
  } else {
    options.time_column = entry.time_column;
    options.topic = entry.topic;
    options.message = entry.message;
  }
  return options;
}

}  // namespace imutk::stats
