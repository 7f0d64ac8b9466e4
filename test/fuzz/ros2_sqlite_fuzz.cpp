// ROS 2 sqlite3 bags (io::read_ros2_sqlite: sqlite3 on a damaged database, topics, CDR sensor_msgs/msg/Imu).
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".db3");
  imutk::fuzz::refuse_or_accept([&] { (void)imutk::io::read_ros2_sqlite(path); });
  return 0;
}
