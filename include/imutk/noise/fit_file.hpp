#pragma once
// The allan-variance JSON (with --fit, the "noise fit" file that qr-tune and balance-sim read): its one writer and
// its one reader. Layout (schema_version 1; a file without schema_version is version 1, core/json_input.hpp):
//   {"schema_version": 1,
//    "input": {"path", "samples", "rate_hz", "duration_s", "gaps", "has_time", "median_step_s", "min_step_s",
//              "max_step_s", "jitter_rms_s", "longest_gap_samples", "longest_gap_s", "non_increasing",
//              "segment_first_sample", "segment_samples", "channels": [...], "skipped_columns": [...],
//              "recording": null | {"format", "topic", "message_type", "messages", "time_source", "rate_hz", "note"},
//              "read_s", "compute_s"},
//    "results": [{"channel", "units", "deviation", "data_type", "confidence", "noise_id",
//                 "points": [{"tau", "m", "n", "dev", "lo", "hi", "alpha", "edf"}],
//                 "noise": {...}}]}        ("noise" with --fit on adev/oadev curves: analysis.hpp's to_json)
#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/io/log.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

inline constexpr int fit_file_schema_version = 1;

// What the file says about the log the curves came from.
struct FitFileInput {
  std::string path;
  std::size_t samples = 0;
  double rate_hz = 0.0, duration_s = 0.0;
  io::TimingReport timing;
  std::vector<std::string> channels, skipped_columns;
  std::optional<io::RecordingSource> recording;  // ROS / MCAP / ULog logs; written as null otherwise
  double read_s = 0.0, compute_s = 0.0;
};
[[nodiscard]] FitFileInput describe_input(const std::string& path, const io::ImuLog& log, double read_s,
                                          double compute_s);

struct FitFileResult {
  allan::AllanCurve curve;
  std::string noise_id;               // the identification rule's name
  std::optional<ChannelNoise> noise;  // with --fit
};

struct FitFile {
  FitFileInput input;
  double confidence = 0.683;
  std::vector<FitFileResult> results;
};

[[nodiscard]] nlohmann::ordered_json to_json(const FitFile& file);

// What a consumer needs from each channel's fit beyond its model (issue 10's fields), to judge the fit:
// results[].noise.fit.{quality, p_value, reduced_chi2, terms_tried, dropped[].{term, why}},
// results[].noise.upper_bounds.{N, K} and results[].noise.allan_minimum. Keys that files of the previous release
// lack keep the defaults below; a key that is present must have the right type (InputError naming it).
struct FitFileChannel {
  std::string channel;
  bool good = true;  // quality "good"; a file without "quality" states no judgement
  double p_value = 1.0, reduced_chi2 = 0.0;
  std::optional<TermSet> terms_tried;
  std::vector<DroppedTerm> dropped;
  std::map<Term, UpperBound> upper_bounds;  // by term (N, K)
  std::optional<AllanMinimum> allan_minimum;
};

struct NoiseFitContext {
  std::optional<double> log_rate_hz;   // input.rate_hz when positive
  std::vector<FitFileChannel> channels;  // one per result
  // The channels whose fit is poor with their reduced chi^2: "gx (reduced chi^2 8.4)".
  [[nodiscard]] std::vector<std::string> poor_fits() const;
};

// One result's curve as written (channel, units, deviation, data type, points; rate_hz is the input's).
struct FitFileCurve {
  allan::AllanCurve curve;
  std::string noise_id;
};

// The file as its consumers read it, from one parse and one schema check: the input and the curves as written
// (the writer's FitFileInput and curves, so the round trip covers them), and per result the noise model
// (results[].noise.fit.{Q,N,B,K,R}.{value,sigma,units}, absent terms std::nullopt; GM and GM2 {sigma,
// correlation_time}, LP {bandwidth, sample_interval}; units from results[].units or results[].noise.units) and
// the fit's context. The fit's full analysis (slope method, datasheet rows) is written for readers, not read back.
// Every result must have "noise" (a file without --fit is not a noise fit). Throws InputError naming `source`,
// the line and column of malformed JSON, or the missing / mistyped key.
struct NoiseFitFile {
  FitFileInput input;         // keys absent from files of the previous release keep their defaults
  double confidence = 0.683;  // results[0].confidence
  std::vector<FitFileCurve> curves;
  std::vector<NoiseModel> models;
  NoiseFitContext context;
};
[[nodiscard]] NoiseFitFile read_fit_file(std::string_view text, const std::string& source);

// The channel of that name; throws InputError listing the channels present when it is missing.
const NoiseModel& find_channel(const std::vector<NoiseModel>& models, const std::string& channel,
                               const std::string& source);

}  // namespace imutk::noise
