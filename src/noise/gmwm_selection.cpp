#include "imutk/noise/gmwm_selection.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>

#include "bounded_solve.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/noise/gmwm_process.hpp"

namespace imutk::noise {
namespace {

const Term ar1_names[] = {Term::GM, Term::GM2, Term::GM3};

// Every candidate of the largest set `terms`, the largest first.
std::vector<TermSet> candidate_sets(TermSet terms) {
  std::vector<Term> power;
  for (Term t : {Term::Q, Term::N, Term::K, Term::R})
    if (terms.contains(t)) power.push_back(t);
  int ar1 = 0;
  for (Term t : ar1_names) ar1 += terms.contains(t) ? 1 : 0;
  const bool filter = terms.contains(Term::LP) && terms.contains(Term::N);
  std::vector<TermSet> sets;
  for (unsigned mask = (1u << power.size()); mask-- > 0;)
    for (int k = ar1; k >= 0; --k)
      for (int lp = filter ? 1 : 0; lp >= 0; --lp) {
        TermSet s = TermSet::none();
        for (std::size_t i = 0; i < power.size(); ++i)
          if ((mask >> i) & 1u) s.insert(power[i]);
        if (lp && !s.contains(Term::N)) continue;
        if (lp) s.insert(Term::LP);
        for (int i = 0; i < k; ++i) s.insert(ar1_names[i]);
        if (!s.empty()) sets.push_back(s);
      }
  return sets;
}

int parameter_count(TermSet set) {
  int p = 0;
  for (const TermInfo& entry : term_table())
    if (set.contains(entry.id)) p += static_cast<int>(entry.parameters.size());
  return p;
}

// The GMWM result in the Allan fit's shape, so that every output of allan-variance --fit reads it unchanged.
FitResult as_fit_result(const GmwmSelection& s, const GmwmSelectionOptions& options, TermSet tried) {
  FitResult r;
  r.model = s.selected.model;
  FitSummary& m = r.summary;
  m.converged = s.selected.converged;
  m.iterations = s.selected.iterations;
  m.solves = static_cast<int>(s.candidates.size()) + 2;
  m.termination = s.selected.termination;
  m.points = s.selected.levels;
  m.parameters = s.selected.parameters;
  m.chi2 = s.selected.objective;
  const int dof = m.points - m.parameters;
  m.reduced_chi2 = dof > 0 ? m.chi2 / dof : 0.0;
  m.covariance_scale = s.selected.covariance_scale;
  m.p_value = dof > 0 ? boost::math::cdf(boost::math::complement(boost::math::chi_squared_distribution<double>(dof), m.chi2)) : 1.0;
  m.good = m.p_value >= options.poor_p_value;
  m.terms_tried = tried;
  m.tau_min = std::nullopt;
  const auto& vanished = s.selected.vanished;
  for (const TermInfo& entry : term_table())
    if (tried.contains(entry.id) && !r.model.has(entry.id)) {
      if (std::find(vanished.begin(), vanished.end(), entry.id) != vanished.end() ||
          (entry.shapes && std::find(vanished.begin(), vanished.end(), *entry.shapes) != vanished.end()))
        m.dropped.push_back({entry.id, DropReason::vanished,
                             "vanished: the GMWM left it on its lower bound (under 1e-8 of the wavelet variance)"});
      else
        m.dropped.push_back({entry.id, DropReason::not_supported,
                             "not selected: the candidate with it has a larger WVIC (the GMWM's criterion)"});
    }
  const double best = s.candidates.front().wvic;
  double total = 0.0;
  for (const GmwmCandidate& c : s.candidates) total += std::exp(-0.5 * (c.wvic - best));
  for (const GmwmCandidate& c : s.candidates) {
    const double weight = std::exp(-0.5 * (c.wvic - best)) / total;  // Akaike weights of the WVIC
    if (weight >= 1e-3) m.candidates.push_back({c.terms, {}, c.objective, c.parameters, weight});
  }
  if (!s.selected.converged) m.warnings.push_back("GMWM: Ceres did not converge: " + s.selected.termination);
  if (!s.selected.covariance_ok && !s.bootstrap)
    m.warnings.push_back("GMWM: the covariance of the parameters could not be computed");
  // A line whose amplitude ended on its lower limit vanished, as a term does: dropped, with the reason.
  std::erase_if(r.model.sinusoids, [&](const Sinusoid& line) {
    if (line.amplitude.limit != RangeLimit::lower) return false;
    m.dropped_lines.push_back({line.frequency, DropReason::vanished,
                               "vanished: the GMWM left its amplitude on its lower bound (under 1e-8 of the wavelet "
                               "variance)"});
    return true;
  });
  for (std::string& w : limit_warnings(r.model)) m.warnings.push_back(std::move(w));
  for (const auto& [term, values] : r.model.terms)
    for (const Estimate& e : values)
      if (e.sigma > e.value) {
        m.warnings.push_back(std::string(to_string(term)) + ": its sigma exceeds its value");
        break;
      }
  if (!m.good)
    m.warnings.push_back("poor GMWM fit: chi^2 " + std::to_string(m.chi2) + " on " + std::to_string(dof) +
                         " degrees of freedom; the model misses part of the wavelet variance");
  return r;
}

// One function: the steps of the header's procedure in order (weights, candidates, selection, refit, result).
GmwmSelection select_on(const allan::WaveletVariance& wv, const std::string& channel, const std::string& units,
                        const GmwmSelectionOptions& options, const ProgressCallback& progress) {
  GmwmSelection out;
  out.wavelet = wv;
  const int levels = static_cast<int>(out.wavelet.levels.size());
  std::vector<TermSet> sets = options.select ? candidate_sets(options.terms) : std::vector<TermSet>{options.terms};
  const auto lines = static_cast<int>(options.estimate.lines.size());  // every candidate has the lines
  std::erase_if(sets, [&](TermSet s) { return parameter_count(s) + lines >= levels; });
  if (sets.empty())
    throw InputError("GMWM: " + std::to_string(levels) + " wavelet-variance levels are too few for any candidate model");
  GmwmOptions estimate = options.estimate;
  // Omega shared by the candidates: from the largest one fitted with the diagonal weights.
  estimate.terms = sets.front();
  const GmwmFit largest = gmwm_estimate(out.wavelet, estimate, diagonal_weights(out.wavelet), channel, units);
  const GmwmWeights shared = model_weights(out.wavelet, largest.model);
  std::size_t done = 0;
  estimate.covariance = false;
  for (TermSet set : sets) {
    estimate.terms = set;
    const GmwmFit fit = gmwm_estimate(out.wavelet, estimate, shared, channel, units);
    out.candidates.push_back({set, fit.parameters, fit.objective, fit.objective + 2.0 * fit.parameters, fit.converged});
    report_progress(progress, static_cast<double>(++done) / static_cast<double>(sets.size()), "GMWM selection");
  }
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const GmwmCandidate& a, const GmwmCandidate& b) { return a.wvic < b.wvic; });
  // The selected model, refitted with Omega from its own first fit.
  estimate.terms = out.candidates.front().terms;
  estimate.covariance = options.estimate.covariance;
  const GmwmFit first = gmwm_estimate(out.wavelet, estimate, shared, channel, units);
  out.weights = model_weights(out.wavelet, first.model);
  out.selected = gmwm_estimate(out.wavelet, estimate, out.weights, channel, units);
  out.result = as_fit_result(out, options, options.terms);
  return out;
}

// The selected model's sigmas replaced by the parametric bootstrap's (the result rebuilt with them, its automatic
// first level kept).
void bootstrap_sigmas(GmwmSelection& out, std::span<const std::size_t> breaks, const GmwmSelectionOptions& options) {
  GmwmOptions estimate = options.estimate;
  estimate.terms = out.candidates.front().terms;
  out.bootstrap =
      gmwm_bootstrap(out.wavelet, breaks, out.selected, estimate, out.weights, options.wavelet, options.bootstrap);
  out.selected.model = with_bootstrap_sigmas(out.selected.model, *out.bootstrap);
  const FitSummary before = out.result.summary;
  out.result = as_fit_result(out, options, options.terms);
  out.result.summary.tau_min = before.tau_min;
  out.result.summary.tau_min_reason = before.tau_min_reason;
  for (const GmwmParameterSigma& p : out.bootstrap->parameters)
    if (p.one_sided != RangeLimit::none) {
      const bool upper = p.one_sided == RangeLimit::upper;
      const std::string units =
          p.line >= 0 ? out.selected.model.units : native_units(p.term, out.selected.model.units, p.parameter);
      out.result.summary.warnings.push_back(
          "GMWM: " + gmwm_parameter_name(out.selected.model, p.term, p.parameter, p.line) +
          " is bounded on one side only: " + (upper ? ">= " : "<= ") + format_number(p.bound, digits::measured) + " " +
          units + " (2 sigma; " + std::to_string(p.at_limit) + " of " + std::to_string(p.replicates) +
          " bootstrap replicates on its " + (upper ? "upper" : "lower") + " limit), not the symmetric +- sigma");
    }
}

// Levels outside the fit range left out.
void limit_to_range(allan::WaveletVariance& wv, const GmwmSelectionOptions& options) {
  constexpr double slack = 1e-9;  // a bound given as a level's tau keeps that level
  std::erase_if(wv.levels, [&](const allan::WaveletLevel& l) {
    return (options.tau_min && l.tau < *options.tau_min * (1.0 - slack)) ||
           (options.tau_max && l.tau > *options.tau_max * (1.0 + slack));
  });
  if (wv.levels.size() < 2)
    throw InputError("GMWM: the fit range keeps " + std::to_string(wv.levels.size()) +
                     " wavelet-variance level(s) of " + format_number(wv.tau0, digits::measured) +
                     " s x 2^k; widen it (at least 2 levels, more than the model's parameters)");
}

}  // namespace

GmwmUncertainty parse_gmwm_uncertainty(const std::string& name) {
  if (name == "automatic") return GmwmUncertainty::automatic;
  if (name == "asymptotic") return GmwmUncertainty::asymptotic;
  if (name == "bootstrap") return GmwmUncertainty::bootstrap;
  throw UsageError("unknown GMWM uncertainty '" + name + "' (expected automatic, asymptotic or bootstrap)");
}

GmwmSelectionOptions::GmwmSelectionOptions() : terms(gmwm_terms()) {}

GmwmSelection gmwm_select(std::span<const double> samples, double rate_hz, const std::string& channel,
                          const std::string& units, const GmwmSelectionOptions& options,
                          const ProgressCallback& progress, std::span<const std::size_t> breaks) {
  allan::WaveletVariance wv = allan::haar_wavelet_variance(samples, rate_hz, options.wavelet, breaks);
  limit_to_range(wv, options);
  GmwmSelection out = select_on(wv, channel, units, options, progress);
  const double first_tau = wv.levels.front().tau;
  const double first_p = out.result.summary.p_value;
  // A poor fit: the first levels may be shaped by filters the model lacks (as the Allan fit's automatic bound), while
  // some candidate keeps more levels than parameters.
  int fewest = std::numeric_limits<int>::max();
  for (TermSet set : options.select ? candidate_sets(options.terms) : std::vector<TermSet>{options.terms})
    fewest = std::min(fewest, parameter_count(set) + static_cast<int>(options.estimate.lines.size()));
  while (options.raise_first_level_when_poor && !options.tau_min && !out.result.summary.good &&
         static_cast<int>(wv.levels.size()) - 1 > fewest && wv.levels[1].tau <= options.max_automatic_tau_min) {
    wv.levels.erase(wv.levels.begin());
    GmwmSelection next = select_on(wv, channel, units, options, progress);
    const bool better = next.result.summary.p_value > out.result.summary.p_value;
    if (!better && !next.result.summary.good) continue;
    out = std::move(next);
    out.result.summary.tau_min = wv.levels.front().tau;
    out.result.summary.tau_min_reason =
        "automatic first level: the GMWM from " + format_number(first_tau, digits::measured) + " s was poor (p = " +
        format_number(first_p, digits::measured) + "); from " + format_number(wv.levels.front().tau, digits::measured) +
        " s p = " + format_number(out.result.summary.p_value, digits::measured) +
        " (the sensor's filters shape the shorter scales)";
  }
  if (options.tau_min) out.result.summary.tau_min = wv.levels.front().tau;
  out.trust = asymptotic_trust(out.selected, options.trust);
  const bool affordable =
      static_cast<double>(samples.size()) * options.bootstrap.replicates < options.bootstrap_budget_samples;
  const bool bootstrap = options.uncertainty == GmwmUncertainty::bootstrap ||
                         (options.uncertainty == GmwmUncertainty::automatic && !out.trust.trusted && affordable);
  if (bootstrap) bootstrap_sigmas(out, breaks, options);  // also where the asymptotic covariance is singular
  else if (options.uncertainty == GmwmUncertainty::automatic && !out.trust.trusted)
    out.result.summary.warnings.push_back("GMWM: asymptotic sigmas kept although the diagnostic does not trust " +
                                          out.trust.reason + ": a bootstrap of " + std::to_string(samples.size()) +
                                          " samples exceeds the budget; --gmwm-uncertainty bootstrap forces it");
  return out;
}

}  // namespace imutk::noise
