#pragma once
// The files qr-tune writes: the tuning as JSON (read back by read_tuning_file) and a C header for the firmware.
// (It reads the noise fit through noise/fit_file.hpp and results.json through stats/placement_results_file.hpp.)
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/vocabulary.hpp"
#include "imutk/kalman/tuning.hpp"

namespace imutk::kalman {

// qr-tune's JSON (the "Kalman tuning" file) is written and read here only. schema_version 2 (a file without it is
// version 1, core/json_input.hpp; version 1 had a "motor" key, read as the condition "motor"). With --noise:
// to_json(tuning) plus "source" and, when both an angle std and
// accelerometer fits were given, "R_measure_from_accelerometers"; with --placements: {"source", "groups": [to_json
// (tuning) plus "name" (qualified_name, checked against the identity), "position", "label", "conditions" (when the name
// carries conditions), "pooled_std"]}.
inline constexpr int tuning_file_schema_version = 2;

struct PlacementTuning {
  GroupId group;
  double pooled_std = 0.0;  // deg
  KalmanTuning tuning;
};

struct TuningFile {
  std::string source;                                  // what the constants came from
  std::optional<KalmanTuning> single;                  // --noise
  std::optional<double> r_measure_from_accelerometers; // --noise cross-check
  std::vector<PlacementTuning> groups;                 // --placements
};

[[nodiscard]] nlohmann::json to_json(const TuningFile& file);
// Throws InputError naming `source` and the key for malformed or incomplete files.
[[nodiscard]] TuningFile read_tuning_file(std::string_view text, const std::string& source);

nlohmann::json to_json(const SteadyState& steady);
nlohmann::json to_json(const KalmanTuning& tuning);

// The derivation, the constants with units, the steady state and the comparison with the library defaults, as
// qr-tune prints them.
[[nodiscard]] std::string format_tuning(const KalmanTuning& tuning);

struct HeaderInfo {
  std::string source;        // what the constants came from (files, options)
  std::string date;          // ISO date of generation; empty: today (UTC)
  std::string prefix = "KALMAN";  // macro prefix
  // The fit quality behind the constants, written beside each (issue 19): the gyro's (Q_angle, Q_bias) and, when
  // R_measure comes from accelerometer fits, theirs; e.g. "gx: good fit (reduced chi^2 1.1, p = 0.41)".
  std::string gyro_fit, accel_fit;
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
