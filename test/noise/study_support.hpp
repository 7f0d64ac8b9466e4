#pragma once
// What the GMWM studies (gmwm_study_test, gmwm_bootstrap_study_test, gmwm_lowpass_study_test,
// gmwm_flicker_study_test) share: the Allan fit they set beside the GMWM on the same log, the count of one
// parameter's estimates over the seeds, and the median of a study's relative errors.
#include <algorithm>
#include <cstddef>
#include <string>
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

// A parameter's name in a study's table: its term, then the parameter's label after the first ("GM tau_c").
inline std::string parameter_name(Term term, std::size_t parameter) {
  std::string name(to_string(term));  // appended, not "a" + b: GCC 12's -Wrestrict misreads that
  if (parameter) name.append(" ").append(info(term).parameters[parameter].label);
  return name;
}

// One parameter's estimates over a study's seeds: how many had it, how many ended on a limit of the fit's range,
// how many were reported as value +- sigma, and every estimate's error relative to the truth.
struct Tally {
  int present = 0, at_limit = 0, reported = 0;
  std::vector<double> relative;  // estimate / truth - 1, value +- sigma and limits alike
};

// Counts `estimate` of a parameter whose true value is `truth`; true when it is reported as value +- sigma (not on
// a limit), which is when the caller counts whether its interval covers the truth.
inline bool tally(Tally& tally, const Estimate& estimate, double truth) {
  ++tally.present;
  tally.relative.push_back(estimate.value / truth - 1.0);
  if (estimate.limit != RangeLimit::none) {
    ++tally.at_limit;
    return false;
  }
  ++tally.reported;
  return true;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace imutk::noise::study_support
