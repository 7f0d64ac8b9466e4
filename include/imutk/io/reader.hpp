#pragma once
// Readers for delimited text (plain, gzip or zstd), MATLAB files, ROS 1 bags, ROS 2 bags (sqlite3, MCAP) and PX4
// ULog files, returning a validated ImuLog.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/io/log.hpp"

namespace imutk::io {

enum class TimeUnit { s, ms, us, ns };

// Recorded messages (ROS, ULog): the time each sample was taken (the message header stamp, ULog timestamp_sample)
// or the time the logger received it (bag record time, MCAP log_time, ULog timestamp).
enum class TimeSource { header, receive };

// How a MAT matrix holds its channels: one per row, one per column, or detected (the longer side is samples).
enum class MatLayout { detect, rows, cols };

struct ReadOptions {
  std::vector<std::string> columns;        // channels to keep, in this order; empty: every numeric column but time
  std::string variable;                    // .mat: the variable to read (may be omitted when the file holds one)
  std::vector<std::string> channel_names;  // .mat: names for the matrix's rows/columns (default c1, c2, ...)
  MatLayout mat_layout = MatLayout::detect;
  std::string time_column;                 // empty: found by name (t, time, timestamp, #timestamp, ...); "none": no time
                                           // .mat: a name in channel_names, or another variable of the same length
  std::optional<TimeUnit> time_unit;       // default: the header's bracketed unit, else seconds
  std::optional<double> rate_hz;           // the rate; with a time column it must agree with 1 / median step
                                           // within 1 % (else InputError) and is then used as stated
  std::optional<double> scale;             // multiplies every channel (raw counts to units)
  std::map<std::string, double> channel_scale;  // per-channel scale, overrides `scale`
  std::string units;                       // unit string given to every channel (else from the header, else empty)
  std::map<std::string, std::string> channel_units;  // per-channel unit strings, override `units` and the header;
                                                     // a name that is not a channel read is a UsageError
  bool accept_gaps = false;                // gaps/backwards steps: false = InputError naming the line (but see
                                           // keep_gaps), true = keep the longest continuous segment, report the rest
  bool keep_gaps = false;                  // true: gaps do not fail, every sample is kept and ImuLog::breaks says
                                           // where the gaps are (for gap-aware analysis); backwards or duplicate
                                           // steps still do (accept_gaps takes precedence)
  std::size_t min_samples = 16;            // fewer valid samples is an InputError
  std::string topic;                       // ROS bags: the sensor_msgs/Imu topic (empty: the only one there is)
  std::string message;                     // ULog: "name[:instance]", e.g. sensor_combined, sensor_gyro:1
  TimeSource time_source = TimeSource::header;  // recorded messages; all-zero header stamps fall back to receive
  bool allow_outside_paths = false;        // ROS 2 bag folder: metadata.yaml may name files outside the folder
  bool keep_time = true;                   // false: ImuLog::time_s is freed once timing has been analysed
  ProgressCallback progress;
};

// Errors: InputError (file, line, column = 1-based field number) for malformed data, IoError when the file cannot
// be opened or read, UsageError for invalid options (non-positive rate or scale).
// Recorded messages: UsageError when no topic is given and the file has several IMU topics, or the topic given is
// absent (both list the IMU topics present); InputError when the topic has another message type or no messages.
// read_log picks the reader from the file's first bytes, then from its extension, by the table of log formats
// (log_formats.hpp: #ROSBAG V2.0, \x89MCAP0\r\n, SQLite, ULog, gzip, zstd, MAT; .bag .mcap .db3 .ulg .gz .zst
// .mat ...); a folder holding metadata.yaml is a ROS 2 bag; anything else, and "-" for stdin, is read as text.
ImuLog read_log(const std::filesystem::path& path, const ReadOptions& options = {});
// The reader read_log picks for `path` by the rule above (a file that cannot be opened: by its extension), so that
// format-specific options can be checked before reading.
enum class LogFormat { text, mat, ros1_bag, mcap, ros2_sqlite, ulog, compressed_text };  // log_formats.hpp
[[nodiscard]] LogFormat probe_format(const std::filesystem::path& path);
ImuLog read_ros1_bag(const std::filesystem::path& path, const ReadOptions& options = {});
ImuLog read_ros2_sqlite(const std::filesystem::path& path, const ReadOptions& options = {});  // .db3 or bag folder
ImuLog read_mcap(const std::filesystem::path& path, const ReadOptions& options = {});
ImuLog read_ulog(const std::filesystem::path& path, const ReadOptions& options = {});
ImuLog read_compressed_text(const std::filesystem::path& path, const ReadOptions& options = {});  // .gz, .zst
ImuLog read_text(const std::filesystem::path& path, const ReadOptions& options = {});
ImuLog read_mat(const std::filesystem::path& path, const ReadOptions& options = {});
// Parses text already in memory; `source` names it in errors.
ImuLog parse_text(std::string_view text, const std::string& source, const ReadOptions& options = {});

[[nodiscard]] TimeSource parse_time_source(const std::string& text);  // header or receive; throws UsageError

}  // namespace imutk::io
