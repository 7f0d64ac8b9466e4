#include "fit_model.hpp"

#include <algorithm>
#include <limits>

namespace imutk::noise::detail {
namespace {

constexpr double vanished_fraction = 1e-8;  // at the lower bound: at most this fraction of the curve anywhere
constexpr double dominant_multiple = 1e6;   // at the upper bound: at least this multiple of the curve somewhere
constexpr double gauss_markov_peak = 0.3820;  // max over x of gauss_markov_shape(x), at x = 1.89
constexpr double fastest_filter = 1.0 / 20.0, slowest_filter = 20.0;  // time constant / tau0

// A Gauss-Markov process with a correlation time in the filter's range is low-passed white noise: it would take the
// white noise N's share (N^2 = 2 sigma^2 T at long taus) and leave N wrong. So correlation times start where the
// filter's end, and short correlations are the filter's (LP) to describe.
double shortest_correlation(const std::vector<Point>& points, double tau0) {
  return std::min(std::max(points.front().tau / 2.0, slowest_filter * tau0), points.back().tau);
}

double min_avar(const std::vector<Point>& points) {
  double v = std::numeric_limits<double>::infinity();
  for (const Point& p : points) v = std::min(v, p.avar);
  return v;
}

double max_avar(const std::vector<Point>& points) {
  double v = 0.0;
  for (const Point& p : points) v = std::max(v, p.avar);
  return v;
}

// The Allan variance of one term with unit amplitude (and the given correlation or filter time; N is unfiltered for
// time 0) at tau.
double unit_variance(Term term, double tau, double time, double tau0) {
  if (info(term).filtered_by && time > 0.0) return filtered_white_variance(1.0, time, tau, tau0);
  return term_variance(term, 1.0, tau, time);
}

// The largest ratio unit term / avar over the points: how strongly a unit term shows in the curve.
double strongest_ratio(const std::vector<Point>& points, Term term, double time, double tau0) {
  double ratio = 0.0;
  for (const Point& p : points) ratio = std::max(ratio, unit_variance(term, p.tau, time, tau0) / p.avar);
  return ratio;
}

// The same for a unit sinusoid at `frequency`.
double strongest_line_ratio(const std::vector<Point>& points, double frequency, double tau0) {
  double ratio = 0.0;
  for (const Point& p : points) ratio = std::max(ratio, sinusoid_variance(1.0, frequency, p.tau, tau0) / p.avar);
  return ratio;
}

}  // namespace

// Lawson-Hanson non-negative least squares (Lawson & Hanson, Solving Least Squares Problems, 1974, ch. 23) on
// column-normalised a.
Eigen::VectorXd non_negative_least_squares(Eigen::MatrixXd a, const Eigen::VectorXd& b) {
  const Eigen::Index n = a.cols();
  Eigen::VectorXd norms = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j) a.col(j) /= norms(j) > 0.0 ? norms(j) : 1.0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  const auto solve_passive = [&] {
    std::vector<Eigen::Index> columns;
    for (Eigen::Index j = 0; j < n; ++j)
      if (passive[static_cast<std::size_t>(j)]) columns.push_back(j);
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) sub.col(static_cast<Eigen::Index>(c)) = a.col(columns[c]);
    const Eigen::VectorXd s = sub.colPivHouseholderQr().solve(b);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    for (std::size_t c = 0; c < columns.size(); ++c) z(columns[c]) = s(static_cast<Eigen::Index>(c));
    return z;
  };
  for (int outer = 0; outer < 3 * n; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * x);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w(j) > 1e-12 * b.norm() && (best < 0 || w(j) > w(best))) best = j;
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < 3 * n; ++inner) {
      const Eigen::VectorXd z = solve_passive();
      double alpha = 1.0;
      bool feasible = true;
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) {
          feasible = false;
          alpha = std::min(alpha, x(j) / (x(j) - z(j)));
        }
      if (feasible) {
        x = z;
        break;
      }
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && x(j) <= 1e-15) passive[static_cast<std::size_t>(j)] = false, x(j) = 0.0;
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) x(j) /= norms(j) > 0.0 ? norms(j) : 1.0;
  return x;
}

namespace {

// The times each nonlinear parameter is scanned over: correlation times two per decade over the fitted taus (the
// second correlated term's only above the first's), the filter from none to 16 tau0.
struct Grid {
  std::vector<double> filter{0.0}, correlation{1.0};
};

Grid make_grid(const std::vector<Point>& points, const Layout& layout) {
  Grid grid;
  if (layout.has_role(FitRole::filter)) grid.filter = {fastest_filter, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
  if (layout.has_role(FitRole::correlated)) {
    grid.correlation.clear();
    for (double t = shortest_correlation(points, layout.tau0); t <= points.back().tau * 1.0001; t *= std::sqrt(10.0))
      grid.correlation.push_back(t);
  }
  return grid;
}

struct Candidate {
  double filter = 0.0;  // time constant [s]
  double gm = 1.0, gm2 = 1.0;  // correlation times of the first and second correlated term
  std::vector<double> squared;  // per term
  double cost = std::numeric_limits<double>::infinity();

  // The time a term's unit variance takes: the filter's for the term it filters, else its correlation time.
  [[nodiscard]] double time_of(const Layout& layout, Term term) const {
    if (info(term).filtered_by) return filter;
    return layout.correlated_slot(term) == 1 ? gm2 : gm;
  }
};

void solve_linear(const std::vector<Point>& points, const Layout& layout, Candidate& c) {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  const Eigen::Index t = static_cast<Eigen::Index>(layout.terms.size());
  const Eigen::Index columns = t + static_cast<Eigen::Index>(layout.lines.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, columns);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Point& p = points[static_cast<std::size_t>(i)];
    const double w = std::sqrt(p.edf / 2.0) / p.avar;
    for (Eigen::Index j = 0; j < t; ++j) {
      const Term term = layout.terms[static_cast<std::size_t>(j)];
      if (info(term).role == FitRole::filter) continue;
      a(i, j) = w * unit_variance(term, p.tau, c.time_of(layout, term), layout.tau0);
    }
    for (std::size_t l = 0; l < layout.lines.size(); ++l)
      a(i, t + static_cast<Eigen::Index>(l)) = w * sinusoid_variance(1.0, layout.lines[l], p.tau, layout.tau0);
    b(i) = w * p.avar;
  }
  const Eigen::VectorXd x = non_negative_least_squares(a, b);
  c.cost = (a * x - b).squaredNorm();
  c.squared.assign(x.data(), x.data() + x.size());
}

}  // namespace

int Layout::parameters() const {
  int count = 0;
  for (Term term : terms) count += width(term);
  return count + static_cast<int>(lines.size());
}

bool Layout::has_role(FitRole role) const {
  for (Term t : terms)
    if (info(t).role == role) return true;
  return false;
}

int Layout::correlated_slot(Term term) const {
  int seen = 0;
  for (Term t : terms) {
    if (t == term) return info(t).role == FitRole::correlated && seen > 0 ? 1 : 0;
    if (info(t).role == FitRole::correlated) ++seen;
  }
  return 0;
}

int Layout::offset(Term term) const {
  int k = 0;
  for (Term t : terms) {
    if (t == term) return k;
    k += width(t);
  }
  return -1;
}

Bounds make_bounds(const std::vector<Point>& points, const Layout& layout) {
  Bounds bounds;
  const double first = points.front().tau, last = points.back().tau;
  for (Term term : layout.terms) {
    const FitRole role = info(term).role;
    if (role == FitRole::correlated) {
      const double weakest = std::min(gauss_markov_shape(first / (2.0 * last)), gauss_markov_shape(2.0 * last / first));
      bounds.lower.push_back(0.5 * std::log(vanished_fraction * min_avar(points) / gauss_markov_peak));
      bounds.upper.push_back(0.5 * std::log(dominant_multiple * max_avar(points) / weakest));
      bounds.lower.push_back(std::log(shortest_correlation(points, layout.tau0)));
      bounds.upper.push_back(std::log(last * 2.0));
    } else if (role == FitRole::filter) {
      bounds.lower.push_back(std::log(fastest_filter * layout.tau0));
      bounds.upper.push_back(std::log(slowest_filter * layout.tau0));
    } else {
      // A filtered term's strongest showing is unfiltered, so its bounds do not depend on the filter.
      const double ratio = strongest_ratio(points, term, 0.0, layout.tau0);
      bounds.lower.push_back(0.5 * std::log(vanished_fraction / ratio));
      bounds.upper.push_back(0.5 * std::log(dominant_multiple / ratio));
    }
  }
  for (double frequency : layout.lines) {
    const double ratio = strongest_line_ratio(points, frequency, layout.tau0);
    bounds.lower.push_back(0.5 * std::log(vanished_fraction / ratio));
    bounds.upper.push_back(0.5 * std::log(dominant_multiple / ratio));
  }
  return bounds;
}

bool vanished(const Layout& layout, const Bounds& bounds, const std::vector<double>& theta, Term term) {
  const int k = layout.offset(term);
  if (info(term).role == FitRole::filter)
    return theta[static_cast<std::size_t>(k)] < std::log(2.0 * fastest_filter * layout.tau0);
  return theta[static_cast<std::size_t>(k)] < bounds.lower[static_cast<std::size_t>(k)] + 0.5 * std::log(1e4);
}

bool line_vanished(const Layout& layout, const Bounds& bounds, const std::vector<double>& theta, std::size_t line) {
  const auto k = static_cast<std::size_t>(layout.parameters() - static_cast<int>(layout.lines.size())) + line;
  return theta[k] < bounds.lower[k] + 0.5 * std::log(1e4);
}

std::vector<double> start_values(const std::vector<Point>& points, const Layout& layout, const Bounds& bounds) {
  const Grid grid = make_grid(points, layout);
  Candidate best;
  int correlated = 0;
  for (Term term : layout.terms) correlated += info(term).role == FitRole::correlated ? 1 : 0;
  const bool two = correlated >= 2;
  for (double filter : grid.filter)
    for (std::size_t i = 0; i < grid.correlation.size(); ++i)
      for (std::size_t j = two ? i + 1 : i; j < (two ? grid.correlation.size() : i + 1); ++j) {
        Candidate c;
        c.filter = filter * layout.tau0;
        c.gm = grid.correlation[i];
        c.gm2 = grid.correlation[j];
        solve_linear(points, layout, c);
        if (c.cost < best.cost) best = c;
      }
  // No candidate had a finite cost (a curve of a few points, where the linear solve breaks down): every term starts
  // at zero, i.e. as below.
  if (best.squared.empty()) best.squared.assign(layout.terms.size(), 0.0);
  // Terms the linear solve leaves at zero start where they contribute 1e-3 of the curve at most.
  std::vector<double> theta;
  for (std::size_t j = 0; j < layout.terms.size(); ++j) {
    const Term term = layout.terms[j];
    const std::size_t k = theta.size();
    const FitRole role = info(term).role;
    if (role == FitRole::filter) {
      theta.push_back(std::clamp(std::log(best.filter), bounds.lower[k], bounds.upper[k]));
      continue;
    }
    const double time = best.time_of(layout, term);
    const double ratio = strongest_ratio(points, term, time, layout.tau0);
    const double squared = best.squared[j] > 0.0 ? best.squared[j] : 1e-3 / ratio;
    theta.push_back(std::clamp(0.5 * std::log(squared), bounds.lower[k], bounds.upper[k]));
    if (role == FitRole::correlated)
      theta.push_back(std::clamp(std::log(time), bounds.lower[k + 1], bounds.upper[k + 1]));
  }
  for (std::size_t l = 0; l < layout.lines.size(); ++l) {
    const std::size_t k = theta.size();
    const std::size_t column = layout.terms.size() + l;
    const double squared = column < best.squared.size() ? best.squared[column] : 0.0;
    const double start =
        squared > 0.0 ? squared : 1e-3 / strongest_line_ratio(points, layout.lines[l], layout.tau0);
    theta.push_back(std::clamp(0.5 * std::log(start), bounds.lower[k], bounds.upper[k]));
  }
  return theta;
}

}  // namespace imutk::noise::detail
