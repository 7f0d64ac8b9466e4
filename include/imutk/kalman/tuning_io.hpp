#pragma once
// The files qr-tune reads and writes: the noise fit (allan-variance JSON), placement-compare's results.json,
// the tuning as JSON, and a C header for the firmware.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/kalman/tuning.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::kalman {

// Every channel of an allan-variance JSON (noise/analysis.hpp): results[].channel, results[].units (or
// results[].noise.units) and results[].noise.fit.{Q,N,B,K,R}.{value,sigma,units} (absent terms stay std::nullopt),
// plus an optional results[].noise.fit.GM.{sigma,correlation_time}. Throws InputError naming `source`, the line and column
// of malformed JSON, or the missing / mistyped key.
std::vector<noise::NoiseModel> parse_noise_fit(std::string_view text, const std::string& source);

// What else the noise fit says that a tuning needs: the log's sample rate (input.rate_hz) and the channels whose
// fit is poor (results[].noise.fit.quality == "poor"), with their reduced chi^2. Missing keys give nullopt / none.
struct NoiseFitContext {
  std::optional<double> log_rate_hz;
  std::vector<std::string> poor_fits;  // "gx (reduced chi^2 8.4)"
};
NoiseFitContext parse_noise_fit_context(std::string_view text, const std::string& source);

// The accelerometer's one-sided noise bandwidth [Hz] from the data: pi/2 times the fitted low-pass bandwidth (the
// equivalent noise bandwidth of a first-order filter) when the fit has LP, capped at the log's Nyquist rate/2;
// else rate/2. nullopt without a log rate.
std::optional<double> accel_noise_bandwidth_from_data(const noise::NoiseModel& accel, std::optional<double> log_rate_hz);

// The channel of that name; throws InputError listing the channels present when it is missing.
const noise::NoiseModel& find_channel(const std::vector<noise::NoiseModel>& models, const std::string& channel,
                                      const std::string& source);

struct PlacementGroup {
  std::string position, motor, label;
  double pooled_std = 0.0;                      // deg
  std::optional<double> ci_low, ci_high;        // pooled_std_ci, deg
  double pooled_std_sigma = 0.0;  // 1-sigma from the interval at the file's "confidence" (normal approximation)
};

// groups[].{position, motor, label, pooled_std, pooled_std_ci: [low, high]} of placement-compare's results.json,
// with the interval's level from the root "confidence" (default 0.95).
std::vector<PlacementGroup> parse_placement_results(std::string_view text, const std::string& source);

nlohmann::json to_json(const SteadyState& steady);
nlohmann::json to_json(const KalmanTuning& tuning);

struct HeaderInfo {
  std::string source;        // what the constants came from (files, options)
  std::string date;          // ISO date of generation
  std::string prefix = "KALMAN";  // macro prefix
};

// One set of constants in a header: macros <prefix>_Q_ANGLE, ... and <prefix>_APPLY(filter).
struct HeaderEntry {
  std::string prefix;
  std::string description;  // e.g. the placement group; may be empty
  KalmanTuning tuning;
};

// A C/C++ header for the firmware: the three constants with units, source and date in comments, and the
// library's setter calls (setQangle, setQbias, setRmeasure) in an <prefix>_APPLY(filter) macro.
std::string firmware_header(const KalmanTuning& tuning, const HeaderInfo& info);
// Several sets in one header (one per placement group); the guard uses info.prefix.
std::string firmware_header(const std::vector<HeaderEntry>& entries, const HeaderInfo& info);

}  // namespace imutk::kalman
