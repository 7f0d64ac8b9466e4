// ROS 1 bags (io::read_ros1_bag: Debian's rosbag_storage on a damaged file; its exceptions must become InputError).
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".bag");
  imutk::fuzz::refuse_or_accept([&] { (void)imutk::io::read_ros1_bag(path); });
  return 0;
}
