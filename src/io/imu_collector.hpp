#pragma once
// What every reader of recorded messages shares: which topic is wanted, the samples of the IMU topics as they are
// decoded (only the channels asked for), and the finishing step that picks the time base and ends in finish_log.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/io/log.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io::detail {

// The channels of an IMU sample, in this order: gyro [rad/s], then accelerometer [m/s^2].
inline constexpr std::array<const char*, 6> imu_channel_names{"gyro_x",  "gyro_y",  "gyro_z",
                                                              "accel_x", "accel_y", "accel_z"};
inline constexpr std::array<const char*, 6> imu_channel_units{"rad/s", "rad/s", "rad/s", "m/s^2", "m/s^2", "m/s^2"};

// Which of the six channels a message type carries (sensor_msgs/Imu all; ULog sensor_gyro only the first three).
enum class ImuChannels { all, gyro, accel };

// The samples of one topic, stored as they will be returned: seconds from the first message and one column per
// channel asked for, so that finishing converts and copies nothing.
class ImuSeries {
 public:
  ImuSeries(const ReadOptions& options, ImuChannels carried);
  // One message: header (sample) time and receive (log) time in ns, and the six values (absent ones ignored).
  void add(std::int64_t header_ns, std::int64_t receive_ns, const std::array<double, 6>& values) {
    if (time_.size() == capacity_) grow();
    if (time_.empty()) {
      first_header_ns_ = header_ns;
      first_receive_ns_ = receive_ns;
    }
    time_.push_back(use_receive_ ? seconds_between(receive_ns, first_receive_ns_)
                                 : seconds_between(header_ns, first_header_ns_));
    // The receive time is kept only while every header stamp so far is zero, the case where it is used instead.
    if (receive_fallback_) {
      if (header_ns == 0)
        fallback_time_.push_back(seconds_between(receive_ns, first_receive_ns_));
      else
        drop_fallback();
    }
    for (std::size_t k = 0; k < kept_.size(); ++k) values_[k].push_back(values[kept_[k]]);
  }
  [[nodiscard]] std::size_t size() const noexcept { return time_.size(); }
  // Room for this many messages (a count from the file's index, or an estimate), so that long logs are neither
  // copied as their columns grow nor faulted in page by page.
  void reserve(std::size_t messages);

 private:
  friend class ImuCollector;
  ImuChannels carried_;
  bool use_receive_;
  bool receive_fallback_;
  std::vector<std::size_t> kept_;          // indices into the six channels, in the order asked for
  std::string missing_column;              // a column asked for that this message type does not carry
  std::int64_t first_header_ns_ = 0, first_receive_ns_ = 0;
  std::size_t capacity_ = 0;               // every column has room for this many values
  std::vector<double> time_, fallback_time_;
  std::vector<std::vector<double>> values_;

  // The difference is taken in integers (wrapping, never undefined) so that no precision is lost to the large
  // epoch values of ROS stamps.
  static double seconds_between(std::int64_t ns, std::int64_t origin_ns) noexcept {
    return static_cast<double>(
               static_cast<std::int64_t>(static_cast<std::uint64_t>(ns) - static_cast<std::uint64_t>(origin_ns))) *
           1e-9;
  }
  void grow();
  void drop_fallback();
};

class ImuCollector {
 public:
  // `flag` is the option that selects a topic ("--topic" or "--message"), for error messages.
  ImuCollector(const ReadOptions& options, std::string source, std::string format, std::string flag);

  // A topic present in the file (repeated calls for the same name are fine). Returns where to put its samples,
  // or nullptr when they are not wanted (not an IMU type, or another topic was asked for). `messages`: how many
  // the file's index says it holds (in this file, when a split bag is read file by file; 0: unknown, and a new
  // topic is then sized by the expectation below).
  ImuSeries* topic(const std::string& name, const std::string& type, bool is_imu, ImuChannels carried,
                   std::size_t messages = 0);

  // What the reader expects the first IMU topic to hold when its index does not say (e.g. from the file size).
  void expect_messages(std::size_t messages) noexcept { expected_ = messages; }

  // A file without message counts, after its first `fraction` (0..1] has been read: the columns of the topics
  // read so far are reserved for the whole file at the rate their messages came in.
  void project(double fraction);

  // `error` (a file found bad part-way) again, naming the topic being read when the message does not: the one
  // asked for, or the only IMU topic met so far, with how many of its messages came before the problem.
  [[noreturn]] void fail_reading(const InputError& error) const;

  // Picks the topic (throwing UsageError/InputError as documented in reader.hpp) and builds the log.
  [[nodiscard]] ImuLog finish();

 private:
  struct Topic {
    std::string type;
    bool is_imu = false;
    std::unique_ptr<ImuSeries> series;
  };
  const ReadOptions& options_;
  std::string wanted_;
  std::string source_, format_, flag_;
  std::map<std::string, Topic> topics_;
  std::size_t expected_ = 0;

  [[nodiscard]] std::string imu_topic_list() const;
};

}  // namespace imutk::io::detail
