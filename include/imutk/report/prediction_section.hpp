#pragma once
// placement-compare --simulate: each placement group's pooled std as the accelerometer-angle noise of a
// closed-loop Monte Carlo (sim::predict_balance) on the user's robot (a plant file) with the study's own gyro
// noise, and the report's "Predicted balance performance" sections with results.json's "balance_prediction" key.
// Where the groups have positions (the manifest's, or a positions file's), the accelerometer reads the specific
// force there (sim/lever_arm.hpp); with --map the vibration field is interpolated from them and the balance is
// mapped over the body's cross-section (sim/placement_map.hpp). The report's first paragraph names the plant and
// the gyro noise used; each section states the controller, rate, delay, runs and duration.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/report/document.hpp"
#include "imutk/sim/controller_choice.hpp"
#include "imutk/sim/gyro_noise_choice.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/sim/placement_map.hpp"
#include "imutk/sim/placement_positions.hpp"
#include "imutk/sim/vibration_field.hpp"
#include "imutk/stats/manifest.hpp"
#include "imutk/stats/placement.hpp"

namespace imutk::report {

struct PlacementSimulation {
  std::vector<sim::ControllerChoice> controllers{sim::ControllerChoice{}};  // the first is what --criterion balance ranks
  sim::MonteCarloOptions monte_carlo;
  std::filesystem::path plant_file;  // as used
  sim::GyroNoiseChoice gyro;
  std::optional<sim::PlacementPositions> positions;  // for groups the manifest gives no position
  std::optional<sim::PlacementMapOptions> map;       // --map; its Monte Carlo options replace monte_carlo's there
};

// Where --simulate's robot and gyro noise come from: the command line's (non-empty options), else the manifest's
// "plant" and "gyro_noise" entries (resolved against the manifest's folder), else for the gyro a fit of the first gyro
// channel the recordings name (sim/recording_gyro_noise.hpp). The thesis plant is never assumed: without either,
// UsageError saying what to give.
struct SimulationSource {
  std::filesystem::path plant;
  sim::GyroNoiseChoice gyro;
};
[[nodiscard]] SimulationSource simulation_source(const stats::Manifest& manifest, const std::string& plant_option,
                                                 const std::string& gyro_option);

// "thesis,lqr" with rates "50,1000" (one rate for all, or one per controller); UsageError otherwise.
[[nodiscard]] std::vector<sim::ControllerChoice> controller_choices(const std::string& kinds, const std::string& rates,
                                                                    int delay_samples);

// Throws UsageError when the study's signal is not in degrees (the pooled std is taken as a tilt-angle noise).
void require_angle_in_degrees(const std::string& units);

// Everything --simulate computed: one prediction (and map) per controller, and the field the maps used.
struct PlacementPrediction {
  std::vector<sim::BalancePrediction> predictions;
  std::vector<sim::PlacementMap> maps;        // with --map, one per controller
  std::optional<sim::VibrationField> field;   // with --map
  std::vector<std::string> position_sources;  // per group with a position: "A: <source>"
};

[[nodiscard]] PlacementPrediction simulate_placements(const stats::PlacementStats& stats, const sim::Plant& plant,
                                                      const PlacementSimulation& simulation,
                                                      const ProgressCallback& progress = {});

// Inserts the sections (per controller: text, table, figure, the loop analysis' findings; with --map the map),
// the first paragraph naming plant and gyro noise, and results.json's "balance_prediction" (the first controller),
// "balance_prediction_<controller>" for the others and "placement_map".
void add_prediction_section(Document& document, const stats::PlacementStats& stats,
                            const PlacementPrediction& prediction, const PlacementSimulation& simulation);

}  // namespace imutk::report
