#include "imutk/noise/upper_bound.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

namespace imutk::noise {

std::optional<UpperBound> term_upper_bound(const allan::AllanCurve& curve, Term term, double level) {
  std::optional<UpperBound> best;
  for (const allan::AllanPoint& p : curve.points) {
    if (!(p.dev > 0.0) || !(p.edf > 0.0) || !std::isfinite(p.edf)) continue;
    const double lower_quantile = boost::math::quantile(boost::math::chi_squared(p.edf), 1.0 - level);
    const double upper_avar = p.dev * p.dev * p.edf / lower_quantile;
    const double value = std::sqrt(upper_avar / term_variance(term, 1.0, p.tau));
    if (!best || value < best->value) best = UpperBound{value, p.tau, level, native_units(term, curve.units)};
  }
  return best;
}

}  // namespace imutk::noise
