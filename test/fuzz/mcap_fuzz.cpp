// MCAP files (io::read_mcap: record and chunk lengths, zstd/lz4 chunks, CRC, channels, CDR sensor_msgs/msg/Imu).
#include "fuzz_support.hpp"
#include "imutk/io/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = imutk::fuzz::scratch_file(imutk::fuzz::text(data, size), ".mcap");
  imutk::fuzz::refuse_or_accept([&] { (void)imutk::io::read_mcap(path); });
  return 0;
}
