#pragma once
// qr-tune's options: every flag, declared on the CLI11 app, and the checks of their values made before any file is
// read. Kept apart from main.cpp, which holds the three modes.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "recording_options.hpp"
#include "imutk/kalman/log_replay.hpp"

namespace imutk::cli::qr_tune {

struct Options {
  RecordingFlags recording;  // --topic, --message, --time-source of the replayed log
  // noise mode
  std::string noise, gyro_channel;
  std::optional<double> angle_std;
  std::vector<std::string> accel_channels;
  // placements mode
  std::string placements, gyro_noise;
  // replay mode (q_bias also overrides the derived Q_bias in the other modes)
  std::string replay, csv, plot;
  imutk::kalman::LogReplayOptions replay_options;
  // shared
  std::optional<double> rate_hz;
  std::optional<double> accel_bandwidth_hz;  // default: from the data (see run_noise)
  std::optional<double> tilt_deg;  // default: the log's own tilt (run_noise)
  std::optional<double> bias_correlation_time_s;
  std::string header, format = "table", output;
  bool accept_poor_fit = false;  // constants from a poor noise fit (else exit 3)
  bool quiet = false;
};

// Declares every qr-tune flag (and --version, the recording flags) on `app`.
void add_options(CLI::App& app, Options& o);

// Throws UsageError for a flag value that is not finite or not positive where it must be.
void check_values(const Options& o);

}  // namespace imutk::cli::qr_tune
