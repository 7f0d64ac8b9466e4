#pragma once
// The log formats read_log knows, as one table: each format's name, the magic bytes its files begin with, its file
// extensions and its description. read_log's probe, the commands' help texts and the Python package's suffix list
// (imutk.log_suffixes, which picks a folder's logs by name) all come from it, so a new format is a row here, its
// reader with its LogFormat value (reader.hpp) and its case in read_log's switch (reader.cpp), its fuzz target and its
// README row.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/io/reader.hpp"  // LogFormat (reader.hpp stays C++17 for the ROS 1 reader)

namespace imutk::io {

struct LogFormatInfo {
  LogFormat format;
  std::string_view name;                         // "mcap": what errors, help and the Python package call it
  std::span<const std::string_view> magics;      // a file beginning with any of these is of this format
  std::span<const std::string_view> extensions;  // lower case with the dot; the fallback when no magic matches
  std::string_view description;                  // "ROS 2 bag (MCAP)", for help texts
};

// In the order the help texts list them; text, the format of last resort, is first.
[[nodiscard]] std::span<const LogFormatInfo> log_formats();
[[nodiscard]] const LogFormatInfo& log_format_info(LogFormat format);

// The bytes the probe reads: the longest magic.
inline constexpr std::size_t log_probe_bytes = 16;
// The format whose magic `head` begins with (the way GDAL drivers and FFmpeg demuxers probe), else the one whose
// extension `path` has (case-insensitive), else text.
[[nodiscard]] LogFormat log_format_of(std::string_view head, const std::filesystem::path& path);

// Every extension of the table in its order: the names a folder's logs end in.
[[nodiscard]] std::vector<std::string> log_suffixes();
// "delimited text .csv/.txt/.dat/.tsv, ..., PX4 ULog .ulg": the formats for a command's help.
[[nodiscard]] std::string log_formats_help();

}  // namespace imutk::io
