#include "imutk/noise/fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include "bounded_solve.hpp"
#include "fit_average.hpp"
#include "fit_model.hpp"
#include "fit_points.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::noise {
namespace {

using detail::Bounds;
using detail::Layout;
using detail::Point;

struct LogResidual {
  const std::vector<Point>* points;
  const Eigen::MatrixXd* whitening;  // L^-1 of the points' correlation matrix (lower triangular)
  Layout layout;
  Bounds bounds;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    using std::log;
    // Ceres may try a trust-region step beyond the bounds before projecting it; refusing to evaluate there makes it
    // a failed step instead of an overflow.
    for (std::size_t k = 0; k < bounds.lower.size(); ++k)
      if (parameters[0][k] < bounds.lower[k] - 1.0 || parameters[0][k] > bounds.upper[k] + 1.0) return false;
    const std::size_t n = points->size();
    std::vector<T> standardised(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Point& point = (*points)[i];
      standardised[i] = point.weight * (point.target - log(detail::model_variance(layout, parameters[0], point.tau)));
    }
    for (std::size_t i = 0; i < n; ++i) {
      T sum(0.0);
      for (std::size_t j = 0; j <= i; ++j)
        sum += (*whitening)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) * standardised[j];
      residuals[i] = sum;
    }
    return true;
  }
};

// A term set solved during the selection: a candidate of the model average.
struct Visited {
  Layout layout;
  std::vector<double> theta;
  double chi2 = 0.0;
};

// What every solve of one fit range shares.
struct Context {
  std::vector<Point> points;
  Eigen::MatrixXd whitening;
  const FitOptions* options = nullptr;
  int solves = 0;
  std::vector<Visited> visited;
  [[nodiscard]] int n() const { return static_cast<int>(points.size()); }
};

struct Solution {
  Layout layout;
  std::vector<double> theta;
  double chi2 = 0.0;
  ceres::Solver::Summary summary;
  std::optional<Eigen::MatrixXd> covariance;  // of theta, unscaled
  std::vector<RangeLimit> limits;             // per entry of theta: the limit of the box it ended on
};

// A candidate of the model average may hold a term that has all but vanished: its covariance is then the
// pseudo-inverse (the undetermined direction dropped, which Ceres does without logging to standard error).
enum class CovarianceKind { full, pseudo_inverse };

std::optional<Eigen::MatrixXd> covariance_of(ceres::Problem& problem, const double* theta, int parameters,
                                             CovarianceKind kind) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  if (kind == CovarianceKind::pseudo_inverse) options.null_space_rank = -1;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks{{theta, theta}};
  if (!covariance.Compute(blocks, &problem)) return std::nullopt;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> matrix(parameters, parameters);
  if (!covariance.GetCovarianceBlock(theta, theta, matrix.data())) return std::nullopt;
  return Eigen::MatrixXd(matrix);
}

// Solves from the solution's theta in place.
void solve(Context& context, Solution& solution, bool with_covariance,
           CovarianceKind kind = CovarianceKind::full) {
  const int parameters = solution.layout.parameters();
  const Bounds bounds = detail::make_bounds(context.points, solution.layout);
  auto* cost = new ceres::DynamicAutoDiffCostFunction<LogResidual, 8>(
      new LogResidual{&context.points, &context.whitening, solution.layout, bounds});
  cost->AddParameterBlock(parameters);
  cost->SetNumResiduals(context.n());
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, solution.theta.data());
  solve_bounded(problem, solution.theta.data(), parameters, bounds, context.options->max_iterations, solution.summary);
  ++context.solves;
  solution.chi2 = 2.0 * solution.summary.final_cost;  // Ceres' cost is half the sum of squares
  solution.limits = limits_reached(solution.theta.data(), parameters, bounds);
  if (solution.summary.IsSolutionUsable()) context.visited.push_back({solution.layout, solution.theta, solution.chi2});
  solution.covariance.reset();
  if (with_covariance && solution.summary.IsSolutionUsable())
    solution.covariance = covariance_of(problem, solution.theta.data(), parameters, kind);
}

// Whether removing `removed` removes `term`: the term itself, or a filter of it (N takes its LP with it).
bool goes_with(Term term, Term removed) { return term == removed || info(term).shapes == removed; }

// The solution's layout and theta without `term` and its filter, not yet solved.
Solution without(const Solution& solution, Term term) {
  Solution fewer;
  fewer.layout.tau0 = solution.layout.tau0;
  std::size_t k = 0;
  for (Term t : solution.layout.terms) {
    const auto width = static_cast<std::size_t>(Layout::width(t));
    if (!goes_with(t, term)) {
      fewer.layout.terms.push_back(t);
      fewer.theta.insert(fewer.theta.end(), solution.theta.begin() + static_cast<long>(k),
                         solution.theta.begin() + static_cast<long>(k + width));
    }
    k += width;
  }
  fewer.layout.lines = solution.layout.lines;
  fewer.theta.insert(fewer.theta.end(), solution.theta.begin() + static_cast<long>(k), solution.theta.end());
  return fewer;
}

// The same without sinusoid `line`.
Solution without_line(const Solution& solution, std::size_t line) {
  Solution fewer = solution;
  const std::size_t k = static_cast<std::size_t>(solution.layout.parameters()) - solution.layout.lines.size() + line;
  fewer.layout.lines.erase(fewer.layout.lines.begin() + static_cast<long>(line));
  fewer.theta.erase(fewer.theta.begin() + static_cast<long>(k));
  fewer.covariance.reset();
  return fewer;
}

std::optional<std::size_t> first_vanished_line(const Context& context, const Solution& solution) {
  const Bounds bounds = detail::make_bounds(context.points, solution.layout);
  for (std::size_t l = 0; l < solution.layout.lines.size(); ++l)
    if (detail::line_vanished(solution.layout, bounds, solution.theta, l)) return l;
  return std::nullopt;
}

std::optional<Term> first_vanished(const Context& context, const Solution& solution) {
  if (solution.layout.terms.size() < 2) return std::nullopt;
  const Bounds bounds = detail::make_bounds(context.points, solution.layout);
  for (Term term : solution.layout.terms)
    if (detail::vanished(solution.layout, bounds, solution.theta, term)) return term;
  return std::nullopt;
}

// The chi^2 rise a term of k parameters must exceed to stay (fit.hpp).
double keep_threshold(const Context& context, int k) {
  const boost::math::chi_squared dof(k);
  return std::max(boost::math::quantile(dof, context.options->keep_level), k * std::log(double(context.n())));
}

struct Weakest {
  Solution solution;  // the best fit without it
  Term term = Term::Q;
  std::optional<std::size_t> line;  // a sinusoid rather than a term
  double rise = 0.0, threshold = 0.0;
};

// None when no term can be dropped (N with its filter LP, whose removal would leave nothing).
std::optional<Weakest> weakest_term(Context& context, const Solution& current) {
  std::optional<Weakest> best;
  for (Term term : current.layout.terms) {
    if (info(term).shapes && current.layout.terms.size() == 2) continue;  // N alone stays N
    Weakest candidate{without(current, term), term, std::nullopt, 0.0, 0.0};
    if (candidate.solution.layout.terms.empty()) continue;
    solve(context, candidate.solution, false);
    candidate.rise = candidate.solution.chi2 - current.chi2;
    candidate.threshold = keep_threshold(context, current.layout.parameters() - candidate.solution.layout.parameters());
    if (!best || candidate.rise - candidate.threshold < best->rise - best->threshold) best = std::move(candidate);
  }
  for (std::size_t l = 0; l < current.layout.lines.size(); ++l) {
    Weakest candidate{without_line(current, l), Term::Q, l, 0.0, 0.0};
    solve(context, candidate.solution, false);
    candidate.rise = candidate.solution.chi2 - current.chi2;
    candidate.threshold = keep_threshold(context, 1);
    if (!best || candidate.rise - candidate.threshold < best->rise - best->threshold) best = std::move(candidate);
  }
  return best;
}

// The one drop-a-term loop: vanished terms always go; with `eliminate`, so does the weakest term while the data do
// not support it.
Solution select_terms(Context& context, Solution current, std::vector<DroppedTerm>& dropped,
                      std::vector<DroppedLine>& dropped_lines) {
  solve(context, current, false);
  for (;;) {
    if (const std::optional<std::size_t> gone = first_vanished_line(context, current)) {
      dropped_lines.push_back({current.layout.lines[*gone], DropReason::vanished,
                               "vanished: the fit left it under 1e-4 of the curve at every tau"});
      current = without_line(current, *gone);
      solve(context, current, false);
      continue;
    }
    if (const std::optional<Term> gone = first_vanished(context, current)) {
      dropped.push_back({*gone, DropReason::vanished, "vanished: the fit left it under 1e-4 of the curve at every tau"});
      current = without(current, *gone);
      solve(context, current, false);
      continue;
    }
    if (!context.options->eliminate || current.layout.terms.size() < 2) break;
    std::optional<Weakest> candidate = weakest_term(context, current);
    if (!candidate || !(candidate->rise < candidate->threshold)) break;
    Weakest& weakest = *candidate;
    const std::string support = "not supported by the data: removing it raises chi^2 by " +
                                format_number(weakest.rise, digits::measured) + " < " +
                                format_number(weakest.threshold, digits::measured) +
                                " (likelihood-ratio/BIC threshold)";
    if (weakest.line) {
      dropped_lines.push_back({current.layout.lines[*weakest.line], DropReason::not_supported, support});
      current = std::move(weakest.solution);
      continue;
    }
    dropped.push_back({weakest.term, DropReason::not_supported, support});
    for (Term term : current.layout.terms)
      if (term != weakest.term && goes_with(term, weakest.term))
        dropped.push_back({term, DropReason::not_supported,
                           "removed with " + std::string(to_string(weakest.term)) + ", whose filter it is"});
    current = std::move(weakest.solution);
  }
  solve(context, current, true);
  return current;
}

Estimate estimate(const Solution& s, int index, const std::string& units, double scale) {
  Estimate e;
  e.value = std::exp(s.theta[static_cast<std::size_t>(index)]);
  e.units = units;
  const auto k = static_cast<std::size_t>(index);
  e.limit = k < s.limits.size() ? s.limits[k] : RangeLimit::none;
  if (s.covariance && e.limit == RangeLimit::none)
    e.sigma = e.value * std::sqrt(std::max(0.0, (*s.covariance)(index, index) * scale));
  return e;
}

void warn_if_uncertain(FitSummary& summary, const std::string& name, const Estimate& e, bool has_covariance) {
  if (has_covariance && e.sigma > e.value)
    summary.warnings.push_back(name + " is uncertain: its sigma " + format_number(e.sigma, digits::measured) +
                               " exceeds its value " + format_number(e.value, digits::measured));
}

// The model's terms from the solution, with sigmas scaled by `scale`; the correlated terms ordered by correlation
// time (GM the shorter). Kept whole: the table's terms, the spectrum's sinusoids and the renaming of the correlated
// pair are one pass over the solution's parameters, in the layout's order.
NoiseModel model_of(const Solution& s, const allan::AllanCurve& curve, double scale, FitSummary& summary) {
  NoiseModel model;
  model.channel = curve.channel;
  model.units = curve.units;
  model.sample_interval = s.layout.tau0;
  const bool cov = s.covariance.has_value();
  for (Term term : s.layout.terms) {
    const TermInfo& entry = info(term);
    const int k = s.layout.offset(term);
    if (entry.role == FitRole::filter) {
      // theta is ln of the time constant T; f_c = 1 / (2 pi T) has the same relative sigma as T.
      const Estimate time = estimate(s, k, "s", scale);
      model.set(term, {{1.0 / (2.0 * std::numbers::pi * time.value),
                        time.sigma / time.value / (2.0 * std::numbers::pi * time.value), "Hz", opposite(time.limit)}});
      continue;
    }
    std::vector<Estimate> parameters;
    for (std::size_t p = 0; p < entry.parameters.size(); ++p)
      parameters.push_back(estimate(s, k + static_cast<int>(p), native_units(term, curve.units, p), scale));
    model.set(term, std::move(parameters));
  }
  for (std::size_t l = 0; l < s.layout.lines.size(); ++l) {
    const int k = s.layout.parameters() - static_cast<int>(s.layout.lines.size()) + static_cast<int>(l);
    const Estimate amplitude = estimate(s, k, curve.units, scale);
    warn_if_uncertain(summary, "the sinusoid at " + format_number(s.layout.lines[l], digits::measured) + " Hz",
                      amplitude, cov);
    model.sinusoids.push_back({amplitude, s.layout.lines[l], s.layout.tau0});
  }
  // Correlated terms are interchangeable: the shortest correlation time goes to the first of them.
  std::vector<Term> slots;
  std::vector<std::vector<Estimate>> processes;
  for (const TermInfo& entry : term_table()) {
    if (entry.role != FitRole::correlated) continue;
    slots.push_back(entry.id);
    if (model.has(entry.id)) processes.push_back(model.terms.at(entry.id));
    model.erase(entry.id);
  }
  std::stable_sort(processes.begin(), processes.end(), [](const auto& a, const auto& b) {
    return a[parameter::correlation_time].value < b[parameter::correlation_time].value;
  });
  for (std::size_t i = 0; i < processes.size(); ++i) model.set(slots[i], std::move(processes[i]));
  // Warnings name the terms as the model finally calls them.
  for (std::string& w : limit_warnings(model)) summary.warnings.push_back(std::move(w));
  for (const auto& [term, parameters] : model.terms) {
    const TermInfo& entry = info(term);
    if (entry.role == FitRole::filter) continue;
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      std::string label(entry.name);  // appended, not "x" + ...: GCC 12's -Wrestrict misreads that here
      if (p > 0) label.append(" ").append(entry.parameters[p].text);
      warn_if_uncertain(summary, label, parameters[p], cov);
    }
  }
  // A dropped correlated term whose name the reordered model now uses takes a name left free, so that no term is
  // both kept and dropped (issue 19: GM listed as kept and as dropped when GM2 took its place).
  const auto named_dropped = [&](Term slot) {
    return std::any_of(summary.dropped.begin(), summary.dropped.end(), [&](const DroppedTerm& d) { return d.term == slot; });
  };
  std::vector<Term> free;
  for (Term slot : slots)
    if (!model.has(slot) && !named_dropped(slot)) free.push_back(slot);
  std::size_t next = 0;
  for (DroppedTerm& d : summary.dropped)
    if (info(d.term).role == FitRole::correlated && model.has(d.term) && next < free.size()) d.term = free[next++];
  return model;
}

// The term set as the model average compares them: the correlated processes fill their slots in table order (one
// Gauss-Markov process is GM whichever slot it was fitted in).
TermSet canonical(const Layout& layout) {
  TermSet set = TermSet::none();
  int correlated = 0;
  for (Term t : layout.terms)
    if (info(t).role != FitRole::correlated) set.insert(t);
    else ++correlated;
  for (const TermInfo& entry : term_table())
    if (entry.role == FitRole::correlated && correlated-- > 0) set.insert(entry.id);
  return set;
}

// The model average over the term sets the selection solved (fit_average.hpp): BIC weights with chi^2 divided by
// the largest candidate's overdispersion; candidates of weight >= 1e-3 are solved again for their covariance.
void weigh_candidates(Context& context, const allan::AllanCurve& curve, FitResult& result) {
  // Copies: the solves below add to context.visited.
  std::vector<Visited> best;
  std::vector<std::pair<TermSet, std::vector<double>>> sets;
  for (const Visited& v : context.visited) {
    const std::pair<TermSet, std::vector<double>> set{canonical(v.layout), v.layout.lines};
    const auto at = static_cast<std::size_t>(std::find(sets.begin(), sets.end(), set) - sets.begin());
    if (at == sets.size()) {
      sets.push_back(set);
      best.push_back(v);
    } else if (v.chi2 < best[at].chi2) {
      best[at] = v;
    }
  }
  if (best.empty()) return;
  const double n = context.n();
  std::size_t largest = 0;
  for (std::size_t i = 0; i < best.size(); ++i)
    if (best[i].layout.parameters() > best[largest].layout.parameters()) largest = i;
  const int largest_dof = context.n() - best[largest].layout.parameters();
  const double overdispersion = largest_dof > 0 ? std::max(1.0, best[largest].chi2 / largest_dof) : 1.0;
  std::vector<double> weight;
  for (const Visited& v : best) weight.push_back(v.chi2 / overdispersion + v.layout.parameters() * std::log(n));
  const double lowest = *std::min_element(weight.begin(), weight.end());
  double total = 0.0;
  for (double& w : weight) total += (w = std::exp(-(w - lowest) / 2.0));
  std::vector<detail::WeightedModel> models;
  for (std::size_t i = 0; i < best.size(); ++i) {
    if (weight[i] / total < 1e-3) continue;
    Solution candidate;
    candidate.layout = best[i].layout;
    candidate.theta = best[i].theta;
    solve(context, candidate, true, CovarianceKind::pseudo_inverse);
    const int dof = context.n() - candidate.layout.parameters();
    FitSummary scratch;
    const double scale = dof > 0 ? std::max(1.0, candidate.chi2 / dof) : 1.0;
    models.push_back({model_of(candidate, curve, scale, scratch), sets[i].first, sets[i].second, weight[i] / total,
                      candidate.chi2, candidate.layout.parameters()});
  }
  detail::apply_model_average(models, context.options->terms, result.model, result.summary);
}

// Quality of the final model: p-value of its chi^2 and the warnings a reader needs.
void judge(FitSummary& summary, const FitOptions& options) {
  const int dof = summary.points - summary.parameters;
  if (dof < 2)
    summary.warnings.push_back("too few points: " + std::to_string(summary.points) + " Allan points for " +
                               std::to_string(summary.parameters) + " parameters");
  if (!summary.converged) summary.warnings.push_back("the optimiser did not converge: " + summary.termination);
  summary.p_value = dof > 0 ? boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof), summary.chi2)) : 1.0;
  summary.good = summary.p_value >= options.poor_p_value;
  if (!summary.good)
    summary.warnings.push_back("poor fit: reduced chi^2 " + format_number(summary.reduced_chi2, digits::measured) +
                               " on " + std::to_string(dof) +
                               " degrees of freedom (p = " + format_number(summary.p_value, digits::measured) +
                               "); the model does not describe this curve (try another fit range or term set)");
}

// A curve of one point has no shape to fit: even the simplest model (one term) leaves it no degree of freedom.
constexpr std::size_t minimum_points = 2;

FitResult fit_range(const allan::AllanCurve& curve, const FitOptions& options, std::optional<double> tau_min) {
  Context context;
  context.points = detail::prepare(curve, tau_min, options.tau_max);
  if (context.points.size() < minimum_points) {
    for (const allan::AllanPoint& p : curve.points)
      if (p.dev > 0.0 && !(p.edf > 0.0))
        throw UsageError("the noise fit needs each point's edf: compute the curve with confidence bounds");
    throw InputError(curve.channel + ": too few points to fit " + std::to_string(options.terms.size()) + " terms: " +
                     std::to_string(context.points.size()) + " Allan point(s) with dev > 0 in the fit range, at least " +
                     std::to_string(minimum_points) + " needed (a longer log, or a wider --fit-range)");
  }
  context.whitening = detail::whitening_matrix(context.points, options.octave_correlation);
  context.options = &options;

  FitResult result;
  FitSummary& summary = result.summary;
  Solution start;
  start.layout.tau0 = curve.rate_hz > 0.0 ? 1.0 / curve.rate_hz : context.points.front().tau;
  for (const TermInfo& entry : term_table())
    if (options.terms.contains(entry.id)) start.layout.terms.push_back(entry.id);
  start.layout.lines = options.lines;
  start.theta = detail::start_values(context.points, start.layout,
                                     detail::make_bounds(context.points, start.layout));
  const Solution final = select_terms(context, std::move(start), summary.dropped, summary.dropped_lines);

  summary.terms_tried = options.terms;
  summary.solves = context.solves;
  summary.points = context.n();
  summary.parameters = final.layout.parameters();
  summary.converged = final.summary.termination_type == ceres::CONVERGENCE;
  summary.iterations = static_cast<int>(final.summary.iterations.size());
  summary.termination = final.summary.message;
  summary.chi2 = final.chi2;
  const int dof = summary.points - summary.parameters;
  summary.reduced_chi2 = dof > 0 ? final.chi2 / dof : 0.0;
  summary.covariance_scale = options.scale_by_reduced_chi2 ? std::max(1.0, summary.reduced_chi2) : 1.0;
  if (!final.covariance)
    summary.warnings.push_back("the covariance could not be computed (the terms are not separately determined by "
                               "this curve); sigmas are reported as 0");
  result.model = model_of(final, curve, summary.covariance_scale, summary);
  weigh_candidates(context, curve, result);
  judge(summary, options);
  return result;
}

void validate(const allan::AllanCurve& curve, const FitOptions& options) {
  if (curve.deviation != allan::Deviation::adev && curve.deviation != allan::Deviation::oadev)
    throw UsageError("the noise fit needs an adev or oadev curve (the IEEE 952 model is the Allan variance), not " +
                     allan::to_string(curve.deviation));
  if (options.terms.empty()) throw UsageError("the noise fit needs at least one term");
  for (const TermInfo& entry : term_table())
    if (entry.shapes && options.terms.contains(entry.id) && !options.terms.contains(*entry.shapes))
      throw UsageError("the noise term " + std::string(entry.name) + " (" + std::string(entry.description) +
                       ") needs " + std::string(to_string(*entry.shapes)));
  if (options.tau_min && options.tau_max && !(*options.tau_min <= *options.tau_max))
    throw UsageError("fit range: tmin " + format_number(*options.tau_min, digits::measured) + " is above tmax " +
                     format_number(*options.tau_max, digits::measured));
  if (!(options.keep_level > 0.0 && options.keep_level < 1.0)) throw UsageError("keep_level must be in (0, 1)");
  if (!(options.octave_correlation >= 0.0 && options.octave_correlation < 1.0))
    throw UsageError("octave_correlation must be in [0, 1)");
}

}  // namespace

FitOptions FitOptions::real_sensor() {
  FitOptions options;
  options.terms = TermSet::real_sensor();
  options.raise_tau_min_when_poor = true;
  return options;
}

FitResult fit(const allan::AllanCurve& curve, const FitOptions& options) {
  validate(curve, options);
  FitResult result = fit_range(curve, options, options.tau_min);
  if (result.summary.good || !options.raise_tau_min_when_poor) return result;
  // Automatic lower bound: the first taus are where a sensor's filters act and where edf is largest, so a shape the
  // model lacks there forces the whole fit. Raise the bound one point at a time while it stays short.
  const std::vector<Point> all = detail::prepare(curve, options.tau_min, options.tau_max);
  const int parameters = result.summary.parameters;
  for (std::size_t first = 1; first < all.size() && all[first].tau <= options.max_automatic_tau_min * (1 + 1e-12);
       ++first) {
    if (static_cast<int>(all.size() - first) < parameters + 4) break;
    FitResult raised = fit_range(curve, options, all[first].tau);
    if (!raised.summary.good) continue;
    // Issue 19: a shorter curve that no longer shows the white noise is no better description of the sensor (a
    // periodic line made the fit shed N this way); the bound may only rise while N stays.
    if (result.model.has(Term::N) && !raised.model.has(Term::N)) break;
    raised.summary.tau_min = all[first].tau;
    raised.summary.tau_min_reason =
        "automatic lower bound: the fit from " + format_number(all.front().tau, digits::measured) +
        " s was poor (reduced chi^2 " + format_number(result.summary.reduced_chi2, digits::measured) +
        ", p = " + format_number(result.summary.p_value, digits::measured) + "); from " +
        format_number(all[first].tau, digits::measured) + " s it is good (the sensor's filters shape the shorter taus)";
    return raised;
  }
  return result;
}

}  // namespace imutk::noise
