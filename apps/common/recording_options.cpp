#include "recording_options.hpp"

#include <iostream>

namespace imutk::cli {

void add_recording_options(CLI::App& app, RecordingFlags& flags) {
  app.add_option("--topic", flags.topic,
                 "ROS bag / MCAP: the sensor_msgs/Imu topic (default: the only IMU topic in the file)");
  app.add_option("--message", flags.message,
                 "ULog: NAME[:instance], e.g. sensor_combined or sensor_gyro:1 (default: the only IMU message)");
  app.add_option("--time-source", flags.time_source,
                 "recorded messages: header (sample stamps; receive time if they are all zero) or receive")
      ->check(CLI::IsMember({"header", "receive"}))
      ->capture_default_str();
  app.add_flag("--allow-outside-paths", flags.allow_outside_paths,
               "ROS 2 bag folder: read files its metadata.yaml names outside the folder (refused by default)");
}

void apply_recording_options(const RecordingFlags& flags, io::ReadOptions& read) {
  read.topic = flags.topic;
  read.message = flags.message;
  read.time_source = io::parse_time_source(flags.time_source);
  read.allow_outside_paths = flags.allow_outside_paths;
}

void print_recording_note(const io::ImuLog& log, std::string_view command) {
  if (log.recording && !log.recording->note.empty()) std::cerr << command << ": note: " << log.recording->note << "\n";
}

}  // namespace imutk::cli
