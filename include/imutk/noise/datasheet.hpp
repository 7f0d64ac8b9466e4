#pragma once
// A datasheet's typical noise figures beside what a log measured (`allan-variance --datasheet FILE.json`).
// File: {"gyro": {"arw_deg_per_sqrt_h": 0.3, "bias_stability_deg_per_h": 5},
//        "accelerometer": {"vrw_m_per_s_per_sqrt_h": 0.02, "bias_stability_ug": 40}}  (any subset of the keys).
// Measured: ARW/VRW = the fit's N (1 sigma interval), bias stability = the Allan minimum (allan_minimum.hpp) with
// its confidence bounds. "met" when the measured value is at most the datasheet's.
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imutk::noise {

struct ChannelNoise;  // analysis.hpp

struct DatasheetSpec {
  std::optional<double> gyro_arw, gyro_bias_stability;    // deg/sqrt(h), deg/h
  std::optional<double> accel_vrw, accel_bias_stability;  // m/s/sqrt(h), ug
};

// Throws InputError naming `source` and the key for malformed JSON, an unknown key or a value that is not a positive
// number.
[[nodiscard]] DatasheetSpec parse_datasheet(std::string_view text, const std::string& source);

struct DatasheetRow {
  std::string channel, quantity, units;
  double datasheet = 0.0, measured = 0.0, lo = 0.0, hi = 0.0;
  bool met = false;
};

[[nodiscard]] std::vector<DatasheetRow> compare(const DatasheetSpec& spec, const ChannelNoise& channel);
// [{"quantity", "units", "datasheet", "measured", "lo", "hi", "met"}]: each row's keys are datasheet_keys::row
// (core/key_table.hpp), which read_fit_file accepts.
namespace datasheet_keys {
using namespace std::string_view_literals;
inline constexpr std::array row{"quantity"sv, "units"sv, "datasheet"sv, "measured"sv, "lo"sv, "hi"sv, "met"sv};
}  // namespace datasheet_keys
[[nodiscard]] nlohmann::json to_json(const std::vector<DatasheetRow>& rows);
[[nodiscard]] std::string format_datasheet(const std::vector<DatasheetRow>& rows);

}  // namespace imutk::noise
