#pragma once
// The pooled standard deviation of several recordings and its chi-squared confidence interval.
#include <cstddef>
#include <span>

#include "imutk/core/vocabulary.hpp"

namespace imutk::stats {

using imutk::Interval;

struct PooledStd {
  double value = 0.0;   // sqrt(sum (n_i - 1) s_i^2 / sum (n_i - 1))
  double dof = 0.0;     // sum (n_i - 1)
  Interval ci;          // sqrt(dof s^2 / chi2_{1-a/2}(dof)) .. sqrt(dof s^2 / chi2_{a/2}(dof))
};

// stds[i] is recording i's sample std over counts[i] samples. The chi-squared interval treats every sample as
// independent, so for autocorrelated recordings it is far too narrow; compare it with the bootstrap interval.
// Throws UsageError for mismatched sizes, a confidence outside (0, 1) or fewer than two degrees of freedom.
PooledStd pooled_std(std::span<const double> stds, std::span<const std::size_t> counts, double confidence);

// Two-sided chi-squared interval for a standard deviation s with `dof` degrees of freedom.
Interval chi_squared_std_interval(double s, double dof, double confidence);

}  // namespace imutk::stats
