#pragma once
// qr-tune --replay as a library call: the firmware's filter over a log's gyro and accelerometer-angle columns, an
// optional constant search against a truth column, errors, consistency checks, and the series to save, with the
// JSON document and the table the command prints.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/io/log.hpp"
#include "imutk/kalman/replay.hpp"

namespace imutk::kalman {

struct LogReplayOptions {
  std::string gyro_column;                 // deg/s, or units gyro_to_dps knows
  std::vector<std::string> accel_columns;  // two: tilt = atan2(first, second); or
  std::string angle_column;                // an accelerometer-angle column [deg]
  std::string truth_column;                // optional true angle [deg]
  std::optional<double> q_angle, q_bias, r_measure;  // default: the library's
  bool search = false;                     // tune Q_angle / Q_bias against the truth
  double skip_s = 60.0;                    // transient left out of errors and checks
  std::string precision = "float";         // "float" (the firmware) or "double"
  ProgressCallback progress;
};

// Throws UsageError for an inconsistent choice of columns, an unknown precision, a non-positive constant or a
// negative skip (checked before any file is read).
void check(const LogReplayOptions& options);
// The columns the replay reads, for io::ReadOptions::columns.
[[nodiscard]] std::vector<std::string> replay_columns(const LogReplayOptions& options);

struct LogReplay {
  nlohmann::json document;   // constants, steady state, errors, consistency
  std::string table;         // the same as text
  ReplayResult run;
  io::ImuLog series;         // filtered, accel_only, gyro_only, bias (and truth) against time
  bool has_truth = false;
};

// `log` holds the replay_columns; `source` names it. Throws InputError for a missing column, UsageError for a log
// without rate or a skip longer than the log.
[[nodiscard]] LogReplay replay_log(const io::ImuLog& log, const std::string& source, const LogReplayOptions& options);

}  // namespace imutk::kalman
