#pragma once
// What balance-sim (and placement-compare --simulate) print and write for a BalancePrediction: JSON, a plain
// text table with the loop analysis' findings, and a figure (success rate with confidence bars per placement,
// sample trajectories).
#include <string>

#include <nlohmann/json.hpp>

#include "imutk/figure/figure.hpp"
#include "imutk/sim/monte_carlo.hpp"

namespace imutk::sim {

// balance-sim --format json and results.json's "balance_prediction" parts (schema_version 2: version 1, written
// without the key, gave a group's motor state in "motor"; not read back by imutk):
// {"schema_version", "plant", "controller", "analysis", "monte_carlo", "groups": [{"name", "position",
//  "conditions" [{"factor", "level"}] (the motor state among them; the key "motor" of earlier files is gone),
//  "label", "runs", "success_rate", "success_ci", "time_to_fall": {...}, "rms_angle_deg", "peak_angle_deg",
//  "rms_current_a", "peak_wheel_rpm", "saturation_fraction", ...}], "comparison", "solver", "wall_seconds"}
inline constexpr int balance_prediction_schema_version = 2;
nlohmann::json to_json(const BalancePrediction& prediction);
nlohmann::json to_json(const SolverStatistics& statistics);

std::string format_table(const BalancePrediction& prediction);

// Panel 1: success rate per placement with its confidence interval; then, when runs fell, the mean time to fall
// with bars from the first to the last fall; last, the first sample run's true angle for each placement (each
// placement its own colour and dash pattern, since runs that share a seed can coincide).
figure::Figure prediction_figure(const BalancePrediction& prediction);

}  // namespace imutk::sim
