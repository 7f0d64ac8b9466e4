#include "imutk/io/log_formats.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace imutk::io {
namespace {

using namespace std::string_view_literals;

// The magics as the formats' specifications give them; `sv` literals keep SQLite's terminating NUL.
constexpr std::array<std::string_view, 0> kNoMagic{};
constexpr std::array kCompressedMagic{"\x1f\x8b"sv, "\x28\xb5\x2f\xfd"sv};  // gzip, zstd frame
constexpr std::array kMatMagic{"MATLAB"sv};  // v5 and v7.3 headers begin with their text description; v4 has none
constexpr std::array kRos1Magic{"#ROSBAG V2.0"sv};
constexpr std::array kSqliteMagic{"SQLite format 3\0"sv};
constexpr std::array kMcapMagic{"\x89MCAP0\r\n"sv};
constexpr std::array kUlogMagic{"ULog\x01\x12\x35"sv};

constexpr std::array kTextExtensions{".csv"sv, ".txt"sv, ".dat"sv, ".tsv"sv};
constexpr std::array kCompressedExtensions{".gz"sv, ".zst"sv};
constexpr std::array kMatExtensions{".mat"sv};
constexpr std::array kRos1Extensions{".bag"sv};
constexpr std::array kSqliteExtensions{".db3"sv};
constexpr std::array kMcapExtensions{".mcap"sv};
constexpr std::array kUlogExtensions{".ulg"sv};

constexpr std::array<LogFormatInfo, 7> kFormats{{
    {LogFormat::text, "text", kNoMagic, kTextExtensions, "delimited text"},
    {LogFormat::compressed_text, "compressed_text", kCompressedMagic, kCompressedExtensions,
     "gzip or zstd compressed text"},
    {LogFormat::mat, "mat", kMatMagic, kMatExtensions, "MATLAB"},
    {LogFormat::ros1_bag, "ros1_bag", kRos1Magic, kRos1Extensions, "ROS 1 bag"},
    {LogFormat::ros2_sqlite, "ros2_sqlite", kSqliteMagic, kSqliteExtensions, "ROS 2 bag (or its folder)"},
    {LogFormat::mcap, "mcap", kMcapMagic, kMcapExtensions, "ROS 2 MCAP"},
    {LogFormat::ulog, "ulog", kUlogMagic, kUlogExtensions, "PX4 ULog"},
}};

constexpr bool magics_fit() {
  return std::all_of(kFormats.begin(), kFormats.end(), [](const LogFormatInfo& f) {
    return std::all_of(f.magics.begin(), f.magics.end(),
                       [](std::string_view m) { return !m.empty() && m.size() <= log_probe_bytes; });
  });
}
static_assert(magics_fit(), "a magic longer than log_probe_bytes would never match");

std::string lower_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

std::span<const LogFormatInfo> log_formats() { return kFormats; }

const LogFormatInfo& log_format_info(LogFormat format) {
  // Every enumerator has a row (log_formats_test), so the search always ends on one.
  return *std::find_if(kFormats.begin(), kFormats.end(), [&](const LogFormatInfo& f) { return f.format == format; });
}

LogFormat log_format_of(std::string_view head, const std::filesystem::path& path) {
  for (const LogFormatInfo& f : kFormats)
    for (std::string_view magic : f.magics)
      if (head.substr(0, magic.size()) == magic) return f.format;
  const std::string extension = lower_extension(path);
  for (const LogFormatInfo& f : kFormats)
    if (std::find(f.extensions.begin(), f.extensions.end(), extension) != f.extensions.end()) return f.format;
  return LogFormat::text;
}

std::vector<std::string> log_suffixes() {
  std::vector<std::string> out;
  for (const LogFormatInfo& f : kFormats) out.insert(out.end(), f.extensions.begin(), f.extensions.end());
  return out;
}

std::string log_formats_help() {
  std::string out;
  for (const LogFormatInfo& f : kFormats) {
    out += out.empty() ? "" : ", ";
    out += f.description;
    for (std::size_t i = 0; i < f.extensions.size(); ++i) (out += i == 0 ? " " : "/") += f.extensions[i];
  }
  return out;
}

}  // namespace imutk::io
