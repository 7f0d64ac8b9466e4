#pragma once
// Balance prediction for a set of sensor placements: Monte Carlo over noise seeds and initial angles, both cores,
// per-placement success rate with an exact (Clopper-Pearson) confidence interval, and the best-vs-worst
// difference with its interval. This is the library entry point for `balance-sim` and `placement-compare
// --simulate`.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/kalman/angle_filter.hpp"
#include "imutk/core/vocabulary.hpp"
#include "imutk/sim/closed_loop.hpp"
#include "imutk/sim/loop_analysis.hpp"

namespace imutk::sim {

// One placement: where the IMU sits, and the sensor noise and filter constants that go with it.
struct PlacementScenario {
  GroupId group;
  SensorNoise sensors;
  kalman::FilterConstants<double> filter;  // the placement's tuned constants, or the library defaults
};

// The thesis' Table 4.1 levels (pooled accelerometer-angle std, deg: A 0.92, B 0.87, C 0.59, D 0.52, E 0.42,
// E motor disabled 0.11) on top of `base` (gyro noise, rates). Used by balance-sim without --placements.
std::vector<PlacementScenario> thesis_table_4_1_scenarios(const SensorNoise& base = {});
// One scenario per placement group, its pooled std as the accelerometer-angle noise.
std::vector<PlacementScenario> scenarios_from_placements(const std::vector<PlacementNoise>& groups,
                                                         const SensorNoise& base = {});

struct MonteCarloOptions {
  int runs = 200;                      // per placement
  double duration = 10.0;              // s per run
  std::uint64_t seed = 1;              // run r uses the same noise seed and initial angle in every placement
  double max_initial_angle_deg = 1.0;  // initial tilt uniform in [-max, max]
  double confidence = 0.95;
  std::size_t threads = 0;             // workers for core/parallel_for (0: all cores)
  int sample_trajectories = 1;         // per placement, recorded for plots
  bool double_filter = false;          // false: the firmware's float filter
  SolverOptions solver = closed_loop_solver_options();
  // Control and sensor steps over all runs and placements that a prediction may take (2e9: about half an hour on
  // two cores at 1 kHz); larger requests are refused up front, naming this limit, instead of running for hours.
  double max_total_steps = 2e9;
};

struct FallTimes {
  int fallen = 0;  // runs that lay down before the end
  double median = 0.0, mean = 0.0, min = 0.0, max = 0.0;  // s, over those runs (0 when none)
};

// What a balance recommendation resamples: each run's outcome, in run order (run r has the same noise seed and
// initial angle in every placement, so outcomes pair across placements).
struct RunOutcome {
  bool stayed_up = false;
  double time_to_fall = 0.0;   // s (the duration when it stayed up)
  double rms_angle_deg = 0.0;  // over the time it was up
};

struct GroupPrediction {
  PlacementScenario scenario;
  int runs = 0, successes = 0;
  double success_rate = 0.0;
  Interval success_ci;        // Clopper-Pearson
  FallTimes time_to_fall;
  // Means over runs of each run's figure (RMS and peak over the time the cube was up).
  double rms_angle_deg = 0.0, rms_angle_deg_std = 0.0;
  double peak_angle_deg = 0.0, rms_current_a = 0.0, peak_wheel_rpm = 0.0, saturation_fraction = 0.0;
  double shutdown_fraction = 0.0;  // runs in which the driver's over-current protection tripped
  std::vector<RunResult> samples;  // the first sample_trajectories runs, with trajectories
  std::vector<RunOutcome> outcomes;  // every run
};

// Best and worst placement by success rate (ties: lower / higher mean RMS angle).
struct Comparison {
  std::string best, worst;
  double success_rate_difference = 0.0;  // best - worst
  Interval success_rate_difference_ci;   // Newcombe's hybrid score interval (Wilson limits)
  double rms_angle_difference_deg = 0.0; // worst - best
  Interval rms_angle_difference_ci;      // Welch t interval
};

struct BalancePrediction {
  PlantParameters plant;
  ControllerSpec controller;
  LoopAnalysis analysis;   // with the first placement's filter constants
  MonteCarloOptions options;
  std::vector<GroupPrediction> groups;
  std::optional<Comparison> comparison;  // when there are at least two placements
  SolverStatistics solver;               // summed over every run
  double wall_seconds = 0.0;
};

// Throws UsageError for no placements, runs < 1, a non-positive duration; ComputationError from the solver.
BalancePrediction predict_balance(const Plant& plant, const ControllerSpec& controller,
                                  const std::vector<PlacementScenario>& placements, const MonteCarloOptions& options,
                                  const ProgressCallback& progress = {});

// Exact binomial interval for k successes in n (Clopper & Pearson 1934), via Boost.Math beta quantiles.
Interval clopper_pearson(int successes, int n, double confidence);
// Wilson score interval (Wilson 1927).
Interval wilson(int successes, int n, double confidence);
// Newcombe (1998) method 10: p1 - p2 from the two Wilson intervals.
Interval newcombe_difference(int k1, int n1, int k2, int n2, double confidence);

}  // namespace imutk::sim
