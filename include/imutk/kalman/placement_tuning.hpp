#pragma once
// qr-tune --placements: one set of constants per placement group, R_measure from the group's pooled angle std (with
// its 1-sigma), Q_angle and Q_bias from one gyro fit; with the table qr-tune prints and the header's entries.
#include <string>
#include <vector>

#include "imutk/core/vocabulary.hpp"
#include "imutk/kalman/tuning.hpp"
#include "imutk/kalman/tuning_io.hpp"

namespace imutk::kalman {

[[nodiscard]] std::vector<PlacementTuning> tune_placements(const std::vector<PlacementNoise>& groups,
                                                           const noise::NoiseModel& gyro,
                                                           const TuningOptions& options);

// One line per group: position, motor, pooled std, the three constants, the steady-state angle std, the error
// with the library defaults and its ratio; then a units line.
[[nodiscard]] std::string format_placement_tunings(const std::vector<PlacementTuning>& tunings);

// One header entry per group, its macro prefix from the group's name: KALMAN_<position>, with _MOTOR_<motor> added
// for a motor level other than the first group's ("E (motor disabled)" -> KALMAN_E_MOTOR_DISABLED); characters
// other than letters and digits become single underscores.
[[nodiscard]] std::vector<HeaderEntry> placement_header_entries(const std::vector<PlacementTuning>& tunings);

}  // namespace imutk::kalman
