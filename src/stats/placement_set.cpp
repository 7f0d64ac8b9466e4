#include "imutk/stats/placement_set.hpp"

#include <algorithm>
#include <memory>

#include "imutk/core/error.hpp"
#include "imutk/io/mat_contents.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/stats/recording_read_options.hpp"

namespace imutk::stats {
namespace {

[[noreturn]] void fail(const Manifest& manifest, const std::string& where, const std::string& problem) {
  throw InputError(manifest.path.string(), 0, 0, where + ": " + problem);
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ",") + name;
  return out;
}

// Checks the variable and its shape before decoding, so the error names the manifest entry that is wrong
// (".variable" when it is absent, ".layout" when the matrix does not have the rows/columns the layout names).
void check_mat_variable(const Manifest& manifest, const RecordingEntry& entry) {
  io::MatContents contents;
  try {
    contents = io::list_mat_variables(entry.path);
  } catch (const InputError& error) {
    fail(manifest, entry.where + ".file", error.what());
  }
  if (!contents.opened) fail(manifest, entry.where + ".file", "cannot open " + entry.path.string() + " as a MATLAB file");
  const io::MatVariableInfo* info = nullptr;
  if (contents.variables.empty()) fail(manifest, entry.where + ".file", entry.path.string() + " holds no variables");
  if (entry.variable.empty()) {
    if (contents.variables.size() > 1)
      fail(manifest, entry.where + ".variable", "missing, and " + entry.file + " holds more than one variable");
    info = &contents.variables.front();
  } else {
    for (const auto& v : contents.variables)
      if (!info && v.name == entry.variable) info = &v;
    if (!info) fail(manifest, entry.where + ".variable", "no variable \"" + entry.variable + "\" in " + entry.file);
  }
  const std::string name = info->name.empty() ? entry.variable : info->name;
  if (info->rank != 2 || !info->real_numeric)
    fail(manifest, entry.where + ".variable", "\"" + name + "\" is not a real 2-D numeric matrix");
  const std::size_t rows = info->rows, cols = info->cols;
  const std::size_t wanted = entry.layout_names.size();
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  const bool fits = entry.layout == io::MatLayout::rows   ? rows == wanted
                    : entry.layout == io::MatLayout::cols ? cols == wanted
                                                          : std::min(rows, cols) == wanted;
  if (!fits)
    fail(manifest, entry.where + ".layout",
         "\"" + name + "\" is " + shape + " but the layout names " + std::to_string(wanted) + " " +
             (entry.layout == io::MatLayout::cols ? "columns" : "rows") + " (" + join(entry.layout_names) + ")");
}

// On a failed text read: which named column is absent, so the error can point at ".value_column" or
// ".time_column". Empty when both exist or the file cannot be listed (the reader's own message then stands).
std::string absent_column_key(const RecordingEntry& entry) {
  io::ReadOptions listing;
  listing.time_column = "none";
  listing.min_samples = 1;
  try {
    const io::ImuLog log = io::read_text(entry.path, listing);
    if (!log.find(entry.value_column)) return "value_column";
    if (!entry.time_column.empty() && !log.find(entry.time_column)) return "time_column";
  } catch (const Error&) {
  }
  return "";
}

Recording load(const Manifest& manifest, const RecordingEntry& entry) {
  if (!entry.has_value())
    fail(manifest, entry.where, "names only gyro/accel channels; the placement comparison needs the \"value\" signal");
  io::ReadOptions options = recording_read_options(manifest, entry);
  options.keep_gaps = true;  // analysed across (the OADEV) and flagged as clock gaps (quality.hpp)
  Recording recording;
  recording.where = entry.where;
  recording.source = recording_source(entry);
  std::string value_name = "value";
  if (entry.is_mat)
    check_mat_variable(manifest, entry);
  else
    value_name = entry.value_column;
  options.columns = {value_name};
  io::ImuLog log;
  try {
    log = io::read_log(entry.path, options);
  } catch (const InputError& error) {
    const std::string key = entry.is_mat ? "" : absent_column_key(entry);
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
  if (entry.is_mat) return entry.file + (entry.variable.empty() ? "" : ":" + entry.variable);
  return entry.file + ":" + entry.value_column;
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
