#pragma once
// The manifest's recordings loaded into memory: one time series of the studied signal per recording.
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/stats/manifest.hpp"

namespace imutk::stats {

struct Recording {
  std::string where;           // manifest entry, "groups[0].recordings[3]"
  std::string source;          // "dadots.mat:sparvektor1" or "a2.csv:angle"
  double rate_hz = 0.0;
  std::vector<double> time_s;  // seconds from the first sample (empty when the recording has no time)
  std::vector<double> values;  // the signal
  std::vector<std::size_t> breaks;  // samples after a gap in the time (io::ImuLog::breaks); empty: continuous
};

// A recording the manifest or --exclude leaves out, and why.
struct ExcludedRecording {
  std::string where;
  std::string source;
  std::string reason;
};

struct Group {
  GroupId id;        // see group_id
  std::string name;  // qualified_name(id)
  std::string placement;
  std::optional<std::array<double, 3>> position_m;
  std::string description;
  std::vector<Condition> conditions;  // one per factor, in Manifest::factors order
  std::vector<Recording> recordings;  // the analysed ones
  std::vector<ExcludedRecording> excluded;
  std::optional<Published> published;
};

// The placement, with every condition whose level is not its factor's first level in the manifest (a "motor"
// factor as GroupId::motor). The first levels are named where groups are compared, so a short name is never
// ambiguous in its context.
[[nodiscard]] GroupId group_id(const Manifest& manifest, const GroupEntry& group);
// qualified_name(group_id(...)): "A", "E (motor disabled)", "P (mount tape, temperature 40)".
[[nodiscard]] std::string group_name(const Manifest& manifest, const GroupEntry& group);
// "file:variable" for MAT recordings, "file:column" for text.
[[nodiscard]] std::string recording_source(const RecordingEntry& entry);

struct PlacementSet {
  Manifest manifest;
  std::vector<Group> groups;
};

// Reads every recording. A missing MAT variable, a matrix whose shape does not match the layout, a missing column
// or too few samples is an InputError naming the entry ("groups[2].recordings[4].variable: ..."); so is a manifest
// with one group ("groups: ...").
PlacementSet load_placement_set(const Manifest& manifest, const ProgressCallback& progress = {});

}  // namespace imutk::stats
