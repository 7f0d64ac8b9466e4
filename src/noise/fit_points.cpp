#include "fit_points.hpp"

#include <algorithm>
#include <boost/math/special_functions/digamma.hpp>
#include <boost/math/special_functions/trigamma.hpp>
#include <cmath>

#include "imutk/core/error.hpp"

namespace imutk::noise::detail {

std::vector<Point> prepare(const allan::AllanCurve& curve, std::optional<double> tau_min, std::optional<double> tau_max) {
  std::vector<Point> points;
  for (const allan::AllanPoint& p : curve.points) {
    if (tau_min && p.tau < *tau_min * (1 - 1e-12)) continue;
    if (tau_max && p.tau > *tau_max * (1 + 1e-12)) continue;
    if (!(p.dev > 0.0) || !std::isfinite(p.dev) || !(p.edf > 0.0) || !std::isfinite(p.edf) || !(p.tau > 0.0)) continue;
    Point point;
    point.tau = p.tau;
    point.avar = p.dev * p.dev;
    point.edf = p.edf;
    const double half = p.edf / 2.0;
    point.target = std::log(point.avar) - boost::math::digamma(half) - std::log(2.0 / p.edf);
    point.weight = 1.0 / std::sqrt(boost::math::trigamma(half));
    points.push_back(point);
  }
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.tau < b.tau; });
  return points;
}

Eigen::MatrixXd whitening_matrix(const std::vector<Point>& points, double octave_correlation) {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd correlation(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      correlation(i, j) = std::pow(octave_correlation, std::abs(std::log2(points[i].tau / points[j].tau)));
  const Eigen::LLT<Eigen::MatrixXd> llt(correlation);
  if (llt.info() != Eigen::Success) throw ComputationError("noise fit: the points' correlation matrix is not positive definite");
  const Eigen::MatrixXd lower = llt.matrixL();
  return lower.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n, n));
}

}  // namespace imutk::noise::detail
