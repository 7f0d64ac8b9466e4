#pragma once
// The placement-study manifest: a JSON file naming groups of recordings. A group is one placement (a name, an
// optional position [x, y, z] in metres in the body frame, an optional description) measured under one set of
// conditions: free factors the user names ("motor": "on", "mount": "foam", "temperature": 40), none required.
//   {"name": "...", "source": "...", "signal": {"name": "angle", "units": "deg"},
//    "plant": "robot.json", "gyro_noise": "gyro_fit.json:gx",   (optional: the robot for --simulate)
//    "paired": ["motor"],                                   (optional: factors to compare at the same placement)
//    "groups": [{"placement": "A", "position": [0.08, 0.0, 0.12], "description": "...",
//                "conditions": {"motor": "on"},
//                "recordings": [{"file": "x.mat", "variable": "v", "layout": "rows:time,value"},
//                               {"file": "a2.csv", "time_column": "t", "value_column": "angle",
//                                "exclude": "spike at sample 1200"}],
//                "published": {"std": 0.92, "mean": 44.19}}]}
// Legacy manifests (a "position" that is a name, "motor" and "label" keys, as the founding study's) are read with
// a one-line migration that Manifest::migration states: position -> placement, motor -> conditions.motor,
// label -> description.
// Parsing is strict: unknown or duplicate keys, wrong types, groups with fewer than two analysed recordings, a
// position that is not three numbers, groups naming different factors, and a "paired" factor with fewer than two
// levels at any placement are InputErrors whose message starts with the entry's path, e.g.
// "groups[2].recordings[4].variable: ...".
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/vocabulary.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::stats {

// A published figure as printed: its value and the number of decimals it was given with, which set how far a
// recomputation may differ and still agree (half a unit in the last printed place).
struct PublishedFigure {
  double value = 0.0;
  int decimals = 0;
};

struct Published {
  std::optional<PublishedFigure> std;   // mean over recordings of each recording's standard deviation
  std::optional<PublishedFigure> mean;  // mean over recordings of each recording's mean
};

struct RecordingEntry {
  std::string where;                 // "groups[0].recordings[3]"
  std::string file;                  // as written in the manifest
  std::filesystem::path path;        // resolved against the manifest's folder
  bool is_mat = false;               // by extension
  // MAT: the variable and which rows/columns hold what ("rows:time,value" -> rows, {"time", "value"}).
  std::string variable;
  io::MatLayout layout = io::MatLayout::detect;
  std::vector<std::string> layout_names;
  // Text: the columns.
  std::string time_column;
  std::string value_column;
  // Recorded-message logs (ROS bags, MCAP, ULog): which topic or ULog message; empty: the only IMU one.
  std::string topic;
  std::string message;
  // Optional IMU channels, so one manifest can also drive the Allan and Kalman analyses.
  std::vector<std::string> gyro;
  std::vector<std::string> accel;
  std::optional<double> rate_hz;     // for recordings without a time row/column
  std::string excluded;              // why the recording is left out ("exclude" or --exclude); empty: analysed
  // True when the recording names the studied signal (a "value" row or a value_column).
  [[nodiscard]] bool has_value() const;
};

// One level of one factor of the study design, both as the user wrote them (a number keeps its printed text).
using Condition = GroupCondition;

struct GroupEntry {
  std::string where;        // "groups[2]"
  std::string placement;    // the placement's name
  std::optional<std::array<double, 3>> position_m;  // [x, y, z] in the body frame, metres
  std::string description;
  std::vector<Condition> conditions;  // one per factor of the study, in Manifest::factors order
  std::vector<RecordingEntry> recordings;  // including excluded ones (RecordingEntry::excluded)
  std::optional<Published> published;
  [[nodiscard]] std::size_t analysed_recordings() const;
};

// A factor of the study and its levels in the order they first appear in the manifest.
struct Factor {
  std::string name;
  std::vector<std::string> levels;
};

struct Manifest {
  std::filesystem::path path;  // the manifest file (empty when parsed from memory)
  std::string name;
  std::string source;
  std::string signal_name = "value";
  std::string signal_units;
  // The robot and gyro placement-compare --simulate takes, as written (relative to the manifest's folder): a plant
  // file, and a noise fit ("fit.json", "fit.json:CHANNEL") or explicit terms ("N=0.02,B=0.004,K=0.01"). Empty: none.
  std::string plant;
  std::string gyro_noise;
  std::vector<GroupEntry> groups;
  std::vector<Factor> factors;       // the conditions the groups name (every group names the same ones)
  std::vector<std::string> paired;   // factors compared at the same placement; from "paired", else every factor
                                     // with two or more levels at some placement
  std::string migration;             // non-empty when legacy keys were read: what they were read as
  bool allow_outside_paths = false;  // recordings (and bag folders' files) may lie outside the manifest's folder
};

// Parses and validates the JSON; `path` names the manifest in errors and is the base for relative file paths.
// Does not touch the recordings' files.
Manifest parse_manifest(std::string_view json_text, const std::filesystem::path& path);

// Reads the file, parses it and checks that every recording's file exists and, unless `allow_outside_paths`, lies
// inside the manifest's folder (`..` and symbolic links resolved); InputError naming ".file" if not.
Manifest read_manifest(const std::filesystem::path& path, bool allow_outside_paths = false);

// Leaves recordings out: each item is an entry ("groups[1].recordings[0]") or a source ("a2.csv",
// "dadots.mat:sparvektor1"), optionally followed by "=reason". UsageError for an item that names no recording or
// leaves a group with fewer than two recordings.
void exclude_recordings(Manifest& manifest, const std::vector<std::string>& items);

// A lowercase ASCII slug of the name, for folder names ("Reaction-wheel cube: ..." -> "reaction-wheel-cube-...").
[[nodiscard]] std::string slug(std::string_view name);

}  // namespace imutk::stats
