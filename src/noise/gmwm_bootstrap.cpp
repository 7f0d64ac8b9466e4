#include "imutk/noise/gmwm_bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/core/quantile.hpp"
#include "imutk/noise/gmwm_process.hpp"

namespace imutk::noise {
namespace {

const Term ar1_names[] = {Term::GM, Term::GM2, Term::GM3};

bool is_ar1(Term t) { return info(t).role == FitRole::correlated; }

// The share of a normal distribution within 2 sigma of its mean.
constexpr double two_sigma_share = 0.954499736103642;

// The model's (term, parameter) pairs in its order: the layout of a replicate's draw.
std::vector<std::pair<Term, std::size_t>> flatten(const NoiseModel& model) {
  std::vector<std::pair<Term, std::size_t>> out;
  for (const auto& [term, values] : model.terms)
    for (std::size_t p = 0; p < values.size(); ++p) out.emplace_back(term, p);
  return out;
}

// A replicate's estimate of one parameter and the limit of the fit's range it ended on (none inside it).
struct Replicated {
  double value = 0.0;
  RangeLimit limit = RangeLimit::none;
};

// A replicate's estimate of each fitted parameter. A term the replicate left out vanished there: its amplitude
// is 0, its correlation time (and LP's bandwidth) undetermined. AR(1) processes are matched by correlation time:
// in order when the replicate has as many, else each fitted one takes the nearest free one (names shift when one
// vanishes).
std::vector<std::optional<Replicated>> draw(const NoiseModel& fitted, const NoiseModel& replicate) {
  std::vector<std::pair<double, double>> mine;  // (sigma, time) by ascending time
  std::vector<std::pair<Replicated, Replicated>> theirs;
  for (Term t : ar1_names) {
    if (fitted.has(t)) mine.emplace_back(fitted.get(t, 0)->value, fitted.get(t, 1)->value);
    if (replicate.has(t)) {
      const Estimate s = *replicate.get(t, 0), time = *replicate.get(t, 1);
      theirs.push_back({{s.value, s.limit}, {time.value, time.limit}});
    }
  }
  std::vector<std::optional<std::size_t>> match(mine.size());
  std::vector<bool> used(theirs.size(), false);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (mine.size() == theirs.size()) {
      match[i] = i;
      continue;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < theirs.size(); ++j) {
      const double d = std::abs(std::log(theirs[j].second.value / mine[i].second));
      if (!used[j] && d < nearest) nearest = d, match[i] = j;
    }
    if (match[i]) used[*match[i]] = true;
  }
  std::vector<std::optional<Replicated>> out;
  for (std::size_t l = 0; l < fitted.sinusoids.size(); ++l)
    if (l < replicate.sinusoids.size())
      out.emplace_back(Replicated{replicate.sinusoids[l].amplitude.value, replicate.sinusoids[l].amplitude.limit});
    else
      out.emplace_back(std::nullopt);
  for (const auto& [term, p] : flatten(fitted)) {
    if (is_ar1(term)) {
      const auto i =
          static_cast<std::size_t>(std::find(std::begin(ar1_names), std::end(ar1_names), term) - std::begin(ar1_names));
      const std::optional<std::size_t> j = match[i];
      if (j)
        out.emplace_back(p == 0 ? theirs[*j].first : theirs[*j].second);
      else
        out.emplace_back(p == 0 ? std::optional<Replicated>(Replicated{}) : std::nullopt);
    } else if (const auto e = replicate.get(term, p)) {
      out.emplace_back(Replicated{e->value, e->limit});
    } else {
      out.emplace_back(term == Term::LP ? std::nullopt : std::optional<Replicated>(Replicated{}));
    }
  }
  return out;
}

using Draws = std::vector<std::optional<std::vector<std::optional<Replicated>>>>;

// Entry k of the replicates' draws against the fitted estimate e: the robust sigma, the replicates on a limit and,
// where more than the tail of a 2-sigma interval end on one limit, the one-sided bound (the header's rules).
GmwmParameterSigma summarize(const Draws& draws, std::size_t k, const Estimate& e, double inflation) {
  GmwmParameterSigma s;
  s.asymptotic = e.sigma;
  std::vector<double> distance, values;
  int upper = 0, lower = 0;
  for (const auto& d : draws)
    if (d && (*d)[k]) {
      const Replicated& x = *(*d)[k];
      distance.push_back(std::abs(x.value - e.value));
      values.push_back(x.value);
      upper += x.limit == RangeLimit::upper ? 1 : 0;
      lower += x.limit == RangeLimit::lower ? 1 : 0;
    }
  s.replicates = static_cast<int>(values.size());
  s.at_limit = upper + lower;
  if (s.replicates == 0) return s;
  std::sort(distance.begin(), distance.end());
  std::sort(values.begin(), values.end());
  s.bootstrap = inflation * 0.5 * quantile_sorted(distance, two_sigma_share);
  const double tail = 0.5 * (1.0 - two_sigma_share) * s.replicates;
  if (upper > tail && upper >= lower) {
    s.one_sided = RangeLimit::upper;
    s.bound = quantile_sorted(values, 0.5 * (1.0 - two_sigma_share));
  } else if (lower > tail) {
    s.one_sided = RangeLimit::lower;
    s.bound = quantile_sorted(values, 0.5 * (1.0 + two_sigma_share));
  }
  return s;
}

}  // namespace

GmwmBootstrap gmwm_bootstrap(const allan::WaveletVariance& wv, std::span<const std::size_t> breaks, const GmwmFit& fit,
                             const GmwmOptions& options, const GmwmWeights& weights,
                             const allan::WaveletVarianceOptions& wavelet, const GmwmBootstrapOptions& bootstrap) {
  if (bootstrap.replicates < 2) throw UsageError("GMWM bootstrap: needs at least 2 replicates");
  if (wv.levels.empty()) throw UsageError("GMWM bootstrap: the wavelet variance has no levels");
  const auto replicates = static_cast<std::size_t>(bootstrap.replicates);
  const int first = wv.levels.front().level, last = wv.levels.back().level;
  GmwmOptions estimate = options;
  estimate.covariance = false;
  Draws draws(replicates);
  parallel_for(
      replicates,
      [&](std::size_t r, std::size_t) {
        const std::vector<double> y =
            gmwm_simulate(fit.model, static_cast<std::size_t>(wv.samples), bootstrap.seed + r);
        allan::WaveletVariance simulated = allan::haar_wavelet_variance(y, 1.0 / wv.tau0, wavelet, breaks);
        std::erase_if(simulated.levels,
                      [&](const allan::WaveletLevel& l) { return l.level < first || l.level > last; });
        if (simulated.levels.size() != wv.levels.size()) return;
        try {
          draws[r] =
              draw(fit.model, gmwm_estimate(simulated, estimate, weights, fit.model.channel, fit.model.units).model);
        } catch (const ComputationError&) {
          // A replicate Ceres cannot solve is left out and counted.
        }
      },
      bootstrap.threads);
  GmwmBootstrap out;
  out.replicates = bootstrap.replicates;
  out.seed = bootstrap.seed;
  for (const auto& d : draws) out.failed += d ? 0 : 1;
  if (2 * out.failed > out.replicates)
    throw ComputationError("GMWM bootstrap: " + std::to_string(out.failed) + " of " + std::to_string(out.replicates) +
                           " replicates could not be estimated");
  const double inflation = std::sqrt(fit.covariance_scale);
  const auto parameters = flatten(fit.model);
  const std::size_t lines = fit.model.sinusoids.size();  // the draws' first entries
  for (std::size_t k = 0; k < lines + parameters.size(); ++k) {
    const bool line = k < lines;
    const Estimate e = line ? fit.model.sinusoids[k].amplitude
                            : *fit.model.get(parameters[k - lines].first, parameters[k - lines].second);
    GmwmParameterSigma s = summarize(draws, k, e, inflation);
    s.term = line ? Term::N : parameters[k - lines].first;
    s.parameter = line ? 0 : parameters[k - lines].second;
    s.line = line ? static_cast<int>(k) : -1;
    out.parameters.push_back(s);
  }
  return out;
}

NoiseModel with_bootstrap_sigmas(NoiseModel model, const GmwmBootstrap& bootstrap) {
  for (const GmwmParameterSigma& s : bootstrap.parameters)
    if (s.line >= 0) {
      Estimate& amplitude = model.sinusoids.at(static_cast<std::size_t>(s.line)).amplitude;
      if (amplitude.limit == RangeLimit::none) amplitude.sigma = s.bootstrap;
    } else if (model.has(s.term) && s.parameter < model.terms[s.term].size() &&
               model.terms[s.term][s.parameter].limit == RangeLimit::none)
      model.terms[s.term][s.parameter].sigma = s.bootstrap;
  return model;
}

}  // namespace imutk::noise
