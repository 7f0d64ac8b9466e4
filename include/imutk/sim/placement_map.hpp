#pragma once
// Where to put the IMU: the balance predicted over a grid of positions on the body's cross-section. At each grid
// point the accelerometer sits there (lever_arm.hpp: it reads the specific force of that point) with the
// vibration field's noise level there (vibration_field.hpp), and the same closed-loop Monte Carlo as the measured
// placements runs (predict_balance; run r has the same noise seed and initial tilt at every point, so points are
// compared on the same luck). The measured placements are simulated alongside at their own positions and pooled
// stds.
//
// The best point is the one the balance metric (balance_score.hpp) ranks first. How sure: a paired bootstrap over
// the runs gives the share of resamples in which it ranks first, and the best region, the points it does not
// outrank in at least 1 - alpha/2 of them (as balance_recommendation.hpp tells placements apart). The Monte Carlo
// intervals at the grid points take the field's median noise as given; the field's own uncertainty is reported
// beside them (its interval at each point, whether the point is an extrapolation). For the gain over the reference
// placement it is carried into the intervals: the optimum is also simulated at four more equal-probability levels of
// the field's predictive distribution there (quantiles 0.1, 0.3, 0.7, 0.9 beside the median) and each paired
// bootstrap resample draws one of the five levels; the optimum at the top of its noise interval is reported too.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/sim/balance_score.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/sim/plant.hpp"
#include "imutk/sim/vibration_field.hpp"

namespace imutk::sim {

// A measured placement on the map: its name, position in the cross-section plane and pooled std.
struct MeasuredPlacement {
  std::string name;
  std::array<double, 2> position{};
  double std_deg = 0.0;
};

struct PlacementMapOptions {
  int columns = 20, rows = 20;       // grid over the cross-section's first and second edge, at cell centres
  MonteCarloOptions monte_carlo;     // runs per point, duration, seed, confidence (trajectories are not kept)
  std::size_t resamples = 2000;      // paired bootstrap of the best point and region
  std::uint64_t bootstrap_seed = 20150601;
  std::string reference;             // a measured placement to state the gain against (empty: none)
};

struct MapPoint {
  std::array<double, 2> position{};  // m, body frame
  FieldPrediction noise;
  BalanceScore score;
  Interval success_ci;               // Clopper-Pearson
  double rms_tilt_deg = 0.0;         // mean over all runs of the RMS tilt while up
};

struct MeasuredOnMap {
  MeasuredPlacement placement;
  BalanceScore score;
  Interval success_ci;
};

// The optimum against the reference placement, both on the same runs.
struct MapGain {
  std::string reference;
  double distance_m = 0.0;
  BalanceScore optimum, at_reference, optimum_at_upper_noise;  // the last: the optimum at its noise interval's top
  double success_difference = 0.0;  // optimum - reference, share of runs
  Interval success_difference_ci;   // paired bootstrap percentile interval
  std::optional<double> rms_difference_deg;  // reference - optimum, runs that stayed up in both; when there are any
  Interval rms_difference_ci;
  double time_to_fall_difference_s = 0.0;    // optimum - reference, mean over runs of the time up
  Interval time_to_fall_difference_ci;
  Estimate log_noise_ratio;                  // field: log(std at optimum / std at reference position)
  int field_levels = 0;                      // the optimum's noise levels the intervals draw from (above)
};

struct PlacementMap {
  CrossSection section;
  int columns = 0, rows = 0;
  std::vector<MapPoint> points;      // row-major: row v (second edge), column u (first edge)
  std::vector<MeasuredOnMap> measured;
  std::size_t best = 0;              // into points
  double probability_best = 0.0;     // share of resamples in which `best` ranks first among the grid points
  std::vector<std::size_t> region;   // points not told apart from the best (best included)
  double region_probability = 0.0;   // share of resamples whose first point lies in the region
  bool region_extrapolated = false;  // some region point lies outside the measured positions' hull
  std::optional<MapGain> gain;       // when options.reference names a measured placement
  ControllerSpec controller;
  PlacementMapOptions options;
  double field_length_scale_m = 0.0, field_signal_sd = 0.0;
  double wall_seconds = 0.0;
  std::size_t runs_simulated = 0;
};

// Throws UsageError for a plant without a cross-section, a grid under 1 x 1 or over 200 x 200, or a reference
// that is not among `measured`; what predict_balance throws.
[[nodiscard]] PlacementMap map_placements(const Plant& plant, const ControllerSpec& controller,
                                          const VibrationField& field, const SensorNoise& base,
                                          const std::vector<MeasuredPlacement>& measured,
                                          const PlacementMapOptions& options, const ProgressCallback& progress = {});

}  // namespace imutk::sim
