#include "imutk/stats/descriptive.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "imutk/core/error.hpp"

namespace imutk::stats {

double mean_of(std::span<const double> values) {
  if (values.empty()) throw InputError("mean of no values");
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double sample_variance_of(std::span<const double> values) {
  if (values.size() < 2) throw InputError("a variance needs at least two values");
  const double mean = mean_of(values);
  double squares = 0.0;
  for (const double x : values) squares += (x - mean) * (x - mean);
  return squares / static_cast<double>(values.size() - 1);
}

double sample_std_of(std::span<const double> values) {
  if (values.size() < 2) throw InputError("a standard deviation needs at least two values");
  return std::sqrt(sample_variance_of(values));
}

Descriptive describe(std::span<const double> values) {
  if (values.size() < 2) throw InputError("a series needs at least two values, got " + std::to_string(values.size()));
  Descriptive out;
  out.n = values.size();
  out.mean = mean_of(values);
  double squares = 0.0;
  for (const double x : values) squares += (x - out.mean) * (x - out.mean);
  const auto n = static_cast<double>(out.n);
  out.std = std::sqrt(squares / (n - 1.0));
  out.rms_about_mean = std::sqrt(squares / n);
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  out.min = *lo;
  out.max = *hi;
  return out;
}

}  // namespace imutk::stats
