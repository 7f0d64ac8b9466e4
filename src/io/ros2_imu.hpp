#pragma once
// sensor_msgs/msg/Imu as ROS 2 stores it: CDR (OMG DDS-XTypes, plain CDR v1) behind the 4-byte encapsulation
// header, alignment counted from the end of that header.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "byte_cursor.hpp"

namespace imutk::io::detail {

inline constexpr const char* ros2_imu_type = "sensor_msgs/msg/Imu";

struct ImuMessage {
  std::int64_t stamp_ns = 0;       // header.stamp
  std::array<double, 6> values{};  // angular_velocity xyz, linear_acceleration xyz
};

// Throws InputError through `cursor` when the bytes are short or the encapsulation is not CDR.
[[nodiscard]] ImuMessage decode_ros2_imu(ByteCursor& cursor);

// The same message without exceptions, for decoding ahead of time on a worker: true and `out` filled exactly
// when decode_ros2_imu would succeed on `bytes` with these values; false where it would throw (the caller then
// decodes through decode_ros2_imu for the error message).
[[nodiscard]] bool try_decode_ros2_imu(std::string_view bytes, ImuMessage& out) noexcept;

}  // namespace imutk::io::detail
