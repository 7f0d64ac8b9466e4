#pragma once
// A log's reading options as a JSON object states them (a placement manifest's recording), read and written here
// beside the readers, so that which keys a format takes is known in io alone:
//   "rate_hz": 100                        any log: the rate, for logs without a time row or column
//   MAT:   "variable": "v"                the matrix to read (may be omitted when the file holds one)
//          "layout": "rows:time,value"    its rows ("rows:") or columns ("cols:") and their names; default: the
//                                         shorter side holds "time" and "value"
//   other: "time_column": "t"             text: the time column (default: found by name)
//          "topic", "message"             ROS bags and MCAP: the IMU topic; ULog: the message ("name[:instance]")
// The format is the one read_log picks for the file (probe_format: its first bytes, else its extension), so a MAT
// file named .csv takes the MAT keys; a key of the other kind is refused naming the format the file is read as.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "imutk/core/json_input.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io {

// The keys read_options_from_json reads, for a caller that refuses every other key of the object.
inline constexpr std::array<std::string_view, 6> read_option_keys = {"rate_hz",     "variable", "layout",
                                                                     "time_column", "topic",    "message"};

// The options the object's keys give for reading `log`; InputError naming the key for a wrong value or a key the
// format does not take. The keys are read, not required: other keys of the object are the caller's.
[[nodiscard]] ReadOptions read_options_from_json(const json_input::Node& object, const std::filesystem::path& log);

// The keys that give `options` back (those read_options_from_json reads; a default is left out), added to `object`
// in the order of read_option_keys.
void read_options_to_json(const ReadOptions& options, nlohmann::ordered_json& object);

// Whether the options name a matrix's channels themselves (a MAT layout) instead of taking the file's column names.
[[nodiscard]] bool names_channels(const ReadOptions& options);

// The layout as its key spells it ("rows:time,value"; "detect:time,value" for the default).
[[nodiscard]] std::string layout_text(const ReadOptions& options);

// Checks the options against the log before anything is decoded (a MAT file: its variable and that variable's
// shape), so that a mismatch can name the key at fault: {key, problem}, key "file", "variable" or "layout".
struct ReadOptionsMismatch {
  std::string key;
  std::string problem;
};
[[nodiscard]] std::optional<ReadOptionsMismatch> check_read_options(const ReadOptions& options,
                                                                    const std::filesystem::path& log);

}  // namespace imutk::io
