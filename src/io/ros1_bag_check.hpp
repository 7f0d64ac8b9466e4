#pragma once
// The record structure of a ROS 1 bag (format 2.0, http://wiki.ros.org/Bags/Format/2.0), checked before Debian's
// rosbag_storage opens it. rosbag allocates whatever a length in the file claims (a corrupt header_len made it ask
// for 2.3 GB), parses header fields without comparing their lengths with the header's, hands lz4 blocks larger
// than its buffer to roslz4, and reads message records at the offsets the index gives without bounds checks. So
// every length, count and offset rosbag will use is checked here against the bytes that hold it.
// Streaming: record headers are read and data skipped, except chunks, which are decompressed piece by piece (none
// of it kept) to learn where their message records start, the offsets the index must point at.
#include <filesystem>
#include <string>

namespace imutk::io::detail {

// Throws InputError naming `source` and the byte offset of the first inconsistency.
void check_ros1_bag(const std::filesystem::path& path, const std::string& source);

}  // namespace imutk::io::detail
