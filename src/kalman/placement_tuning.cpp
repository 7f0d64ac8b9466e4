#include "imutk/kalman/placement_tuning.hpp"

#include <algorithm>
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
    measurement.angle_std_source = "placement " + qualified_name(group) + " pooled_std";
    measurement.angle_std_sigma_deg = pooled.sigma;
    // Braces, not emplace_back's parentheses: clang 14 has no parenthesised aggregate initialisation.
    tunings.push_back({group, pooled.value, tune(gyro, measurement, options)});
  }
  return tunings;
}

std::string format_placement_tunings(const std::vector<PlacementTuning>& tunings) {
  int width = 6;
  for (const PlacementTuning& t : tunings)
    width = std::max(width, static_cast<int>(qualified_name(t.group).size()) + 1);
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %-11s %-12s %-12s %-12s %-10s %-13s %s\n", width, "group", "pooled_std",
                "Q_angle", "Q_bias", "R_measure", "angle_std", "defaults_err", "ratio");
  std::string table = line;
  for (const auto& [group, pooled_std, tuning] : tunings) {
    std::snprintf(line, sizeof line, "%-*s %-11.4f %-12.4g %-12.4g %-12.4g %-10.4f %-13.4f %.2f\n", width,
                  qualified_name(group).c_str(), pooled_std, tuning.constants.q_angle, tuning.constants.q_bias,
                  tuning.constants.r_measure, tuning.steady_state.angle_std,
                  tuning.defaults_comparison.angle_error_std, tuning.defaults_comparison.error_ratio);
    table += line;
  }
  return table + "units: pooled_std, angle_std, defaults_err deg; Q_angle deg^2/s; Q_bias (deg/s)^2/s; R_measure deg^2\n";
}

std::vector<HeaderEntry> placement_header_entries(const std::vector<PlacementTuning>& tunings) {
  std::vector<HeaderEntry> entries;
  for (const auto& [group, pooled_std, tuning] : tunings) {
    // The prefix names the conditions in which the group differs from the first group, so the first group's
    // levels are not repeated in every macro.
    const GroupId& first = tunings.front().group;
    std::string name = "KALMAN_" + group.position;
    for (const GroupCondition& c : group.conditions)
      if (std::find(first.conditions.begin(), first.conditions.end(), c) == first.conditions.end())
        name += "_" + c.factor + "_" + c.level;
    std::string prefix;
    for (const char c : name) {
      if (std::isalnum(static_cast<unsigned char>(c))) prefix += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      else if (!prefix.empty() && prefix.back() != '_') prefix += '_';
    }
    while (!prefix.empty() && prefix.back() == '_') prefix.pop_back();
    entries.push_back({prefix,
                       "Placement " + qualified_name(group) + (group.label.empty() ? "" : ": " + group.label) +
                           " (pooled angle std " + format_number(pooled_std, digits::measured) + " deg)",
                       tuning});
  }
  return entries;
}

}  // namespace imutk::kalman
