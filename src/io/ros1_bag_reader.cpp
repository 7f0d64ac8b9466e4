// ROS 1 bags (format 2.0; uncompressed, bz2 and lz4 chunks) through Debian's rosbag_storage and the generated
// sensor_msgs/Imu type. Built as C++17: the generated message headers use std::allocator<void>::rebind, which
// C++20 removed.
#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>

#include <map>
#include <string>
#include <vector>

#include "imu_collector.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io {
namespace {

constexpr const char* ros1_imu_type = "sensor_msgs/Imu";

std::int64_t nanoseconds(const ros::Time& time) { return static_cast<std::int64_t>(time.toNSec()); }

}  // namespace

ImuLog read_ros1_bag(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string source = path.string();
  detail::ImuCollector collector(options, source, "ros1-bag", "--topic");
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // the library reports through exceptions
  std::uint64_t read = 0;
  std::string topic;
  try {
    rosbag::Bag bag(source, rosbag::bagmode::Read);
    std::map<std::string, detail::ImuSeries*> wanted;
    const std::string imu_md5 = ros::message_traits::MD5Sum<sensor_msgs::Imu>::value();
    {
      rosbag::View everything(bag);
      collector.expect_messages(everything.size());  // the first IMU topic holds at most all of them
      for (const rosbag::ConnectionInfo* connection : everything.getConnections()) {
        const bool imu = connection->datatype == ros1_imu_type && connection->md5sum == imu_md5;
        const std::string type = connection->datatype == ros1_imu_type && !imu
                                     ? connection->datatype + " (another definition, md5 " + connection->md5sum + ")"
                                     : connection->datatype;
        if (auto* series = collector.topic(connection->topic, type, imu, detail::ImuChannels::all))
          wanted[connection->topic] = series;
      }
    }
    std::vector<std::string> topics;
    for (const auto& entry : wanted) topics.push_back(entry.first);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    const double total = static_cast<double>(std::max<std::uint32_t>(view.size(), 1));
    detail::ImuSeries* series = nullptr;
    for (const rosbag::MessageInstance& instance : view) {
      if (series == nullptr || instance.getTopic() != topic) {  // copied and looked up only when it changes
        topic = instance.getTopic();
        series = wanted[topic];
      }
      const auto message = instance.instantiate<sensor_msgs::Imu>();
      if (!message) continue;
      ++read;
      const std::array<double, 6> values{message->angular_velocity.x,    message->angular_velocity.y,
                                         message->angular_velocity.z,    message->linear_acceleration.x,
                                         message->linear_acceleration.y, message->linear_acceleration.z};
      series->add(nanoseconds(message->header.stamp), nanoseconds(instance.getTime()), values);
      if (options.progress && (read & 0xffff) == 0) options.progress(static_cast<double>(read) / total, "reading bag");
    }
  } catch (const imutk::Error&) {
    throw;
  } catch (const std::exception& error) {  // read_log checked the file opens: a failed read is a short file
    collector.fail_reading(InputError(source, 0, 0,
                                      (topic.empty() ? std::string("not a readable ROS 1 bag")
                                                     : "topic " + topic + ", message " + std::to_string(read + 1)) +
                                          ": " + error.what()));
  }
  return collector.finish();
}

}  // namespace imutk::io
