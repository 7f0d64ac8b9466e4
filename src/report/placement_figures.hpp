#pragma once
// The placement report's figures, as plain figure::Figure values.
#include <cstddef>

#include "imutk/figure/figure.hpp"
#include "imutk/sim/placement_map.hpp"
#include "imutk/sim/vibration_field.hpp"
#include "imutk/stats/placement.hpp"

namespace imutk::report {

// Time series are drawn with at most this many points per recording (every stride-th sample), to keep the files small.
inline constexpr std::size_t kMaxTimeSeriesPoints = 800;
std::size_t time_series_stride(std::size_t samples);

// One panel per group with its first recording over time, all on the same vertical range (as the thesis's Fig. 4.2).
figure::Figure time_series_figure(const stats::PlacementSet& set, const stats::PlacementStats& stats);
// Per group: every recording's std, the pooled std with its bootstrap interval, and the published figure if any.
figure::Figure spread_figure(const stats::PlacementStats& stats);
// The groups' pooled overlapping Allan deviations, overlaid on log-log axes.
figure::Figure allan_figure(const stats::PlacementStats& stats);
// The placement map over the cross-section: the predicted balance and the field's noise at each grid point (five
// classes each), the section's outline, the hull of the measured positions (outside it: extrapolation), the
// measured placements, the best region and the optimum.
figure::Figure placement_map_figure(const sim::PlacementMap& map, const sim::VibrationField& field);
// The balance metric of one grid point as one number, higher better, and what it is: the share of runs up when
// the points differ in it, else the RMS tilt while up (negated), else the mean time to fall.
struct MapMerit {
  std::vector<double> values;
  std::string name, units;
  bool lower_is_better = false;  // of the quantity named (the values are always higher-better)
};
MapMerit map_merit(const sim::PlacementMap& map);

}  // namespace imutk::report
