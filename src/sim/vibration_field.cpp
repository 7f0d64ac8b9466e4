#include "imutk/sim/vibration_field.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <Eigen/Dense>
#include <limits>

#include "imutk/core/error.hpp"

namespace imutk::sim {
namespace {

using Point = std::array<double, 2>;

double distance2(const Point& a, const Point& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
}

double cross_z(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Convex hull, counter-clockwise, by Andrew's monotone chain; collinear points dropped.
std::vector<Point> convex_hull(std::vector<Point> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Point> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross_z(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross_z(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// The fit for one pair of hyperparameters, and its restricted log marginal likelihood.
struct Fit {
  double reml = -std::numeric_limits<double>::infinity();
  double mean = 0.0, mean_information = 0.0;
  Eigen::MatrixXd inverse;
};

Fit fit(const std::vector<FieldSample>& s, const Eigen::VectorXd& y, double length, double signal_sd) {
  const Eigen::Index n = y.size();
  Eigen::MatrixXd K(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      K(i, j) = signal_sd * signal_sd *
                    std::exp(-distance2(s[std::size_t(i)].position, s[std::size_t(j)].position) / (2 * length * length)) +
                (i == j ? s[std::size_t(i)].log_variance : 0.0);
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  Fit f;
  if (llt.info() != Eigen::Success) return f;
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd a = llt.solve(one), b = llt.solve(y);
  f.mean_information = one.dot(a);
  f.mean = one.dot(b) / f.mean_information;
  const Eigen::VectorXd r = y - f.mean * one;
  const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  f.reml = -0.5 * (r.dot(llt.solve(r)) + log_det + std::log(f.mean_information));
  f.inverse = llt.solve(Eigen::MatrixXd::Identity(n, n));
  return f;
}

}  // namespace

// One function: the data checked, then the hyperparameters' grid search and the fitted quantities kept for
// prediction, in the order the prediction needs them.
VibrationField::VibrationField(std::vector<FieldSample> samples, double confidence)
    : samples_(std::move(samples)), confidence_(confidence) {
  if (samples_.size() < 2) throw InputError("the vibration field needs at least two placements with a position");
  if (!(confidence > 0.0 && confidence < 1.0)) throw UsageError("vibration field: confidence must be in (0, 1)");
  z_ = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
  const Eigen::Index n = static_cast<Eigen::Index>(samples_.size());
  Eigen::VectorXd y(n);
  double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    FieldSample& s = samples_[std::size_t(i)];
    if (!(s.std_deg > 0.0) || !std::isfinite(s.std_deg) || !std::isfinite(s.position[0]) ||
        !std::isfinite(s.position[1]) || !(s.log_variance >= 0.0) || !std::isfinite(s.log_variance))
      throw InputError("placement " + s.name + ": its std, position and spread must be finite, the std positive");
    // A floor on the noise keeps K positive definite when two placements share a position.
    s.log_variance = std::max(s.log_variance, 1e-6);
    y[i] = std::log(s.std_deg);
    for (Eigen::Index j = 0; j < i; ++j) {
      const double d = std::sqrt(distance2(s.position, samples_[std::size_t(j)].position));
      if (d > 0.0) shortest = std::min(shortest, d);
      longest = std::max(longest, d);
    }
  }
  if (!(longest > 0.0)) throw InputError("the vibration field needs placements at two or more different positions");
  const double spread = std::max((y.array() - y.mean()).square().sum() / double(n), 1e-4);
  // Length scales from a fifth of the closest pair to five times the farthest; signal variances 1/100 to 100 times
  // the measurements' spread: beyond either end the likelihood is flat for a handful of points.
  Fit best;
  for (int a = 0; a <= 40; ++a) {
    const double length = 0.2 * shortest * std::pow(25.0 * longest / shortest, a / 40.0);
    for (int b = 0; b <= 40; ++b) {
      const double signal_sd = std::sqrt(spread * std::pow(10.0, -2.0 + b / 10.0));
      Fit f = fit(samples_, y, length, signal_sd);
      if (f.reml > best.reml) {
        best = std::move(f);
        length_ = length;
        signal_sd_ = signal_sd;
      }
    }
  }
  if (!std::isfinite(best.reml)) throw ComputationError("vibration field: no covariance could be factorised");
  mean_ = best.mean;
  mean_information_ = best.mean_information;
  const Eigen::VectorXd w = best.inverse * (y - mean_ * Eigen::VectorXd::Ones(n));
  const Eigen::VectorXd a = best.inverse * Eigen::VectorXd::Ones(n);
  weights_.assign(w.data(), w.data() + n);
  inverse_one_.assign(a.data(), a.data() + n);
  std::vector<Point> points;
  for (const FieldSample& s : samples_) points.push_back(s.position);
  hull_ = convex_hull(points);
  inverse_.resize(std::size_t(n * n));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) inverse_[std::size_t(i * n + j)] = best.inverse(i, j);
}

double VibrationField::kernel(const Point& a, const Point& b) const {
  return signal_sd_ * signal_sd_ * std::exp(-distance2(a, b) / (2 * length_ * length_));
}

std::vector<double> VibrationField::cross(const Point& p) const {
  std::vector<double> k;
  for (const FieldSample& s : samples_) k.push_back(kernel(p, s.position));
  return k;
}

// Universal kriging's posterior covariance: the GP's, plus the constant mean's uncertainty carried to both points.
double VibrationField::covariance(const Point& a, const Point& b) const {
  const std::vector<double> ka = cross(a), kb = cross(b);
  const std::size_t n = samples_.size();
  double quadratic = 0.0, ua = 1.0, ub = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    ua -= inverse_one_[i] * ka[i];
    ub -= inverse_one_[i] * kb[i];
    for (std::size_t j = 0; j < n; ++j) quadratic += ka[i] * inverse_[i * n + j] * kb[j];
  }
  return kernel(a, b) - quadratic + ua * ub / mean_information_;
}

bool VibrationField::inside_hull(const Point& p) const {
  const std::vector<Point>& hull = hull_;
  const double tolerance = 1e-9;
  if (hull.size() < 3) {  // the measured positions lie on a line: only the segment between them is interpolated
    const Point& a = hull.front();
    const Point& b = hull.back();
    const double length2 = distance2(a, b);
    const double t = length2 > 0 ? ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / length2 : 0.0;
    if (t < -tolerance || t > 1 + tolerance) return false;
    return std::abs(cross_z(a, b, p)) <= tolerance * std::max(1.0, std::sqrt(length2));
  }
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (cross_z(hull[i], hull[(i + 1) % hull.size()], p) < -tolerance) return false;
  return true;
}

FieldPrediction VibrationField::at(const Point& p) const {
  const std::vector<double> k = cross(p);
  double log_std = mean_;
  for (std::size_t i = 0; i < k.size(); ++i) log_std += k[i] * weights_[i];
  FieldPrediction out;
  out.log_sd = std::sqrt(std::max(0.0, covariance(p, p)));
  out.std_deg = std::exp(log_std);
  out.interval = {std::exp(log_std - z_ * out.log_sd), std::exp(log_std + z_ * out.log_sd)};
  out.extrapolated = !inside_hull(p);
  return out;
}

Estimate VibrationField::log_ratio(const Point& a, const Point& b) const {
  const double variance = covariance(a, a) + covariance(b, b) - 2.0 * covariance(a, b);
  return {std::log(at(a).std_deg / at(b).std_deg), std::sqrt(std::max(0.0, variance)), "log(std ratio)"};
}

double VibrationField::mean_std_deg() const noexcept { return std::exp(mean_); }

}  // namespace imutk::sim
