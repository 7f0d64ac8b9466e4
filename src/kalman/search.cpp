#include "imutk/kalman/search.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "imutk/core/error.hpp"

namespace imutk::kalman {
namespace {

// The replay's RMS angle error after `skip` samples, without keeping the series (the search runs it many times).
template <typename Real>
double rms_error(const std::vector<double>& gyro, const std::vector<double>& angle, const std::vector<double>& truth,
                 double dt, const FilterConstants<double>& constants, std::size_t skip) {
  if (gyro.empty() || gyro.size() != angle.size() || skip >= gyro.size())
    throw UsageError("the search needs equal, non-empty series longer than the skipped transient");
  AngleFilter<Real> filter({static_cast<Real>(constants.q_angle), static_cast<Real>(constants.q_bias),
                            static_cast<Real>(constants.r_measure)});
  filter.set_angle(static_cast<Real>(angle.front()));
  const Real step = static_cast<Real>(dt);
  double sum_squares = 0.0;
  for (std::size_t i = 0; i < gyro.size(); ++i) {
    const double e = static_cast<double>(filter.update(static_cast<Real>(angle[i]), static_cast<Real>(gyro[i]), step)) -
                     truth[i];
    if (i >= skip) sum_squares += e * e;
  }
  return std::sqrt(sum_squares / static_cast<double>(gyro.size() - skip));
}

}  // namespace

// One function: the Nelder-Mead simplex steps in sequence, with the cost and its bookkeeping beside them.
SearchSummary search_constants(const std::vector<double>& gyro_dps, const std::vector<double>& accel_angle_deg,
                               const std::vector<double>& truth_deg, double dt, const FilterConstants<double>& start,
                               const SearchOptions& options) {
  if (truth_deg.size() != gyro_dps.size()) throw UsageError("truth and gyro series differ in length");
  if (!(start.q_angle > 0.0 && start.q_bias > 0.0 && start.r_measure > 0.0))
    throw UsageError("the search needs positive starting constants");
  SearchSummary summary;
  summary.start = start;
  const double r = start.r_measure;
  using Point = std::array<double, 2>;  // ln(Q_angle / R), ln(Q_bias / R)
  const auto constants_at = [&](const Point& p) {
    return FilterConstants<double>{r * std::exp(p[0]), r * std::exp(p[1]), r};
  };
  const auto cost = [&](const Point& p) {
    ++summary.evaluations;
    report_progress(options.progress, static_cast<double>(summary.evaluations) / options.max_evaluations, "search");
    return options.precision == Precision::float32
               ? rms_error<float>(gyro_dps, accel_angle_deg, truth_deg, dt, constants_at(p), options.skip)
               : rms_error<double>(gyro_dps, accel_angle_deg, truth_deg, dt, constants_at(p), options.skip);
  };

  std::array<Point, 3> simplex{};
  simplex[0] = {std::log(start.q_angle / r), std::log(start.q_bias / r)};
  simplex[1] = {simplex[0][0] + options.initial_step, simplex[0][1]};
  simplex[2] = {simplex[0][0], simplex[0][1] + options.initial_step};
  std::array<double, 3> value{};
  for (int i = 0; i < 3; ++i) value[i] = cost(simplex[i]);
  summary.start_rms = value[0];

  const auto combine = [](const Point& a, const Point& b, double t) {  // a + t (b - a)
    return Point{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
  };
  while (summary.evaluations < options.max_evaluations) {
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return value[a] < value[b]; });
    const int best = order[0], middle = order[1], worst = order[2];
    double span = 0.0;
    for (int i : {middle, worst})
      span = std::max({span, std::abs(simplex[i][0] - simplex[best][0]), std::abs(simplex[i][1] - simplex[best][1])});
    if (span < options.tolerance) {
      summary.converged = true;
      break;
    }
    const Point centroid = combine(simplex[best], simplex[middle], 0.5);
    const Point reflected = combine(centroid, simplex[worst], -1.0);
    const double f_reflected = cost(reflected);
    if (f_reflected < value[best]) {
      const Point expanded = combine(centroid, simplex[worst], -2.0);
      const double f_expanded = cost(expanded);
      if (f_expanded < f_reflected) {
        simplex[worst] = expanded;
        value[worst] = f_expanded;
      } else {
        simplex[worst] = reflected;
        value[worst] = f_reflected;
      }
      continue;
    }
    if (f_reflected < value[middle]) {
      simplex[worst] = reflected;
      value[worst] = f_reflected;
      continue;
    }
    const bool outside = f_reflected < value[worst];
    const Point contracted = combine(centroid, outside ? reflected : simplex[worst], 0.5);
    const double f_contracted = cost(contracted);
    if (f_contracted < (outside ? f_reflected : value[worst])) {
      simplex[worst] = contracted;
      value[worst] = f_contracted;
      continue;
    }
    for (int i : {middle, worst}) {  // shrink towards the best vertex
      simplex[i] = combine(simplex[best], simplex[i], 0.5);
      value[i] = cost(simplex[i]);
    }
  }
  const int best = static_cast<int>(std::min_element(value.begin(), value.end()) - value.begin());
  summary.best = constants_at(simplex[best]);
  summary.best_rms = value[best];
  return summary;
}

}  // namespace imutk::kalman
