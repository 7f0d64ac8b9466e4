#include "imutk/kalman/placement_tuning.hpp"

#include <cctype>
#include <cstdio>

#include "imutk/core/number_format.hpp"

namespace imutk::kalman {

std::vector<PlacementTuning> tune_placements(const std::vector<PlacementNoise>& groups, const noise::NoiseModel& gyro,
                                             const TuningOptions& options) {
  std::vector<PlacementTuning> tunings;
  for (const auto& [group, pooled] : groups) {
    AngleMeasurement measurement;
    measurement.angle_std_deg = pooled.value;
    measurement.angle_std_source = "placement " + group.position + " (" + group.motor + ") pooled_std";
    measurement.angle_std_sigma_deg = pooled.sigma;
    // Braces, not emplace_back's parentheses: clang 14 has no parenthesised aggregate initialisation.
    tunings.push_back({group, pooled.value, tune(gyro, measurement, options)});
  }
  return tunings;
}

std::string format_placement_tunings(const std::vector<PlacementTuning>& tunings) {
  std::string table =
      "group  motor     pooled_std  Q_angle      Q_bias       R_measure    angle_std  defaults_err  ratio\n";
  for (const auto& [group, pooled_std, tuning] : tunings) {
    char line[256];
    std::snprintf(line, sizeof line, "%-6s %-9s %-11.4f %-12.4g %-12.4g %-12.4g %-10.4f %-13.4f %.2f\n",
                  group.position.c_str(), group.motor.c_str(), pooled_std, tuning.constants.q_angle,
                  tuning.constants.q_bias, tuning.constants.r_measure, tuning.steady_state.angle_std,
                  tuning.defaults_comparison.angle_error_std, tuning.defaults_comparison.error_ratio);
    table += line;
  }
  return table + "units: pooled_std, angle_std, defaults_err deg; Q_angle deg^2/s; Q_bias (deg/s)^2/s; R_measure deg^2\n";
}

std::vector<HeaderEntry> placement_header_entries(const std::vector<PlacementTuning>& tunings) {
  std::vector<HeaderEntry> entries;
  for (const auto& [group, pooled_std, tuning] : tunings) {
    const bool other_level = !group.motor.empty() && group.motor != tunings.front().group.motor;
    std::string prefix;
    for (const char c : "KALMAN_" + group.position + (other_level ? "_MOTOR_" + group.motor : "")) {
      if (std::isalnum(static_cast<unsigned char>(c))) prefix += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      else if (!prefix.empty() && prefix.back() != '_') prefix += '_';
    }
    while (!prefix.empty() && prefix.back() == '_') prefix.pop_back();
    entries.push_back({prefix, "Placement " + group.position + ", motor " + group.motor + ": " + group.label +
                                   " (pooled angle std " + format_number(pooled_std, digits::measured) + " deg)",
                       tuning});
  }
  return entries;
}

}  // namespace imutk::kalman
