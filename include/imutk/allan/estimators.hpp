#pragma once
// The seven variance estimators of NIST SP 1065 on phase samples x[0..N) at averaging factor m, tau = m * tau0.
// Each returns the variance (TDEV: the time variance sigma_x^2, in phase units squared) and the number of terms
// n, counted as Stable32 counts them. ADEV, OADEV, HDEV and OHDEV make one pass over the phase array per tau;
// MDEV and TDEV a running (cumulative) sum of phase second differences, O(N) per tau; TOTDEV reflects the
// phase at both ends (SP 1065, the doubly reflected total variance) without building the extended array.
#include <cstddef>
#include <span>
#include <vector>

#include "imutk/allan/deviation.hpp"

namespace imutk::allan {

// One estimator's variance at one tau and the number of terms it averages (not an imutk::Estimate: no sigma,
// no units; the confidence interval comes from n and the noise type, in allan/confidence.hpp).
struct VarianceAtTau {
  double variance = 0.0;
  long n = 0;  // number of terms in the sum
};

// Largest averaging factor the estimator can compute on N phase samples (0 when none):
// ADEV, OADEV, TOTDEV (N-1)/2; MDEV, TDEV N/3; HDEV, OHDEV (N-1)/3.
[[nodiscard]] long max_averaging_factor(Deviation deviation, std::size_t phase_samples) noexcept;

// Requires 1 <= m <= max_averaging_factor(deviation, phase.size()) (checked by the caller).
[[nodiscard]] VarianceAtTau estimate(Deviation deviation, std::span<const double> phase, long m, double tau0);

// The same at several factors; factors outside 1 .. max_averaging_factor give n = 0. OADEV does all factors up to a
// cache block in one sweep over the phase, so the array is read from memory once for those instead of once per tau.
[[nodiscard]] std::vector<VarianceAtTau> estimate(Deviation deviation, std::span<const double> phase,
                                             std::span<const long> factors, double tau0);

// The individual kernels, for benchmarks and tests.
[[nodiscard]] VarianceAtTau adev_kernel(std::span<const double> x, long m, double tau0);
[[nodiscard]] VarianceAtTau oadev_kernel(std::span<const double> x, long m, double tau0);
[[nodiscard]] std::vector<VarianceAtTau> oadev_kernel(std::span<const double> x, std::span<const long> factors,
                                                 double tau0);
[[nodiscard]] VarianceAtTau mdev_kernel(std::span<const double> x, long m, double tau0);
[[nodiscard]] VarianceAtTau tdev_kernel(std::span<const double> x, long m, double tau0);
[[nodiscard]] VarianceAtTau hdev_kernel(std::span<const double> x, long m, double tau0);
[[nodiscard]] VarianceAtTau ohdev_kernel(std::span<const double> x, long m, double tau0);
[[nodiscard]] VarianceAtTau totdev_kernel(std::span<const double> x, long m, double tau0);

}  // namespace imutk::allan
