#pragma once
// The figure of a filter replay: the accelerometer-only, gyro-only and filtered tilt (and the truth when there is
// one) above, the filter's error against the truth or, without one, its bias estimate below. Long replays are
// thinned to about 4000 points per series so that the figure stays small.
#include <vector>

#include "imutk/figure/figure.hpp"
#include "imutk/kalman/replay.hpp"

namespace imutk::kalman {

// time [s] has one entry per replayed sample; truth (deg) is optional (nullptr: none). Throws UsageError when the
// series' lengths differ.
[[nodiscard]] figure::Figure replay_figure(const std::vector<double>& time, const ReplayResult& run,
                                           const std::vector<double>* truth);

}  // namespace imutk::kalman
