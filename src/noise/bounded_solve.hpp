#pragma once
// One Ceres solve of a box-bounded noise fit, with the settings the Allan-curve fit and the GMWM share.
#include <ceres/ceres.h>

#include "fit_model.hpp"

namespace imutk::noise {

// Bounds the first `parameters` entries of theta by `bounds` and solves: dense QR (a handful of parameters),
// tolerances below the digits the outputs print, silent, one thread (the callers run channels in parallel).
void solve_bounded(ceres::Problem& problem, double* theta, int parameters, const detail::Bounds& bounds,
                   int max_iterations, ceres::Solver::Summary& summary);

}  // namespace imutk::noise
