#pragma once
// One MCAP file read into a collector: a single .mcap, or each file of a split rosbag2 MCAP bag in turn.
#include <filesystem>

#include "imu_collector.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io::detail {

// Throws InputError naming `path` and the record or byte offset for anything malformed.
void read_mcap_file(const std::filesystem::path& path, ImuCollector& collector, const ReadOptions& options);

}  // namespace imutk::io::detail
