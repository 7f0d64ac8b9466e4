#pragma once
// The placement-study manifest: a JSON file naming groups (placement x motor state) of recordings.
//   {"name": "...", "source": "...", "signal": {"name": "angle", "units": "deg"},
//    "groups": [{"position": "A", "motor": "enabled", "label": "...",
//                "recordings": [{"file": "x.mat", "variable": "v", "layout": "rows:time,value"},
//                               {"file": "a2.csv", "time_column": "t", "value_column": "angle"}],
//                "published": {"std": 0.92, "mean": 44.19}}]}
// Parsing is strict: unknown or duplicate keys, wrong types and groups with fewer than two recordings are
// InputErrors whose message starts with the entry's path, e.g. "groups[2].recordings[4].variable: ...".
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
  // True when the recording names the studied signal (a "value" row or a value_column).
  [[nodiscard]] bool has_value() const;
};

struct GroupEntry {
  std::string where;   // "groups[2]"
  std::string position;
  std::string motor;   // "enabled" or "disabled"
  std::string label;
  std::vector<RecordingEntry> recordings;
  std::optional<Published> published;
};

struct Manifest {
  std::filesystem::path path;  // the manifest file (empty when parsed from memory)
  std::string name;
  std::string source;
  std::string signal_name = "value";
  std::string signal_units;
  std::vector<GroupEntry> groups;
};

// Parses and validates the JSON; `path` names the manifest in errors and is the base for relative file paths.
// Does not touch the recordings' files.
Manifest parse_manifest(std::string_view json_text, const std::filesystem::path& path);

// Reads the file, parses it and checks that every recording's file exists (InputError naming ".file" if not).
Manifest read_manifest(const std::filesystem::path& path);

// A lowercase ASCII slug of the name, for folder names ("Reaction-wheel cube: ..." -> "reaction-wheel-cube-...").
[[nodiscard]] std::string slug(std::string_view name);

}  // namespace imutk::stats
