#pragma once
// The allan-variance JSON without --fit: the log the curves came from and each channel's curve, one writer and one
// reader. With --fit the noise-fit file (noise/fit_file.hpp) is this file with a "noise" object beside each curve;
// it writes and reads the shared parts through the functions below. Layout (schema_version 1; a file without
// schema_version is version 1, core/json_input.hpp):
//   {"schema_version": 1,
//    "input": {"path", "samples", "rate_hz", "duration_s" (last - first time stamp, else samples / rate),
//              "first_time_s", "last_time_s" (the log's own stamps, null without time), "gaps", "total_gap_s",
//              "gap_list": [{"sample", "at_s", "length_s", "missing_samples"}] (the first 1000),
//              "gaps_analysed_across" (true: the curves skip the differences across the gaps), "has_time",
//              "median_step_s", "min_step_s", "max_step_s", "jitter_rms_s", "longest_gap_samples", "longest_gap_s",
//              "non_increasing", "segment_first_sample", "segment_samples", "channels": [...],
//              "channel_means": [...], "skipped_columns": [...],
//              "recording": null | {"format", "topic", "message_type", "messages", "time_source", "rate_hz", "note"},
//              "read_s", "compute_s"},
//    "results": [{"channel", "units", "deviation", "data_type", "confidence", "noise_id",
//                 "points": [{"tau", "m", "n", "dev", "lo", "hi", "alpha", "edf"}]}]}
// Input keys that files of the previous release lack keep their defaults; an unknown key is refused naming its path.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/io/log.hpp"

namespace imutk::allan {

inline constexpr int curve_file_schema_version = 1;
// input.gap_list lists at most this many gaps (input.gaps counts them all).
inline constexpr std::size_t max_listed_gaps = 1000;

// What the file says about the log the curves came from.
struct CurveFileInput {
  std::string path;
  std::size_t samples = 0;
  double rate_hz = 0.0, duration_s = 0.0;
  bool has_times = false;  // first_time_s and last_time_s are the log's stamps
  double first_time_s = 0.0, last_time_s = 0.0;
  bool gaps_analysed_across = false;  // the log's gaps were kept and skipped by the estimators
  io::TimingReport timing;
  std::vector<std::string> channels, skipped_columns;
  std::vector<double> channel_means;  // per channel (channels' order), of the samples analysed; empty in old files
  std::optional<io::RecordingSource> recording;  // ROS / MCAP / ULog logs; written as null otherwise
  double read_s = 0.0, compute_s = 0.0;
};
[[nodiscard]] CurveFileInput describe_input(const std::string& path, const io::ImuLog& log, double read_s,
                                            double compute_s);

struct CurveFileResult {
  AllanCurve curve;      // rate_hz is the input's (a result does not write its own)
  std::string noise_id;  // the identification rule's name
};

struct CurveFile {
  CurveFileInput input;
  double confidence = 0.683;  // every result's
  std::vector<CurveFileResult> results;
};

[[nodiscard]] nlohmann::ordered_json to_json(const CurveFile& file);
// The plain file: a result with "noise" is refused (that is a noise fit: noise/fit_file.hpp reads it). Throws
// InputError naming `source`, the line and column of malformed JSON, or the key's path.
[[nodiscard]] CurveFile read_curve_file(std::string_view text, const std::string& source);

// The parts, for the noise-fit file. `extra` names the keys a result may hold beside the curve's.
[[nodiscard]] nlohmann::ordered_json to_json(const CurveFileInput& input);
[[nodiscard]] nlohmann::ordered_json to_json(const CurveFileResult& result, double confidence);
[[nodiscard]] CurveFileInput input_from(const json_input::Node& input);
[[nodiscard]] CurveFileResult result_from(const json_input::Node& result, double rate_hz,
                                          const std::vector<std::string>& extra = {});
// The root checked (schema_version up to `newest`, keys "schema_version", "input", "results", results a non-empty
// array); returns results[0]'s confidence, or the default without one.
[[nodiscard]] double root_confidence(const json_input::Node& root, int newest, std::string_view format);

}  // namespace imutk::allan
