// The CDR decoding of sensor_msgs/msg/Imu: the exception-free form that the MCAP reader runs ahead on its workers
// must accept exactly the bytes the checked form accepts, with the same values.
#include "ros2_imu.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {
namespace {

template <typename T>
void put(std::string& out, T value, bool big_endian) {
  std::array<char, sizeof(T)> bytes;
  std::memcpy(bytes.data(), &value, sizeof(T));
  if (big_endian) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

// A message as rclcpp serialises it: encapsulation, stamp, frame_id (length with its terminating zero), padding to
// 8 counted after the encapsulation, then the 37 float64 fields numbered 0..36.
std::string message(bool big_endian, std::size_t frame_id_chars) {
  std::string out{'\0', big_endian ? '\0' : '\1', '\0', '\0'};
  put(out, std::int32_t{1'700'000'123}, big_endian);
  put(out, std::uint32_t{987'654'321}, big_endian);
  put(out, static_cast<std::uint32_t>(frame_id_chars + 1), big_endian);
  out += std::string(frame_id_chars, 'f') + '\0';
  while ((out.size() - 4) % 8 != 0) out += '\0';
  for (int field = 0; field < 37; ++field) put(out, 0.25 * field - 3.0, big_endian);
  return out;
}

// Both forms on `bytes`: the same verdict, and the same stamp and values when accepted.
void expect_same(const std::string& bytes, const std::string& what) {
  const std::string file = "test.mcap";
  ByteCursor cursor(bytes, file, "message");
  ImuMessage checked;
  bool accepted = true;
  try {
    checked = decode_ros2_imu(cursor);
  } catch (const InputError&) {
    accepted = false;
  }
  ImuMessage ahead;
  ASSERT_EQ(try_decode_ros2_imu(bytes, ahead), accepted) << what;
  if (!accepted) return;
  EXPECT_EQ(ahead.stamp_ns, checked.stamp_ns) << what;
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(ahead.values[k], checked.values[k]) << what << " value " << k;
}

TEST(Ros2Imu, DecodingAheadReadsWhatTheCheckedDecoderReads) {
  for (const bool big_endian : {false, true})
    for (std::size_t chars = 0; chars < 12; ++chars) {
      const std::string bytes = message(big_endian, chars);
      ImuMessage ahead;
      ASSERT_TRUE(try_decode_ros2_imu(bytes, ahead));
      EXPECT_EQ(ahead.stamp_ns, 1'700'000'123'987'654'321);
      EXPECT_EQ(ahead.values[0], 0.25 * 13 - 3.0);  // angular_velocity.x is field 13
      EXPECT_EQ(ahead.values[5], 0.25 * 27 - 3.0);  // linear_acceleration.z is field 27
      expect_same(bytes, "whole message");
    }
}

TEST(Ros2Imu, DecodingAheadRefusesExactlyWhatTheCheckedDecoderRefuses) {
  for (const bool big_endian : {false, true})
    for (const std::size_t chars : {0u, 3u, 8u}) {
      const std::string bytes = message(big_endian, chars);
      for (std::size_t length = 0; length <= bytes.size(); ++length)
        expect_same(bytes.substr(0, length), "cut to " + std::to_string(length));
      // Every byte of the encapsulation, stamp and frame_id length set to values that matter (a frame_id length
      // reaching past the end, or changing the padding), and extra bytes after the fields.
      for (std::size_t at = 0; at < 16; ++at)
        for (const int value : {0, 1, 2, 7, 0x80, 0xff}) {
          std::string changed = bytes;
          changed[at] = static_cast<char>(value);
          expect_same(changed, "byte " + std::to_string(at) + " = " + std::to_string(value));
        }
      expect_same(bytes + std::string(5, 'x'), "trailing bytes");
    }
}

}  // namespace
}  // namespace imutk::io::detail
