#pragma once
// placement-compare --simulate: each placement group's pooled std as the accelerometer-angle noise of a
// closed-loop Monte Carlo (sim::predict_balance), and the report's "Predicted balance performance" section with
// results.json's "balance_prediction" key. The defaults are balance-sim's (sim::ControllerChoice,
// sim::MonteCarloOptions); the section states the controller, rate, delay, runs and duration that were used.
#include <string>

#include "imutk/core/progress.hpp"
#include "imutk/report/document.hpp"
#include "imutk/sim/controller_choice.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/stats/placement.hpp"

namespace imutk::report {

struct PlacementSimulation {
  sim::ControllerChoice controller;
  sim::MonteCarloOptions monte_carlo;
};

// Throws UsageError when the study's signal is not in degrees (the pooled std is taken as a tilt-angle noise).
void require_angle_in_degrees(const std::string& units);

[[nodiscard]] sim::BalancePrediction simulate_placements(const stats::PlacementStats& stats, const sim::Plant& plant,
                                                         const PlacementSimulation& simulation,
                                                         const ProgressCallback& progress = {});

// Inserts the section (text, table, figure, the loop analysis' findings) and results.json's "balance_prediction".
void add_prediction_section(Document& document, const stats::PlacementStats& stats,
                            const sim::BalancePrediction& prediction);

}  // namespace imutk::report
