#include "imutk/stats/placement_set.hpp"

#include <algorithm>
#include <memory>

#include "imutk/core/error.hpp"
#include "imutk/io/read_options_json.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::stats {
namespace {

[[noreturn]] void fail(const Manifest& manifest, const std::string& where, const std::string& problem) {
  throw InputError(manifest.path.string(), 0, 0, where + ": " + problem);
}

// On a failed read of a log that names its columns: which named column is absent, so the error can point at
// ".value_column" or ".time_column". Empty when both exist or the log cannot be listed (the reader's own message
// then stands).
std::string absent_column_key(const RecordingEntry& entry) {
  io::ReadOptions listing = entry.read;
  listing.time_column = "none";
  listing.rate_hz.reset();
  listing.min_samples = 1;
  try {
    const io::ImuLog log = io::read_log(entry.path, listing);
    if (!log.find(entry.value_column)) return "value_column";
    if (!entry.read.time_column.empty() && !log.find(entry.read.time_column)) return "time_column";
  } catch (const Error&) {
  }
  return "";
}

Recording load(const Manifest& manifest, const RecordingEntry& entry) {
  if (!entry.has_value())
    fail(manifest, entry.where, "names only gyro/accel channels; the placement comparison needs the \"value\" signal");
  io::ReadOptions options = entry.read;
  options.keep_gaps = true;  // analysed across (the OADEV) and flagged as clock gaps (quality.hpp)
  Recording recording;
  recording.where = entry.where;
  recording.source = recording_source(entry);
  // Before decoding, so the error names the key that is wrong (".variable" when absent, ".layout" for a shape).
  if (const auto mismatch = io::check_read_options(options, entry.path))
    fail(manifest, entry.where + "." + mismatch->key, mismatch->problem);
  const std::string value_name = entry.value_channel();
  options.columns = {value_name};
  io::ImuLog log;
  try {
    log = io::read_log(entry.path, options);
  } catch (const InputError& error) {
    const std::string key = io::names_channels(entry.read) ? "" : absent_column_key(entry);
    fail(manifest, key.empty() ? entry.where : entry.where + "." + key, error.what());
  }
  const io::Channel* channel = log.find(value_name);
  if (!channel) fail(manifest, entry.where, "no channel \"" + value_name + "\" in " + entry.file);
  if (!(log.rate_hz > 0.0)) fail(manifest, entry.where, "no sampling rate (give a time row/column or rate_hz)");
  recording.rate_hz = log.rate_hz;
  recording.time_s = log.time_s;
  recording.values = channel->samples;
  recording.breaks = log.breaks;
  return recording;
}

}  // namespace

GroupId group_id(const Manifest& manifest, const GroupEntry& group) {
  GroupId id{group.placement, group.description, {}};
  for (std::size_t f = 0; f < group.conditions.size() && f < manifest.factors.size(); ++f) {
    const Condition& c = group.conditions[f];
    if (c.level == manifest.factors[f].levels.front()) continue;
    id.conditions.push_back(c);
  }
  return id;
}

std::string group_name(const Manifest& manifest, const GroupEntry& group) {
  return qualified_name(group_id(manifest, group));
}

std::string recording_source(const RecordingEntry& entry) {
  const std::string inside = entry.variable_or_column();
  return entry.file + (inside.empty() ? "" : ":" + inside);
}

PlacementSet load_placement_set(const Manifest& manifest, const ProgressCallback& progress) {
  std::size_t total = 0, done = 0;
  for (const auto& group : manifest.groups) total += group.recordings.size();
  PlacementSet set;
  set.manifest = manifest;
  for (const auto& entry : manifest.groups) {
    Group group;
    group.id = group_id(manifest, entry);
    group.name = qualified_name(group.id);
    group.placement = entry.placement;
    group.position_m = entry.position_m;
    group.description = entry.description;
    group.conditions = entry.conditions;
    group.published = entry.published;
    for (const auto& recording : entry.recordings) {
      if (!recording.excluded.empty()) {
        group.excluded.push_back({recording.where, recording_source(recording), recording.excluded});
        continue;
      }
      report_progress(progress, static_cast<double>(done) / static_cast<double>(total), "reading " + recording.file);
      group.recordings.push_back(load(manifest, recording));
      ++done;
    }
    set.groups.push_back(std::move(group));
  }
  if (set.groups.size() < 2) fail(manifest, "groups", "has one group; a comparison needs at least two");
  report_progress(progress, 1.0, "read");
  return set;
}

}  // namespace imutk::stats
