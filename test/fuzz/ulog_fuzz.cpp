// PX4 ULog files (io::read_ulog: message sizes, formats, subscriptions, sensor_combined/sensor_gyro data).
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".ulg");
  imutk::fuzz::refuse_or_accept([&] { (void)imutk::io::read_ulog(path); });
  return 0;
}
