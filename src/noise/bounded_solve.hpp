#pragma once
// One Ceres solve of a box-bounded noise fit, with the settings the Allan-curve fit and the GMWM share.
#include <ceres/ceres.h>

#include <string>
#include <vector>

#include "fit_model.hpp"
#include "imutk/core/vocabulary.hpp"

namespace imutk::noise {

// Bounds the first `parameters` entries of theta by `bounds` and solves: dense QR (a handful of parameters),
// tolerances below the digits the outputs print, silent, one thread (the callers run channels in parallel).
void solve_bounded(ceres::Problem& problem, double* theta, int parameters, const detail::Bounds& bounds,
                   int max_iterations, ceres::Solver::Summary& summary);

// Which limit of `bounds` each of the first `parameters` entries of the solved theta ended on (within 1e-3 in ln
// units, 0.1 %): such a parameter is reported as that limit, not as value +- sigma (the data do not place it inside
// the range, so its curvature-based sigma means nothing), by the Allan fit and the GMWM alike.
[[nodiscard]] std::vector<RangeLimit> limits_reached(const double* theta, int parameters, const detail::Bounds& bounds);

// One warning per parameter of `model` on a limit, naming it, the limit and what that means for the output.
[[nodiscard]] std::vector<std::string> limit_warnings(const NoiseModel& model);

}  // namespace imutk::noise
