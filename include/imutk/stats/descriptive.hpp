#pragma once
// Location and spread of one series.
#include <cstddef>
#include <span>

namespace imutk::stats {

struct Descriptive {
  std::size_t n = 0;
  double mean = 0.0;
  double std = 0.0;             // sample standard deviation (n - 1 in the denominator)
  double rms_about_mean = 0.0;  // sqrt(mean((x - mean)^2)), n in the denominator
  double min = 0.0;
  double max = 0.0;
};

// Two-pass (mean first, then squared deviations) for accuracy. Throws InputError for fewer than two values.
Descriptive describe(std::span<const double> values);

// Sample mean and sample standard deviation of a handful of values (per-recording figures of a group).
double mean_of(std::span<const double> values);
double sample_variance_of(std::span<const double> values);  // n - 1 in the denominator
double sample_std_of(std::span<const double> values);

}  // namespace imutk::stats
