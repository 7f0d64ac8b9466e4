#pragma once
// Confidence intervals of the Allan family, as Stable32 computes them, given the noise type at each tau
// (noise_id.hpp, included here for the callers that need both):
//  - equivalent degrees of freedom: C. A. Greenhall and W. J. Riley, "Uncertainty of stability variances based
//    on finite differences", 35th PTTI (2003); TOTDEV: the approximation of NIST SP 1065 (Riley 2008);
//  - chi-squared bounds (SP 1065, section 5.3).
// alpha is the exponent of the rate (frequency) spectrum S_y(f) ~ f^alpha: +2 white PM (quantization), +1 flicker
// PM, 0 white FM (angle random walk), -1 flicker FM (bias instability), -2 random-walk FM (rate random walk).
#include <cstddef>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/noise_id.hpp"
#include "imutk/core/vocabulary.hpp"

namespace imutk::allan {

// Greenhall-Riley difference order d and estimator factors of each deviation.
struct EstimatorShape {
  int d = 2;          // 2 Allan and modified Allan, 3 Hadamard
  bool modified = false;    // F = 1 (MDEV, TDEV) instead of F = m
  bool overlapping = true;  // S = m instead of S = 1
};
[[nodiscard]] EstimatorShape estimator_shape(Deviation deviation) noexcept;

// Greenhall-Riley (2003) edf for a variance of difference order d at averaging factor m on N phase samples.
// Requires alpha + 2d > 1 (throws UsageError otherwise).
[[nodiscard]] double greenhall_edf(int alpha, int d, long m, std::size_t phase_samples, bool modified,
                                   bool overlapping);

// SP 1065's TOTDEV edf, b * T/tau - c with T = (N - 1) tau0 (white FM b = 1.50, c = 0; flicker FM 1.17, 0.22;
// random-walk FM 0.93, 0.36). Phase noise (alpha = +1, +2) is outside that table: it gets the white FM value,
// a lower bound on the true edf there (the total estimator only gains over OADEV as noise whitens).
[[nodiscard]] double totdev_edf(int alpha, long m, std::size_t phase_samples);

// The edf of one deviation point: greenhall_edf with the estimator's shape, or totdev_edf.
[[nodiscard]] double equivalent_dof(Deviation deviation, int alpha, long m, std::size_t phase_samples);

// sigma_lo = sigma sqrt(edf / chi2(1 - p; edf)), sigma_hi = sigma sqrt(edf / chi2(p; edf)), p = (1 - confidence)/2.
[[nodiscard]] Interval chi_squared_bounds(double deviation, double edf, double confidence);

}  // namespace imutk::allan
