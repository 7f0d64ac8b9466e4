#pragma once
// The fitted model in parameter space: theta holds ln(value) of each term's parameters in Term order (GM, GM2: ln
// sigma, ln correlation time; LP: ln of the filter's time constant), its Allan variance, the bounds that keep every term
// finite, and the start values.
#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "fit_points.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise::detail {

// Lawson-Hanson non-negative least squares min |a x - b|, x >= 0 (also the GMWM's start values, gmwm.cpp).
Eigen::VectorXd non_negative_least_squares(Eigen::MatrixXd a, const Eigen::VectorXd& b);

struct Layout {
  std::vector<Term> terms;    // in Term order
  std::vector<double> lines;  // frequencies [Hz] of the sinusoids, whose ln amplitudes follow the terms' theta
  double tau0 = 0.0;          // sample interval [s], for a filter and the sinusoids

  [[nodiscard]] static int width(Term term) { return static_cast<int>(info(term).parameters.size()); }
  [[nodiscard]] int parameters() const;
  [[nodiscard]] int offset(Term term) const;  // index of the term's first parameter, -1 when absent
  [[nodiscard]] bool contains(Term term) const { return offset(term) >= 0; }
  [[nodiscard]] bool has_role(FitRole role) const;
  // A correlated term's grid slot: 1 for the second correlated term of the layout (the longer time), else 0.
  [[nodiscard]] int correlated_slot(Term term) const;
};

// The sum of the layout's terms (their entries' fit_variance); a filter adds nothing of its own but shapes the term
// it filters.
template <typename T>
T model_variance(const Layout& layout, const T* theta, double tau) {
  FitVarianceContext<T> context{layout.tau0, nullptr};
  int k = 0;
  for (Term term : layout.terms) {
    if (info(term).role == FitRole::filter) context.filter_theta = theta + k;
    k += Layout::width(term);
  }
  T sum(0.0);
  k = 0;
  for (Term term : layout.terms) {
    if (info(term).variance) sum += fit_variance(term, theta + k, tau, context);
    k += Layout::width(term);
  }
  using std::exp;
  for (double frequency : layout.lines) {
    sum += sinusoid_variance(exp(2.0 * theta[k]), frequency, tau, layout.tau0);
    ++k;
  }
  return sum;
}

// Bounds of theta: at its lower bound a term contributes at most 1e-8 of the curve anywhere in the fit range (so it
// has vanished), at its upper bound 1e6 times the curve somewhere; a correlation time stays within a factor of two
// of the fitted taus, where it is identifiable, and above 20 tau0 (shorter ones are the filter's); the filter's time
// constant lies in [tau0/20, 20 tau0].
struct Bounds {
  std::vector<double> lower, upper;
};
Bounds make_bounds(const std::vector<Point>& points, const Layout& layout);

// Whether sinusoid `line` (index into layout.lines) has left the curve (amplitude under 1e-4 of it at every tau).
bool line_vanished(const Layout& layout, const Bounds& bounds, const std::vector<double>& theta, std::size_t line);

// Whether the parameter at `offset` of `term` has left the curve: an amplitude under 1e-4 of the curve at every tau,
// or a filter time constant under tau0/10 (its effect on the first tau is then below 1e-4).
bool vanished(const Layout& layout, const Bounds& bounds, const std::vector<double>& theta, Term term);

// Start values: weighted non-negative least squares on the AVAR (linear in the squared amplitudes) with the
// correlation times and the filter time constant scanned on grids.
std::vector<double> start_values(const std::vector<Point>& points, const Layout& layout, const Bounds& bounds);

}  // namespace imutk::noise::detail
