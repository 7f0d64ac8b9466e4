#include "imutk/noise/slope.hpp"

#include <boost/math/special_functions/trigamma.hpp>
#include <cmath>
#include <limits>
#include <optional>

#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

// 1-sigma of ln(dev) at a point, from the chi-squared distribution with the point's edf that also gives its bounds
// (var ln(s^2) = psi'(edf/2), so var ln(s) = psi'(edf/2)/4), which does not depend on the confidence level the
// bounds were drawn at; half the log width of the bounds when there is no edf.
double log_sigma(const allan::AllanPoint& p) {
  if (p.edf > 0.0 && std::isfinite(p.edf)) return 0.5 * std::sqrt(boost::math::trigamma(p.edf / 2.0));
  if (p.lo > 0.0 && p.hi > p.lo) return 0.5 * std::log(p.hi / p.lo);
  return std::numeric_limits<double>::infinity();
}

struct LocalSlope {
  double slope = 0.0;
  double sigma = 0.0;
};

LocalSlope local_slope(const std::vector<allan::AllanPoint>& points, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1;
  const std::size_t b = i + 1 == points.size() ? i : i + 1;
  const double span = std::log(points[b].tau / points[a].tau);
  const double sa = log_sigma(points[a]), sb = log_sigma(points[b]);
  return {std::log(points[b].dev / points[a].dev) / span, std::sqrt(sa * sa + sb * sb) / span};
}

}  // namespace

// One function: each term read from the one list of local slopes in turn, so the readings stay comparable.
SlopeResult slope_method(const allan::AllanCurve& curve, const SlopeOptions& options) {
  if (curve.deviation != allan::Deviation::adev && curve.deviation != allan::Deviation::oadev)
    throw UsageError("the slope method needs an adev or oadev curve, not " + allan::to_string(curve.deviation));
  SlopeResult result;
  result.model.channel = curve.channel;
  result.model.units = curve.units;

  std::vector<allan::AllanPoint> points;
  for (const allan::AllanPoint& p : curve.points)
    if (p.dev > 0.0 && std::isfinite(p.dev) && p.tau > 0.0) points.push_back(p);
  if (points.size() < 3) {
    result.notes.push_back("fewer than 3 Allan points: no slopes to read");
    return result;
  }
  std::vector<LocalSlope> slopes;
  for (std::size_t i = 0; i < points.size(); ++i) slopes.push_back(local_slope(points, i));

  // The terms read on their lines (entries with a slope line), in table order.
  for (const TermInfo& entry : term_table()) {
    if (!entry.slope_line) continue;
    const SlopeLine& line = *entry.slope_line;
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (slopes[i].sigma > options.max_slope_sigma) continue;
      if (!best || std::abs(slopes[i].slope - line.slope) < std::abs(slopes[*best].slope - line.slope)) best = i;
    }
    const std::string name(entry.name);
    if (!best || std::abs(slopes[*best].slope - line.slope) > options.tolerance) {
      result.notes.push_back(name + ": no point with a local slope within " + std::to_string(options.tolerance) +
                             " of " + std::to_string(line.slope));
      continue;
    }
    const allan::AllanPoint& p = points[*best];
    const double read_dev = p.dev * std::pow(line.read_tau / p.tau, line.slope);
    const double value = read_dev;  // the line's deviation at read_tau is the value (slope.hpp)
    result.model.set(entry.id, {Estimate{value, value * log_sigma(p), native_units(entry.id, curve.units)}});
    result.readings.push_back({entry.id, p.tau, p.dev, slopes[*best].slope, line.read_tau, read_dev});
  }

  // The flat terms read at the curve's minimum (B).
  std::size_t minimum = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].dev < points[minimum].dev) minimum = i;
  const double one = 1.0;
  for (const TermInfo& entry : term_table()) {
    if (!entry.slope_at_minimum) continue;
    if (minimum == 0 || minimum + 1 == points.size()) {
      result.notes.push_back(std::string(entry.name) + ": the smallest deviation is at the " +
                             (minimum == 0 ? "shortest" : "longest") + " tau, so the curve shows no flat minimum");
    } else if (std::abs(slopes[minimum].slope) > options.tolerance) {
      result.notes.push_back(std::string(entry.name) + ": the local slope at the minimum is not flat");
    } else {
      const allan::AllanPoint& p = points[minimum];
      const double value = p.dev / std::sqrt(entry.variance(&one, p.tau, {}));  // B: min / 0.664
      result.model.set(entry.id, {Estimate{value, value * log_sigma(p), native_units(entry.id, curve.units)}});
      result.readings.push_back({entry.id, p.tau, p.dev, slopes[minimum].slope, p.tau, p.dev});
    }
  }
  return result;
}

}  // namespace imutk::noise
