#pragma once
// placement-compare --criterion balance: the placement recommendation on the predicted balance performance of a
// closed-loop Monte Carlo (predict_balance), in the same form as the recommendations on the recordings' noise.
//
// The metric, as a control engineer ranks a balancing robot: first the share of runs that stayed up for the whole
// run; between placements with the same share, the lower RMS tilt over the runs that stayed up, or, when no run
// stayed up in either, the longer mean time to fall. With the thesis's own loop (proportional, 50 Hz, one sample of
// delay) every placement may fall in every run, as the real cube did; then the time to fall still ranks them.
//
// Its uncertainty: a paired bootstrap over the Monte Carlo runs. Run r has the same noise seed and initial tilt in
// every placement (common random numbers), so a resample draws run indices once and applies them to every
// placement; the probability of being best is the share of resamples in which a placement ranks first (a tie for
// first shares the win). A placement cannot be told apart from the best when the best does not outrank it in at
// least 1 - alpha/2 of the resamples (the paired one-sided test at alpha/2, like an interval of the difference that
// contains 0). The uncertainty of each placement's noise level (its pooled std from few recordings) is not
// resampled: the simulation takes the pooled std as given.
#include <vector>

#include "imutk/sim/monte_carlo.hpp"
#include "imutk/stats/bootstrap.hpp"
#include "imutk/stats/placement.hpp"
#include "imutk/stats/recommendation.hpp"

namespace imutk::sim {

// One recommendation per main comparison of `stats` (its `across` entries, placements at the same condition
// levels), each placement found in `prediction` by its group name; the criterion's text states the controller, rate,
// delay, runs and run length of the prediction. Throws UsageError when a placement of a comparison was not simulated or the
// placements were simulated with different run counts.
std::vector<stats::Recommendation> recommend_balance(const BalancePrediction& prediction,
                                                     const stats::PlacementStats& stats,
                                                     const stats::BootstrapOptions& bootstrap = {});

}  // namespace imutk::sim
