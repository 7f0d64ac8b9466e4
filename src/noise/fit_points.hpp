#pragma once
// The Allan points a noise fit works on, and the whitening of their correlation (fit.hpp explains both).
#include <Eigen/Dense>

#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/noise/fit.hpp"

namespace imutk::noise::detail {

// One Allan point prepared for the log-space residual.
struct Point {
  double tau = 0.0;
  double avar = 0.0;    // dev^2
  double target = 0.0;  // ln(avar) - psi(nu/2) - ln(2/nu): unbiased for ln(true AVAR)
  double weight = 0.0;  // 1 / sqrt(psi'(nu/2))
  double edf = 0.0;
};

// The usable points of the curve inside [tau_min, tau_max], ascending in tau.
std::vector<Point> prepare(const allan::AllanCurve& curve, std::optional<double> tau_min, std::optional<double> tau_max);

// L^-1 of the correlation matrix rho_ij = c^|log2(tau_i / tau_j)|; throws ComputationError when it is not positive
// definite.
Eigen::MatrixXd whitening_matrix(const std::vector<Point>& points, double octave_correlation);

}  // namespace imutk::noise::detail
