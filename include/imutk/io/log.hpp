#pragma once
// The validated, decoded content of one log file: channels of samples at a uniform rate, with units and timing.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace imutk::io {

struct Channel {
  std::string name;             // column or variable name, without any bracketed unit
  std::string units;            // e.g. "deg/s", "m/s^2", "counts"; empty when unknown
  std::vector<double> samples;  // physical values (scale already applied)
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
  std::vector<std::string> skipped_columns;  // text columns left out by default (non-numeric in the first row)
  std::optional<RecordingSource> recording;  // set by the readers of recorded messages

  [[nodiscard]] std::size_t samples() const noexcept { return channels.empty() ? 0 : channels.front().samples.size(); }
  [[nodiscard]] double duration_s() const noexcept { return rate_hz > 0 ? static_cast<double>(samples()) / rate_hz : 0.0; }
  // The channel with this name, or nullptr.
  [[nodiscard]] const Channel* find(const std::string& name) const noexcept {
    for (const auto& channel : channels)
      if (channel.name == name) return &channel;
    return nullptr;
  }
};

}  // namespace imutk::io
