#pragma once
// One-sided upper bounds on a term the fit could not resolve (a 3-hour log rarely shows K's +1/2 slope). A term
// alone can never exceed the whole curve: term(tau; value) <= AVAR(tau) at every tau, so with each point's
// one-sided upper confidence limit of AVAR, AVAR * edf / chi2_{1-level}(edf), the largest value the data allow is
//   min over taus of sqrt(upper AVAR(tau) / term(tau; 1)).
// It is conservative (the other terms are ignored) and is what Kalibr-style files get when the term is absent.
#include <optional>
#include <string>

#include "imutk/allan/deviation.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

struct UpperBound {
  double value = 0.0;  // in the term's native units
  double tau = 0.0;    // where the bound is tightest [s]
  double level = 0.95;
  std::string units;
};

// For a power-law term (Q, N, B, K, R); nullopt when no point has dev > 0 and edf > 0.
[[nodiscard]] std::optional<UpperBound> term_upper_bound(const allan::AllanCurve& curve, Term term,
                                                         double level = 0.95);

}  // namespace imutk::noise
