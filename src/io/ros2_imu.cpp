#include "ros2_imu.hpp"

#include <algorithm>
#include <cstring>

namespace imutk::io::detail {
namespace {

constexpr std::size_t encapsulation_size = 4;

// CDR aligns each primitive to its own size, counted from the start of the serialised data.
void align(ByteCursor& cursor, std::size_t size) {
  const std::size_t misaligned = (cursor.offset() - encapsulation_size) % size;
  if (misaligned != 0) cursor.skip(size - misaligned, "alignment padding");
}

// A primitive at `at` in the message's byte order (the project builds for little-endian hosts).
template <typename T>
T load(const char* at, bool big_endian) noexcept {
  T value;
  std::memcpy(&value, at, sizeof(T));
  if (big_endian) {
    auto* bytes = reinterpret_cast<unsigned char*>(&value);
    std::reverse(bytes, bytes + sizeof(T));
  }
  return value;
}

template <typename T>
T read(ByteCursor& cursor, bool big_endian, const char* what) {
  align(cursor, sizeof(T));
  return load<T>(cursor.take(sizeof(T), what).data(), big_endian);
}

// The 37 float64 after the header: orientation (4), its covariance (9), angular velocity (3), its covariance (9),
// acceleration (3), its covariance (9); only the two vectors are kept.
void load_vectors(const char* fields, bool big_endian, std::array<double, 6>& values) noexcept {
  for (std::size_t k = 0; k < 3; ++k) {
    values[k] = load<double>(fields + (13 + k) * sizeof(double), big_endian);
    values[3 + k] = load<double>(fields + (25 + k) * sizeof(double), big_endian);
  }
}

}  // namespace

bool try_decode_ros2_imu(std::string_view bytes, ImuMessage& out) noexcept {
  // The layout decode_ros2_imu walks: header, sec and nanosec at 4 and 8, the frame_id length at 12, its bytes,
  // padding to 8 (counted from byte 4), then the 37 float64 fields.
  constexpr std::size_t fixed = encapsulation_size + 12;
  if (bytes.size() < fixed || bytes[0] != 0 || (bytes[1] != 0 && bytes[1] != 1)) return false;
  const bool big_endian = bytes[1] == 0;
  const char* data = bytes.data();
  const auto frame_id_length = load<std::uint32_t>(data + 12, big_endian);
  if (frame_id_length > bytes.size() - fixed) return false;
  const std::size_t after_frame_id = fixed + frame_id_length;
  const std::size_t fields = after_frame_id + (8 - (after_frame_id - encapsulation_size) % 8) % 8;
  if (fields > bytes.size() || bytes.size() - fields < 37 * sizeof(double)) return false;
  out.stamp_ns = static_cast<std::int64_t>(load<std::int32_t>(data + 4, big_endian)) * 1'000'000'000 +
                 load<std::uint32_t>(data + 8, big_endian);
  load_vectors(data + fields, big_endian, out.values);
  return true;
}

ImuMessage decode_ros2_imu(ByteCursor& cursor) {
  const std::string_view header = cursor.take(encapsulation_size, "CDR encapsulation header");
  // Representation identifier: 0x0000 CDR big-endian, 0x0001 CDR little-endian; parameter lists are not used
  // by ROS 2 for plain messages.
  if (header[0] != 0 || (header[1] != 0 && header[1] != 1))
    cursor.fail("not plain CDR (encapsulation " + std::to_string(static_cast<unsigned char>(header[0])) + "," +
                std::to_string(static_cast<unsigned char>(header[1])) + ")");
  const bool big_endian = header[1] == 0;
  ImuMessage message;
  const auto sec = read<std::int32_t>(cursor, big_endian, "header.stamp.sec");
  const auto nanosec = read<std::uint32_t>(cursor, big_endian, "header.stamp.nanosec");
  message.stamp_ns = static_cast<std::int64_t>(sec) * 1'000'000'000 + nanosec;
  const auto frame_id_length = read<std::uint32_t>(cursor, big_endian, "header.frame_id length");
  cursor.skip(frame_id_length, "header.frame_id");
  align(cursor, 8);  // the 37 float64 follow in a row after one alignment
  const char* fields = cursor.take(37 * sizeof(double), "Imu fields").data();
  load_vectors(fields, big_endian, message.values);
  return message;
}

}  // namespace imutk::io::detail
