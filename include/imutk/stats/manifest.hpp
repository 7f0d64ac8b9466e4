#pragma once
// The placement-study manifest: a JSON file naming groups of recordings. A group is one placement (a name, an
// optional position [x, y, z] in metres in the body frame, an optional description) measured under one set of
// conditions: free factors the user names ("motor": "on", "mount": "foam", "temperature": 40), none required.
//   {"schema_version": 1, "name": "...", "source": "...", "signal": {"name": "angle", "units": "deg"},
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
// A recording's reading keys (rate_hz; MAT variable and layout; time_column, topic, message) are io's
// (io/read_options_json.hpp), which also decides, as read_log does, which format the file is read as.
// Parsing is on the one JSON layer (core/json_input) and strict: unknown or duplicate keys at every level, wrong types,
// groups with fewer than two analysed recordings, a position that is not three numbers, groups naming different
// factors, and a "paired" factor with fewer than two levels at any placement are InputErrors whose message names the
// entry's path, e.g.
// "'groups[2].recordings[4].variable' ...". A manifest without schema_version is version 1, the current key set.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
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
  io::ReadOptions read;              // how to read it (io::read_options_from_json), the manifest's path rule included
  std::string value_column;          // the studied signal, in a log that names its columns (else the layout's "value")
  // Optional IMU channels, so one manifest can also drive the Allan and Kalman analyses.
  std::vector<std::string> gyro;
  std::vector<std::string> accel;
  std::string excluded;              // why the recording is left out ("exclude" or --exclude); empty: analysed
  // True when the recording names the studied signal (a "value" row or column of the layout, or a value_column).
  [[nodiscard]] bool has_value() const;
  // The channel holding the studied signal: "value" where the layout names the channels, else value_column.
  [[nodiscard]] std::string value_channel() const;
  // What identifies the signal inside the file: the matrix variable where the layout names channels, else the
  // value column ("sparvektor1", "angle").
  [[nodiscard]] std::string variable_or_column() const;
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
  bool paired_stated = false;        // "paired" was given (and is written back)
  std::string migration;             // non-empty when legacy keys were read: what they were read as
};

// The version this toolkit writes; a file without schema_version is version 1.
inline constexpr int manifest_schema_version = 1;

// Parses and validates the JSON; `path` names the manifest in errors and is the base for relative file paths.
// A recording's file must lie inside that folder (`..` and symbolic links resolved) unless `allow_outside_paths`:
// InputError naming ".file" if not, before anything of it is read; then io's format probe reads its first bytes
// (a file that does not exist is told by its extension).
Manifest parse_manifest(std::string_view json_text, const std::filesystem::path& path,
                        bool allow_outside_paths = false);

// The manifest as the newest schema writes it (legacy keys as their new names; a published figure at its value,
// so a figure printed with trailing zeros reads back with the decimals its shortest form has). parse_manifest of
// its dump gives the same manifest.
[[nodiscard]] nlohmann::ordered_json to_json(const Manifest& manifest);

// Reads the file, parses it and checks that every recording's file exists; InputError naming ".file" if not. The
// path rule is also set in each recording's read options (a bag folder's metadata.yaml may name other files).
Manifest read_manifest(const std::filesystem::path& path, bool allow_outside_paths = false);

// Leaves recordings out: each item is an entry ("groups[1].recordings[0]") or a source ("a2.csv",
// "dadots.mat:sparvektor1"), optionally followed by "=reason". UsageError for an item that names no recording or
// leaves a group with fewer than two recordings.
void exclude_recordings(Manifest& manifest, const std::vector<std::string>& items);

// A lowercase ASCII slug of the name, for folder names ("Reaction-wheel cube: ..." -> "reaction-wheel-cube-...").
[[nodiscard]] std::string slug(std::string_view name);

}  // namespace imutk::stats
