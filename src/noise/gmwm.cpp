#include "imutk/noise/gmwm.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "bounded_solve.hpp"
#include "fit_model.hpp"
#include "imutk/core/error.hpp"
#include "imutk/noise/gmwm_process.hpp"

namespace imutk::noise {
namespace {

constexpr double vanished_fraction = 1e-8;   // at its lower bound a term is at most this share of nu_hat anywhere
constexpr double dominant_multiple = 1e6;    // at its upper bound at least this multiple somewhere
constexpr double fastest_filter = 1.0 / 20.0, slowest_filter = 20.0;  // LP's time constant / tau0
constexpr double longest_correlation = 2.0;  // correlation times up to this multiple of the last scale

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The model's terms in Term order with the offset of each one's parameters in theta, then one ln amplitude per
// sinusoid (its frequency fixed).
struct Layout {
  std::vector<Term> terms;
  std::vector<int> offsets;
  std::vector<double> lines;  // [Hz]
  int first_line = 0;         // offset of the first sinusoid's ln amplitude
  int parameters = 0;
  int filter = -1;  // offset of LP's ln time constant
  Layout(TermSet set, std::vector<double> frequencies) : lines(std::move(frequencies)) {
    for (const TermInfo& entry : term_table())
      if (set.contains(entry.id)) {
        if (entry.id == Term::LP) filter = parameters;
        terms.push_back(entry.id);
        offsets.push_back(parameters);
        parameters += static_cast<int>(entry.parameters.size());
      }
    first_line = parameters;
    parameters += static_cast<int>(lines.size());
  }
  [[nodiscard]] bool is_ar1(std::size_t i) const { return info(terms[i]).role == FitRole::correlated; }
};

template <typename T>
T model_variance(const Layout& layout, const T* theta, double tau, double tau0) {
  const T* filter = layout.filter >= 0 ? theta + layout.filter : nullptr;
  T sum(0.0);
  for (std::size_t i = 0; i < layout.terms.size(); ++i)
    sum += gmwm_term_variance(layout.terms[i], theta + layout.offsets[i], tau, tau0, filter);
  for (std::size_t l = 0; l < layout.lines.size(); ++l)
    sum += sinusoid_wavelet_variance(theta[layout.first_line + static_cast<int>(l)], layout.lines[l], tau, tau0);
  return sum;
}

struct WhitenedResidual {
  const allan::WaveletVariance* wv;
  const GmwmWeights* weights;
  const Layout* layout;
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    const std::size_t n = weights->levels;
    std::vector<T> difference(n);
    for (std::size_t j = 0; j < n; ++j)
      difference[j] = wv->levels[j].variance - model_variance(*layout, parameters[0], wv->levels[j].tau, wv->tau0);
    for (std::size_t i = 0; i < n; ++i) {
      T r(0.0);
      for (std::size_t k = 0; k <= i; ++k) r += weights->whitening[i * n + k] * difference[k];
      residuals[i] = r;
    }
    return true;
  }
};

using detail::Bounds;  // the Allan fit's box for theta, the same shape here

// The unit-amplitude wavelet variance of a layout term (AR(1) at correlation time `time`, N unfiltered) at level j.
double unit_variance(Term term, const allan::WaveletVariance& wv, std::size_t j, double time) {
  const double theta[2] = {0.0, std::log(time > 0.0 ? time : 1.0)};
  return gmwm_term_variance(term, theta, wv.levels[j].tau, wv.tau0, static_cast<const double*>(nullptr));
}

// The wavelet variance of a unit-amplitude sinusoid at f [Hz] at level j.
double unit_line_variance(double f, const allan::WaveletVariance& wv, std::size_t j) {
  return sinusoid_wavelet_variance(0.0, f, wv.levels[j].tau, wv.tau0);
}

// Shorter correlations are the filter's (LP on N: the same AR(1)) to describe, in every candidate alike.
double shortest_correlation(double tau0) { return slowest_filter * tau0; }

Bounds make_bounds(const Layout& layout, const allan::WaveletVariance& wv) {
  Bounds b;
  const double t_low = shortest_correlation(wv.tau0);
  const double t_high = std::max(t_low * 2.0, longest_correlation * wv.levels.back().tau);
  for (std::size_t i = 0; i < layout.terms.size(); ++i) {
    const Term term = layout.terms[i];
    if (term == Term::LP) {
      b.lower.push_back(std::log(fastest_filter * wv.tau0));
      b.upper.push_back(std::log(slowest_filter * wv.tau0));
      continue;
    }
    // The amplitude's range from its unit variance against nu_hat (AR(1): at both ends of its correlation times).
    double low = std::numeric_limits<double>::infinity(), high = 0.0;
    for (double time : layout.is_ar1(i) ? std::vector<double>{t_low, t_high} : std::vector<double>{0.0})
      for (std::size_t j = 0; j < wv.levels.size(); ++j) {
        const double ratio = wv.levels[j].variance / unit_variance(term, wv, j, time);
        low = std::min(low, ratio);
        high = std::max(high, ratio);
      }
    b.lower.push_back(0.5 * std::log(vanished_fraction * low));
    b.upper.push_back(0.5 * std::log(dominant_multiple * high));
    if (layout.is_ar1(i)) {
      b.lower.push_back(std::log(t_low));
      b.upper.push_back(std::log(t_high));
    }
  }
  for (double f : layout.lines) {
    // As an amplitude above, over the levels where the sinusoid shows at all (not where tau is a multiple of 1/f).
    double low = std::numeric_limits<double>::infinity(), high = 0.0, strongest = 0.0;
    for (std::size_t j = 0; j < wv.levels.size(); ++j) strongest = std::max(strongest, unit_line_variance(f, wv, j));
    for (std::size_t j = 0; j < wv.levels.size(); ++j) {
      const double unit = unit_line_variance(f, wv, j);
      if (!(unit > 1e-6 * strongest)) continue;
      low = std::min(low, wv.levels[j].variance / unit);
      high = std::max(high, wv.levels[j].variance / unit);
    }
    if (!(high > 0.0)) throw InputError("GMWM: the line at " + std::to_string(f) + " Hz leaves no trace at any level");
    b.lower.push_back(0.5 * std::log(vanished_fraction * low));
    b.upper.push_back(0.5 * std::log(dominant_multiple * high));
  }
  return b;
}

// Correlation times of the AR(1) dictionary: two per octave across [t_low, t_high].
std::vector<double> dictionary_times(const Bounds& bounds, const Layout& layout) {
  std::vector<double> times;
  for (std::size_t i = 0; i < layout.terms.size(); ++i)
    if (layout.is_ar1(i)) {
      const auto k = static_cast<std::size_t>(layout.offsets[i] + 1);
      for (double t = std::exp(bounds.lower[k]); t <= std::exp(bounds.upper[k]) * 1.0001; t *= std::sqrt(2.0))
        times.push_back(t);
      break;
    }
  return times;
}

// Non-negative least squares on relative residuals: each column is a unit term (or an AR(1) at a fixed time), then
// one unit sinusoid per line (its squared amplitude the last entries of the solution).
Eigen::VectorXd relative_nnls(const allan::WaveletVariance& wv, const std::vector<Term>& terms,
                              const std::vector<double>& times, const std::vector<double>& lines) {
  const auto rows = static_cast<Eigen::Index>(wv.levels.size());
  Eigen::MatrixXd a(rows, static_cast<Eigen::Index>(terms.size() + lines.size()));
  Eigen::VectorXd b = Eigen::VectorXd::Ones(rows);
  for (Eigen::Index j = 0; j < rows; ++j) {
    const auto level = static_cast<std::size_t>(j);
    for (std::size_t c = 0; c < terms.size(); ++c)
      a(j, static_cast<Eigen::Index>(c)) = unit_variance(terms[c], wv, level, times[c]) / wv.levels[level].variance;
    for (std::size_t l = 0; l < lines.size(); ++l)
      a(j, static_cast<Eigen::Index>(terms.size() + l)) =
          unit_line_variance(lines[l], wv, level) / wv.levels[level].variance;
  }
  return detail::non_negative_least_squares(a, b);
}

// The start: power-law amplitudes and AR(1) (variance, time) pairs from the NNLS over the dictionary (`spread`:
// AR(1) times evenly spread instead of at the dictionary's strongest groups).
// Kept whole: the dictionary solve, the grouping of its atoms and the final solve share the column layout.
std::vector<double> start_values(const Layout& layout, const allan::WaveletVariance& wv, const Bounds& bounds,
                                 bool spread) {
  std::vector<Term> columns;
  std::vector<double> times;
  std::size_t ar1_count = 0;
  for (std::size_t i = 0; i < layout.terms.size(); ++i) {
    if (layout.is_ar1(i)) ++ar1_count;
    else if (layout.terms[i] != Term::LP) {
      columns.push_back(layout.terms[i]);
      times.push_back(0.0);
    }
  }
  const std::size_t power_columns = columns.size();
  std::vector<double> ar1_times;
  if (ar1_count > 0) {
    const std::vector<double> dictionary = dictionary_times(bounds, layout);
    if (spread || dictionary.size() <= ar1_count) {
      const double lo = std::log(dictionary.front()), hi = std::log(dictionary.back());
      for (std::size_t k = 0; k < ar1_count; ++k)
        ar1_times.push_back(std::exp(lo + (hi - lo) * (static_cast<double>(k) + 0.5) / static_cast<double>(ar1_count)));
    } else {
      for (double t : dictionary) {
        columns.push_back(Term::GM);
        times.push_back(t);
      }
      const Eigen::VectorXd x = relative_nnls(wv, columns, times, layout.lines);
      // Groups of adjacent non-zero atoms, strongest first by total weight; their weighted log-centre is the start.
      std::vector<std::pair<double, double>> groups;  // (weight, time)
      for (std::size_t c = power_columns; c < columns.size();) {
        double w = 0.0, log_t = 0.0;
        std::size_t e = c;
        for (; e < columns.size() && x(static_cast<Eigen::Index>(e)) > 0.0; ++e) {
          w += x(static_cast<Eigen::Index>(e));
          log_t += x(static_cast<Eigen::Index>(e)) * std::log(times[e]);
        }
        if (e > c) groups.push_back({w, std::exp(log_t / w)});
        c = std::max(e, c + 1);
      }
      std::sort(groups.begin(), groups.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
      for (std::size_t k = 0; k < groups.size() && k < ar1_count; ++k) ar1_times.push_back(groups[k].second);
      // Missing ones go where the dictionary is farthest from those found.
      while (ar1_times.size() < ar1_count) {
        double best = dictionary.front(), distance = -1.0;
        for (double t : dictionary) {
          double d = std::numeric_limits<double>::infinity();
          for (double s : ar1_times) d = std::min(d, std::abs(std::log(t / s)));
          if (d > distance) distance = d, best = t;
        }
        ar1_times.push_back(best);
      }
      std::sort(ar1_times.begin(), ar1_times.end());
      columns.resize(power_columns);
      times.resize(power_columns);
    }
    for (double t : ar1_times) {
      columns.push_back(Term::GM);
      times.push_back(t);
    }
  }
  const Eigen::VectorXd x =
      columns.empty() && layout.lines.empty() ? Eigen::VectorXd() : relative_nnls(wv, columns, times, layout.lines);
  std::vector<double> theta(static_cast<std::size_t>(layout.parameters), 0.0);
  std::size_t power = 0, ar1 = power_columns;
  for (std::size_t i = 0; i < layout.terms.size(); ++i) {
    const auto k = static_cast<std::size_t>(layout.offsets[i]);
    if (layout.terms[i] == Term::LP) {
      theta[k] = std::log(wv.tau0);
      continue;
    }
    const std::size_t c = layout.is_ar1(i) ? ar1++ : power++;
    const double value = x(static_cast<Eigen::Index>(c));
    // A zero start would sit on the lower bound; start such a term at a hundredth of the data instead.
    theta[k] = value > 0.0 ? 0.5 * std::log(value) : 0.5 * (bounds.lower[k] + bounds.upper[k]) - 2.0;
    if (layout.is_ar1(i)) theta[k + 1] = std::log(times[c]);
  }
  for (std::size_t l = 0; l < layout.lines.size(); ++l) {
    const auto k = static_cast<std::size_t>(layout.first_line) + l;
    const double value = x(static_cast<Eigen::Index>(columns.size() + l));
    theta[k] = value > 0.0 ? 0.5 * std::log(value) : 0.5 * (bounds.lower[k] + bounds.upper[k]) - 2.0;
  }
  for (std::size_t k = 0; k < theta.size(); ++k)
    theta[k] = std::clamp(theta[k], bounds.lower[k] + 1e-6, bounds.upper[k] - 1e-6);
  return theta;
}

struct Solution {
  std::vector<double> theta;
  ceres::Solver::Summary summary;
  std::optional<RowMatrix> covariance;  // of theta; a vanished term's rows and columns are 0
  std::vector<bool> vanished;           // per layout term: its amplitude ended on its lower bound
  std::vector<RangeLimit> limits;       // per entry of theta: the limit of the box it ended on
  std::vector<double> coefficients;     // per entry of theta: the independent coefficients behind it (0: none)
};

// The independent wavelet coefficients that carry a parameter's information: eta_j = max(M_j / 2^j, 1) per level
// (the chi-square bounds' edf), averaged harmonically with the level's share of the parameter's Fisher information
// (the squared entries of its column of the whitened Jacobian; row i of it is level i and the levels before it,
// taken as level i). Few coefficients where the information sits mean a skewed, non-normal nu_hat there, and the
// delta method's sigma is then too narrow (gmwm_selection.hpp's automatic choice).
double information_coefficients(const Eigen::VectorXd& column, const allan::WaveletVariance& wv) {
  const double total = column.squaredNorm();
  if (!(total > 0.0)) return 0.0;
  double inverse = 0.0;
  for (Eigen::Index i = 0; i < column.size(); ++i)
    inverse += column(i) * column(i) / total / wv.levels[static_cast<std::size_t>(i)].edf;
  return 1.0 / inverse;
}

constexpr double on_bound = 1e-3;  // ln units: an amplitude this close to its lower bound has vanished

// Which terms vanished, and the Jacobian's columns of the other parameters that are not on a limit (a vanished
// term's direction is undetermined; a parameter on its limit is reported as the limit, and the others' covariance
// is the one with it held there).
std::vector<int> free_parameters(const Layout& layout, const Bounds& bounds, Solution& s) {
  std::vector<int> free;
  s.vanished.assign(layout.terms.size(), false);
  for (std::size_t i = 0; i < layout.terms.size(); ++i) {
    const auto k = static_cast<std::size_t>(layout.offsets[i]);
    const int width = static_cast<int>(info(layout.terms[i]).parameters.size());
    s.vanished[i] = layout.terms[i] != Term::LP && s.theta[k] <= bounds.lower[k] + on_bound;
    if (!s.vanished[i])
      for (int w = 0; w < width; ++w)
        if (s.limits[static_cast<std::size_t>(layout.offsets[i] + w)] == RangeLimit::none)
          free.push_back(layout.offsets[i] + w);
  }
  for (int k = layout.first_line; k < layout.parameters; ++k)
    if (s.limits[static_cast<std::size_t>(k)] == RangeLimit::none) free.push_back(k);
  return free;
}

Solution solve(const allan::WaveletVariance& wv, const GmwmWeights& weights, const Layout& layout,
               const Bounds& bounds, std::vector<double> theta, int max_iterations, bool with_covariance) {
  Solution s;
  s.theta = std::move(theta);
  const WhitenedResidual functor{&wv, &weights, &layout};
  auto* cost = new ceres::DynamicAutoDiffCostFunction<WhitenedResidual, 10>(new WhitenedResidual(functor));
  cost->AddParameterBlock(layout.parameters);
  cost->SetNumResiduals(static_cast<int>(weights.levels));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, s.theta.data());
  solve_bounded(problem, s.theta.data(), layout.parameters, bounds, max_iterations, s.summary);
  s.limits = limits_reached(s.theta.data(), layout.parameters, bounds);
  if (!s.summary.IsSolutionUsable() || !with_covariance) return s;
  // (J' J)^-1 of the whitened residuals over the terms that did not vanish, refused when J' J is singular to working
  // precision; computed here rather than by ceres::Covariance, which logs.
  const std::vector<int> free = free_parameters(layout, bounds, s);
  ceres::CRSMatrix crs;
  double final_cost = 0.0;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &final_cost, nullptr, nullptr, &crs)) return s;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int i = crs.rows[static_cast<std::size_t>(r)]; i < crs.rows[static_cast<std::size_t>(r) + 1]; ++i)
      full(r, crs.cols[static_cast<std::size_t>(i)]) = crs.values[static_cast<std::size_t>(i)];
  Eigen::MatrixXd jacobian(crs.num_rows, static_cast<Eigen::Index>(free.size()));
  s.coefficients.assign(static_cast<std::size_t>(layout.parameters), 0.0);
  for (std::size_t c = 0; c < free.size(); ++c) {
    jacobian.col(static_cast<Eigen::Index>(c)) = full.col(free[c]);
    s.coefficients[static_cast<std::size_t>(free[c])] = information_coefficients(full.col(free[c]), wv);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& singular = svd.singularValues();
  if (singular.size() == 0 || !(singular(singular.size() - 1) > 1e-7 * singular(0))) return s;
  const Eigen::MatrixXd v = svd.matrixV() * singular.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd c = v * v.transpose();
  RowMatrix covariance = RowMatrix::Zero(layout.parameters, layout.parameters);
  for (std::size_t a = 0; a < free.size(); ++a)
    for (std::size_t b = 0; b < free.size(); ++b)
      covariance(free[a], free[b]) = c(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
  s.covariance = covariance;
  return s;
}

GmwmWeights whitening_of(const Eigen::MatrixXd& v) {
  const Eigen::LLT<Eigen::MatrixXd> llt(v);
  if (llt.info() != Eigen::Success) throw ComputationError("GMWM: the covariance of the wavelet variance is not positive definite");
  const auto n = v.rows();
  const Eigen::MatrixXd w = llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
  GmwmWeights out;
  out.levels = static_cast<std::size_t>(n);
  out.whitening.resize(out.levels * out.levels);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k) out.whitening[static_cast<std::size_t>(i * n + k)] = k <= i ? w(i, k) : 0.0;
  return out;
}

// The fitted theta as the model: values with delta-method sigmas; AR(1) terms renamed by increasing time, and
// each parameter's information coefficients under the same names.
NoiseModel to_model(const Layout& layout, const Solution& solution, double scale, const allan::WaveletVariance& wv,
                    const std::string& channel, const std::string& units,
                    std::map<Term, std::vector<double>>& coefficients) {
  const std::vector<double>& theta = solution.theta;
  const std::optional<RowMatrix>& covariance = solution.covariance;
  NoiseModel model;
  model.channel = channel;
  model.units = units;
  model.sample_interval = wv.tau0;
  const auto sigma_ln = [&](int k) {
    return covariance ? std::sqrt(std::max(0.0, scale * (*covariance)(k, k))) : 0.0;
  };
  const auto limit = [&](int k) {
    return static_cast<std::size_t>(k) < solution.limits.size() ? solution.limits[static_cast<std::size_t>(k)]
                                                                : RangeLimit::none;
  };
  const auto eta = [&](int k) {
    return static_cast<std::size_t>(k) < solution.coefficients.size()
               ? solution.coefficients[static_cast<std::size_t>(k)]
               : 0.0;
  };
  std::vector<std::pair<std::vector<Estimate>, std::vector<double>>> ar1;
  for (std::size_t i = 0; i < layout.terms.size(); ++i) {
    const Term term = layout.terms[i];
    const int k = layout.offsets[i];
    const double value = std::exp(theta[static_cast<std::size_t>(k)]);
    if (i < solution.vanished.size() && solution.vanished[i]) continue;
    if (term == Term::LP) {
      const double bandwidth = 1.0 / (2.0 * std::numbers::pi * value);  // f_c = 1/(2 pi T): same relative sigma
      model.set(term, {Estimate{bandwidth, bandwidth * sigma_ln(k), native_units(term, units), opposite(limit(k))}});
      coefficients[term] = {eta(k)};
    } else if (layout.is_ar1(i)) {
      const double time = std::exp(theta[static_cast<std::size_t>(k + 1)]);
      ar1.push_back({{Estimate{value, value * sigma_ln(k), native_units(term, units), limit(k)},
                      Estimate{time, time * sigma_ln(k + 1), native_units(term, units, 1), limit(k + 1)}},
                     {eta(k), eta(k + 1)}});
    } else {
      model.set(term, {Estimate{value, value * sigma_ln(k), native_units(term, units), limit(k)}});
      coefficients[term] = {eta(k)};
    }
  }
  for (std::size_t l = 0; l < layout.lines.size(); ++l) {
    const int k = layout.first_line + static_cast<int>(l);
    const double amplitude = std::exp(theta[static_cast<std::size_t>(k)]);
    model.sinusoids.push_back(
        {Estimate{amplitude, amplitude * sigma_ln(k), units, limit(k)}, layout.lines[l], wv.tau0});
  }
  std::sort(ar1.begin(), ar1.end(), [](const auto& a, const auto& b) { return a.first[1].value < b.first[1].value; });
  const Term names[] = {Term::GM, Term::GM2, Term::GM3};
  for (std::size_t i = 0; i < ar1.size(); ++i) {
    model.set(names[i], ar1[i].first);
    coefficients[names[i]] = ar1[i].second;
  }
  return model;
}

}  // namespace

GmwmWeights diagonal_weights(const allan::WaveletVariance& wv) {
  const auto n = static_cast<Eigen::Index>(wv.levels.size());
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const allan::WaveletLevel& level = wv.levels[static_cast<std::size_t>(j)];
    v(j, j) = 2.0 * level.variance * level.variance / level.edf;
  }
  return whitening_of(v);
}

GmwmWeights model_weights(const allan::WaveletVariance& wv, const NoiseModel& model) {
  NoiseModel random = model;
  if (const auto drift = model.get(Term::R)) {
    // A ramp has no variance: counted as the random walk of the same wavelet variance at the last level.
    const double tau = wv.levels.back().tau, m = tau / wv.tau0;
    const double k2 = 0.25 * drift->value * drift->value * tau * tau / (wv.tau0 * (4.0 * m * m + 2.0) / (24.0 * m));
    const double walk = model.get(Term::K) ? model.get(Term::K)->value : 0.0;
    random.erase(Term::R);
    random.set(Term::K, {Estimate{std::sqrt(walk * walk + k2), 0.0, ""}});
  }
  const std::vector<double> c = allan::gaussian_covariance(wv, [&](double f) { return gmwm_spectrum(random, f); });
  const auto n = static_cast<Eigen::Index>(wv.levels.size());
  Eigen::MatrixXd v(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k) v(i, k) = c[static_cast<std::size_t>(i * n + k)];
  return whitening_of(v);
}

// One function: bounds, two starts, the better solve and its result, in the order the header describes them.
GmwmFit gmwm_estimate(const allan::WaveletVariance& wv, const GmwmOptions& options, const GmwmWeights& weights,
                      const std::string& channel, const std::string& units) {
  if (options.terms.empty()) throw UsageError("GMWM: the model has no terms");
  if (options.terms.contains(Term::B)) throw UsageError("GMWM: B (flicker) has no GMWM process; leave it out of the terms");
  if (options.terms.contains(Term::LP) && !options.terms.contains(Term::N))
    throw UsageError("GMWM: LP filters N, which the model lacks");
  const Layout layout(options.terms, options.lines);
  if (weights.levels != wv.levels.size()) throw UsageError("GMWM: the weights do not match the wavelet variance");
  if (static_cast<int>(wv.levels.size()) <= layout.parameters)
    throw InputError("GMWM: " + std::to_string(wv.levels.size()) + " wavelet-variance levels cannot determine " +
                     std::to_string(layout.parameters) + " parameters: the log is too short for this model");
  const Bounds bounds = make_bounds(layout, wv);
  Solution best = solve(wv, weights, layout, bounds, start_values(layout, wv, bounds, false), options.max_iterations,
                        options.covariance);
  bool has_ar1 = false;
  for (std::size_t i = 0; i < layout.terms.size(); ++i) has_ar1 = has_ar1 || layout.is_ar1(i);
  if (has_ar1) {
    Solution other = solve(wv, weights, layout, bounds, start_values(layout, wv, bounds, true), options.max_iterations,
                           options.covariance);
    if (other.summary.IsSolutionUsable() &&
        (!best.summary.IsSolutionUsable() || other.summary.final_cost < best.summary.final_cost))
      best = std::move(other);
  }
  if (!best.summary.IsSolutionUsable())
    throw ComputationError("GMWM: Ceres found no usable solution (" + best.summary.message + ")");
  GmwmFit fit;
  fit.objective = 2.0 * best.summary.final_cost;
  fit.levels = static_cast<int>(wv.levels.size());
  fit.parameters = layout.parameters;
  fit.converged = best.summary.termination_type == ceres::CONVERGENCE;
  fit.iterations = static_cast<int>(best.summary.iterations.size());
  fit.termination = best.summary.message;
  fit.covariance_ok = best.covariance.has_value();
  const int dof = fit.levels - fit.parameters;
  fit.covariance_scale = options.scale_by_reduced_chi2 ? std::max(1.0, fit.objective / dof) : 1.0;
  fit.model = to_model(layout, best, fit.covariance_scale, wv, channel, units, fit.coefficients);
  for (int k = layout.first_line; k < layout.parameters; ++k)
    fit.line_coefficients.push_back(
        static_cast<std::size_t>(k) < best.coefficients.size() ? best.coefficients[static_cast<std::size_t>(k)] : 0.0);
  for (std::size_t i = 0; i < best.vanished.size(); ++i)
    if (best.vanished[i]) fit.vanished.push_back(layout.terms[i]);
  if (!fit.model.has(Term::N)) fit.model.erase(Term::LP);  // a filter leaves with the term it shapes
  for (const allan::WaveletLevel& level : wv.levels)
    fit.fitted.push_back(model_variance(layout, best.theta.data(), level.tau, wv.tau0));
  return fit;
}

}  // namespace imutk::noise
