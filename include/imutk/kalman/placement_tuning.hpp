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

// One line per group: its name (qualified_name), pooled std, the three constants, the steady-state angle std, the error
// with the library defaults and its ratio; then a units line.
[[nodiscard]] std::string format_placement_tunings(const std::vector<PlacementTuning>& tunings);

// One header entry per group, described as "Placement <qualified_name>: <label> (pooled angle std ...)", its macro
// prefix KALMAN_<position> with _MOTOR_<motor> and _<factor>_<level> added for each condition the first group
// does not share ("E (motor disabled)" -> KALMAN_E_MOTOR_DISABLED); characters other than letters and digits
// become single underscores.
[[nodiscard]] std::vector<HeaderEntry> placement_header_entries(const std::vector<PlacementTuning>& tunings);

}  // namespace imutk::kalman
