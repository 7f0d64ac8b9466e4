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

#include "imutk/io/log.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io::detail {

// The channels of an IMU sample, in this order: gyro [rad/s], then accelerometer [m/s^2].
inline constexpr std::array<const char*, 6> imu_channel_names{"gyro_x",  "gyro_y",  "gyro_z",
                                                              "accel_x", "accel_y", "accel_z"};
inline constexpr std::array<const char*, 6> imu_channel_units{"rad/s", "rad/s", "rad/s", "m/s^2", "m/s^2", "m/s^2"};

// Which of the six channels a message type carries (sensor_msgs/Imu all; ULog sensor_gyro only the first three).
enum class ImuChannels { all, gyro, accel };

class ImuSeries {
 public:
  ImuSeries(const ReadOptions& options, ImuChannels carried);
  // One message: header (sample) time and receive (log) time in ns, and the six values (absent ones ignored).
  void add(std::int64_t header_ns, std::int64_t receive_ns, const std::array<double, 6>& values);
  [[nodiscard]] std::size_t size() const noexcept { return header_ns_.size(); }
  // Room for about this many messages, so that long logs are not copied as their vectors grow.
  void reserve(std::size_t messages);

 private:
  friend class ImuCollector;
  ImuChannels carried_;
  std::vector<int> kept_;                  // indices into the six channels, in the order asked for
  std::string missing_column;              // a column asked for that this message type does not carry
  std::vector<std::int64_t> header_ns_, receive_ns_;
  std::vector<std::vector<double>> values_;
};

class ImuCollector {
 public:
  // `flag` is the option that selects a topic ("--topic" or "--message"), for error messages.
  ImuCollector(const ReadOptions& options, std::string source, std::string format, std::string flag);

  // A topic present in the file (repeated calls for the same name are fine). Returns where to put its samples,
  // or nullptr when they are not wanted (not an IMU type, or another topic was asked for).
  ImuSeries* topic(const std::string& name, const std::string& type, bool is_imu, ImuChannels carried);

  // What the reader expects the first IMU topic to hold (e.g. from the file size); reserved when it is created.
  void expect_messages(std::size_t messages) noexcept { expected_ = messages; }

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
