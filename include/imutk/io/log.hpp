#pragma once
// The validated, decoded content of one log file: channels of samples at a uniform rate, with units and timing.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "imutk/core/unit.hpp"

namespace imutk::io {

struct Channel {
  std::string name;             // column or variable name, without any bracketed unit
  Unit units;                   // e.g. "deg/s", "m/s^2", "counts"; empty when unknown
  std::vector<double> samples;  // physical values (scale already applied)
};

// One gap in the time column: a step longer than gap_threshold_steps median steps (io/timing.hpp).
struct Gap {
  std::size_t sample = 0;          // the first sample after the gap (0-based, in the log as read)
  double at_s = 0.0;               // time of the last sample before it, from the first sample
  double length_s = 0.0;           // time without samples: step - median step
  std::size_t missing_samples = 0; // round(step / median) - 1 (saturated at 1e18)
};

// What the time column (if any) says about sampling, over the whole log as read (before any segment was cut).
// Steps are in seconds.
struct TimingReport {
  bool has_time = false;
  double median_step_s = 0.0;
  double min_step_s = 0.0;
  double max_step_s = 0.0;
  double jitter_rms_s = 0.0;       // RMS deviation from the median of the regular steps (gaps and
                                   // non-increasing steps excluded, they are counted below)
  std::size_t gaps = 0;            // steps longer than 1.5 median steps
  std::size_t longest_gap_samples = 0;  // missing samples in the longest gap: round(step / median) - 1
  double longest_gap_s = 0.0;      // time without samples in the longest gap: step - median
  std::vector<Gap> gap_list;       // every gap, in time order (gaps of them)
  double total_gap_s = 0.0;        // sum of the gaps' length_s
  std::size_t non_increasing = 0;  // duplicate or backwards timestamps
  // When gaps were accepted, the analysed segment [first_sample, first_sample + samples) of the original.
  std::size_t segment_first_sample = 0;
  std::size_t segment_samples = 0;
};

// Where the samples of a recorded-message log (ROS bag, MCAP, ULog) came from; empty for text and MAT files.
struct RecordingSource {
  std::string format;        // "ros1-bag", "ros2-sqlite3", "mcap", "ulog"
  std::string topic;         // ROS topic, or ULog "message:instance"
  std::string message_type;  // e.g. sensor_msgs/msg/Imu, sensor_combined
  std::size_t messages = 0;  // messages read from the topic
  std::string time_source;   // "header" or "receive"
  std::string note;          // e.g. why the receive time was used although header was asked for
};

struct ImuLog {
  std::string source;            // path as given, or "-" for standard input
  double rate_hz = 0.0;          // from --rate or 1 / median time step
  std::vector<double> time_s;    // seconds from the first sample; empty when the log has no time column
  std::vector<Channel> channels;
  TimingReport timing;
  // The log's own time stamps of the first and last sample analysed, in seconds (absolute where the log counts from
  // an epoch: ROS stamps, ULog boot time, a CSV's numbers); has_times false without a time column.
  bool has_times = false;
  double first_time_s = 0.0, last_time_s = 0.0;
  // Gaps kept in the samples (ReadOptions::keep_gaps): the sample indices k where a gap lies between samples k-1
  // and k, ascending. Empty: the samples are one continuous run. allan::compute_all skips the differences across them.
  std::vector<std::size_t> breaks;
  std::vector<std::string> skipped_columns;  // text columns left out by default (non-numeric in the first row)
  std::optional<RecordingSource> recording;  // set by the readers of recorded messages

  [[nodiscard]] std::size_t samples() const noexcept { return channels.empty() ? 0 : channels.front().samples.size(); }
  // last - first time stamp where there are time stamps (gaps included), else samples / rate.
  [[nodiscard]] double duration_s() const noexcept {
    if (has_times) return last_time_s - first_time_s;
    return rate_hz > 0 ? static_cast<double>(samples()) / rate_hz : 0.0;
  }
  // The channel with this name, or nullptr.
  [[nodiscard]] const Channel* find(const std::string& name) const noexcept {
    for (const auto& channel : channels)
      if (channel.name == name) return &channel;
    return nullptr;
  }
};

}  // namespace imutk::io
