#pragma once
// How a manifest recording is read: the one translation from a recording's keys to the reader's options, shared by
// the placement set (the studied value) and the balance prediction (the recording's gyro channel).
#include "imutk/io/reader.hpp"
#include "imutk/stats/manifest.hpp"

namespace imutk::stats {

// The options a recording names: its rate, the manifest's path rule, and either the MAT variable and layout (the
// time row or column where the layout names "time") or the text/recorded log's time column, topic and message.
// Which channels to keep and how gaps are treated are the caller's to set.
[[nodiscard]] io::ReadOptions recording_read_options(const Manifest& manifest, const RecordingEntry& entry);

}  // namespace imutk::stats
