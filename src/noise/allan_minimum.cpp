#include "imutk/noise/allan_minimum.hpp"

#include <cmath>

#include "imutk/core/number_format.hpp"

namespace imutk::noise {
namespace {

// Non-overlapping averages of m samples in the log, from the estimator's term count n.
double averages(const allan::AllanCurve& curve, const allan::AllanPoint& p) {
  const double m = static_cast<double>(p.m), n = static_cast<double>(p.n);
  if (curve.deviation == allan::Deviation::adev) return n + 1.0;  // n = N/m - 1 second differences
  return (n + 2.0 * m - 1.0) / m;                                  // overlapping: n = N - 2m + 1
}

}  // namespace

std::optional<AllanMinimum> allan_minimum(const allan::AllanCurve& curve, double min_averages) {
  std::optional<AllanMinimum> best;
  for (const allan::AllanPoint& p : curve.points) {
    const double count = averages(curve, p);
    if (!(p.dev > 0.0) || !std::isfinite(p.dev) || count < min_averages) continue;
    if (!best || p.dev < best->value) best = AllanMinimum{p.dev, p.tau, p.lo, p.hi, count, curve.units, ""};
  }
  if (best)
    best->rule = "smallest " + allan::to_string(curve.deviation) + " among taus with at least " +
                 format_number(min_averages) + " non-overlapping averages";
  return best;
}

}  // namespace imutk::noise
