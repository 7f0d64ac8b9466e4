#pragma once
// What the GMWM studies (gmwm_study_test, gmwm_bootstrap_study_test) share: the Allan fit they set beside the GMWM on
// the same log, and the median of a study's relative errors.
#include <algorithm>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/fit.hpp"

namespace imutk::noise::study_support {

// The default Allan fit of the log's octave OADEV curve with exactly `terms` (none eliminated, so every parameter
// of the model is there to count).
inline NoiseModel allan_fit(const std::vector<double>& y, double rate, TermSet terms) {
  const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, y.size() + 1);
  const std::vector<long> factors = allan::averaging_factors("octave", rate, max_m, y.size());
  const allan::AllanCurve curve = allan::compute(y, rate, allan::DataType::rate, allan::Deviation::oadev, factors);
  FitOptions options = FitOptions::real_sensor();
  options.terms = terms;
  options.eliminate = false;
  return fit(curve, options).model;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace imutk::noise::study_support
