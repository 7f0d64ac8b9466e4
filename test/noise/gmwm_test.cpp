// The GMWM (issue 20): each process's exact wavelet variance against the integral of its spectrum through the Haar
// filter (two independent derivations), the estimator on long generated logs, the selection, and its refusals.
#include "imutk/noise/gmwm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "composite_process.hpp"
#include "imutk/core/error.hpp"
#include "imutk/noise/gmwm_process.hpp"
#include "imutk/noise/gmwm_report.hpp"
#include "imutk/noise/gmwm_selection.hpp"

namespace imutk::noise {
namespace {

constexpr double tau0 = 0.01;

NoiseModel one_term(Term term, std::vector<Estimate> values) {
  NoiseModel m;
  m.sample_interval = tau0;
  m.set(term, std::move(values));
  return m;
}

// nu^2 = int_{-1/2}^{1/2} |H_j|^2 S df on a fine grid.
double integrated(const NoiseModel& model, long m) {
  const int n = 1 << 20;
  double sum = 0.0;
  // log-spaced in f: the random walk's spectrum is steep at 0.
  const double low = 1e-9, ratio = std::pow(0.5 / low, 1.0 / n);
  double f0 = 0.0, f = low;
  for (int i = 0; i < n; ++i, f *= ratio) {
    const double mid = std::sqrt(f * f * ratio);
    sum += 2.0 * allan::haar_squared_gain(m, mid) * gmwm_spectrum(model, mid) * (f * ratio - f0);
    f0 = f * ratio;
  }
  return sum;
}

TEST(GmwmProcess, WaveletVarianceIsTheSpectrumThroughTheHaarFilter) {
  NoiseModel lp = one_term(Term::N, {{0.01, 0, ""}});
  lp.set(Term::LP, {{15.0, 0, ""}});
  const std::vector<std::pair<std::string, NoiseModel>> models{
      {"N", one_term(Term::N, {{0.01, 0, ""}})},
      {"Q", one_term(Term::Q, {{2e-4, 0, ""}})},
      {"K", one_term(Term::K, {{3e-4, 0, ""}})},
      {"GM short", one_term(Term::GM, {{0.01, 0, ""}, {0.05, 0, ""}})},
      {"GM3 long", one_term(Term::GM3, {{0.003, 0, ""}, {200.0, 0, ""}})},
      {"N through LP", lp}};
  for (const auto& [name, model] : models)
    for (long m : {1L, 2L, 16L, 256L, 4096L}) {
      const Term term = model.terms.begin()->first;
      const double exact = gmwm_variance(model, term, m * tau0);
      EXPECT_NEAR(integrated(model, m) / exact, 1.0, 2e-3) << name << " m " << m;
    }
  // Drift: a ramp R tau0 t has W = R tau / 2 at every t.
  const NoiseModel drift = one_term(Term::R, {{1e-3, 0, ""}});
  EXPECT_DOUBLE_EQ(gmwm_variance(drift, Term::R, 2.0), 1e-6 * 4.0 / 4.0);
  EXPECT_THROW((void)gmwm_variance(one_term(Term::B, {{0.01, 0, ""}}), Term::B, 1.0), UsageError);
}

TEST(GmwmProcess, AllanVarianceOfTheGaussMarkovTermIsTwiceTheWaveletVarianceForSlowProcesses) {
  // The noise table's GM variance is the continuous-time average; sampled at tau0 << T it is the AR(1)'s.
  const NoiseModel gm = one_term(Term::GM, {{0.01, 0, ""}, {50.0, 0, ""}});
  for (double tau : {1.0, 10.0, 100.0})
    EXPECT_NEAR(allan_variance(gm, tau) / (2.0 * gmwm_variance(gm, Term::GM, tau)), 1.0, 2e-3) << tau;
}

test::CompositeSpec three_ar1() {
  test::CompositeSpec s;
  s.white = 0.005;
  s.walk = 2e-5;
  s.ar1 = {{0.002, 0.5}, {0.001, 20.0}, {0.0008, 300.0}};
  return s;
}

TEST(Gmwm, RecoversThreeGaussMarkovProcessesWhiteNoiseAndRandomWalk) {
  const test::CompositeSpec spec = three_ar1();
  const std::vector<double> x = test::simulate(spec, 1'000'000, 11);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = TermSet::none();
  for (Term t : {Term::N, Term::K, Term::GM, Term::GM2, Term::GM3}) options.terms.insert(t);
  options.uncertainty = GmwmUncertainty::asymptotic;  // the estimator's own sigmas, judged here
  const GmwmSelection s = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  const NoiseModel truth = spec.model();
  EXPECT_TRUE(s.selected.converged);
  for (const auto& [term, values] : truth.terms)
    for (std::size_t p = 0; p < values.size(); ++p) {
      const Estimate e = *s.selected.model.get(term, p);
      EXPECT_GT(e.sigma, 0.0);
      EXPECT_LT(std::abs(e.value - values[p].value), 3.0 * e.sigma)
          << to_string(term) << "[" << p << "] " << e.value << " +- " << e.sigma << " truth " << values[p].value;
    }
  EXPECT_GT(s.result.summary.p_value, 1e-3);
}

TEST(Gmwm, SelectsTheTrueModelWhenItsTermsShowClearly) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.walk = 2e-4;
  spec.ar1 = {{0.003, 2.0}};
  const std::vector<double> x = test::simulate(spec, 400'000, 5);
  GmwmSelectionOptions options;
  options.terms = TermSet::none();
  for (Term t : {Term::Q, Term::N, Term::K, Term::R, Term::GM, Term::GM2}) options.terms.insert(t);
  options.uncertainty = GmwmUncertainty::asymptotic;  // the selection is under test, not the sigmas
  const GmwmSelection s = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  EXPECT_EQ(to_string(s.candidates.front().terms), "N,K,GM");
  // Q, R and GM2 are listed as not selected, and each candidate's WVIC is its objective + 2p.
  EXPECT_EQ(s.result.summary.dropped.size(), 3u);
  for (const GmwmCandidate& c : s.candidates) EXPECT_DOUBLE_EQ(c.wvic, c.objective + 2.0 * c.parameters);
  EXPECT_EQ(s.candidates.size(), 16u * 3u - 1u);
}

// The bootstrap's logs: each process simulated has the wavelet variance of gmwm_process.hpp (to the chi-square
// scatter of the estimate, 4 sigma, at the levels with at least 50 degrees of freedom).
TEST(GmwmProcess, SimulatedLogHasTheModelsWaveletVariance) {
  NoiseModel model;
  model.sample_interval = tau0;
  model.set(Term::N, {{0.005, 0, ""}});
  model.set(Term::LP, {{20.0, 0, ""}});
  model.set(Term::Q, {{2e-5, 0, ""}});
  model.set(Term::K, {{1e-4, 0, ""}});
  model.set(Term::GM, {{0.003, 0, ""}, {2.0, 0, ""}});
  const std::vector<double> y = gmwm_simulate(model, 1'000'000, 3);
  EXPECT_EQ(y, gmwm_simulate(model, 1'000'000, 3));
  const allan::WaveletVariance wv = allan::haar_wavelet_variance(y, 1.0 / tau0);
  int checked = 0;
  for (const allan::WaveletLevel& l : wv.levels) {
    if (l.edf < 50.0) continue;
    double expected = 0.0;
    for (Term t : {Term::N, Term::Q, Term::K, Term::GM}) expected += gmwm_variance(model, t, l.tau);
    EXPECT_NEAR(l.variance / expected, 1.0, 4.0 * std::sqrt(2.0 / l.edf)) << l.tau;
    ++checked;
  }
  EXPECT_GE(checked, 10);
  model.sample_interval = 0.0;
  EXPECT_THROW((void)gmwm_simulate(model, 10, 1), UsageError);
}

// The bootstrap's sigmas do not depend on the thread count, replace the asymptotic ones (kept beside them), and are
// what the automatic choice takes where the diagnostic does not trust the asymptotic ones (a 20 s process in 100 s)
// and the bootstrap fits its budget.
TEST(GmwmBootstrap, ReproducibleOnAnyThreadCountAndChosenByLength) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.ar1 = {{0.003, 0.5}, {0.002, 20.0}};
  const std::vector<double> x = test::simulate(spec, 10'000, 8);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = parse_terms("N,GM,GM2");
  options.bootstrap.replicates = 40;
  options.bootstrap.threads = 1;
  const GmwmSelection one = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  options.bootstrap.threads = 2;
  const GmwmSelection two = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  ASSERT_TRUE(one.bootstrap && two.bootstrap);
  ASSERT_EQ(one.bootstrap->parameters.size(), 5u);
  for (std::size_t k = 0; k < one.bootstrap->parameters.size(); ++k) {
    const GmwmParameterSigma& p = one.bootstrap->parameters[k];
    EXPECT_EQ(p.bootstrap, two.bootstrap->parameters[k].bootstrap);
    EXPECT_GT(p.bootstrap, 0.0);
    // A parameter on a limit of the fit's range keeps no sigma (reported as the limit); the others take the
    // bootstrap's.
    const Estimate e = *one.selected.model.get(p.term, p.parameter);
    EXPECT_EQ(e.sigma, e.limit == RangeLimit::none ? p.bootstrap : 0.0);
    EXPECT_EQ(one.result.model.get(p.term, p.parameter)->sigma, e.sigma);
  }
  options.bootstrap_budget_samples = 1e5;  // 40 replicates of 10^4 samples are over it: asymptotic, with a warning
  const GmwmSelection over = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  EXPECT_FALSE(over.bootstrap);
  ASSERT_FALSE(over.trust.trusted);
  EXPECT_NE(over.result.summary.warnings.back().find("exceeds the budget"), std::string::npos);
  options.uncertainty = GmwmUncertainty::bootstrap;
  EXPECT_TRUE(gmwm_select(x, spec.rate_hz, "g", "deg/s", options).bootstrap);
  EXPECT_EQ(parse_gmwm_uncertainty("asymptotic"), GmwmUncertainty::asymptotic);
  EXPECT_THROW((void)parse_gmwm_uncertainty("jackknife"), UsageError);
}

// A low-pass far above Nyquist (3 x: phi = exp(-3 pi) = 8e-5, all but white) on a short log: the diagnostic does not
// trust LP (gmwm_trust.hpp's filter rule, however small its sigma), the bootstrap's replicates reach LP's upper limit
// (the "no filter" end), and the interval is reported as one-sided, in the bootstrap's entry, the warnings, the
// table's lines and the JSON. A filter at a quarter of Nyquist on a long log keeps its asymptotic sigma.
TEST(GmwmBootstrap, AFilterAboveNyquistIsBoundedOnOneSide) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.bandwidth_hz = 150.0;
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = parse_terms("N,LP");
  options.bootstrap.replicates = 40;
  const GmwmSelection s = gmwm_select(test::simulate(spec, 10'000, 3), spec.rate_hz, "g", "deg/s", options);
  ASSERT_TRUE(s.bootstrap);
  ASSERT_FALSE(s.trust.trusted);
  EXPECT_NE(s.trust.reason.find("x Nyquist, above 1)"), std::string::npos) << s.trust.reason;
  const GmwmParameterSigma& lp = s.bootstrap->parameters.back();
  ASSERT_EQ(lp.term, Term::LP);
  ASSERT_EQ(s.selected.model.get(Term::LP)->limit, RangeLimit::none);
  EXPECT_GT(100 * lp.at_limit, 228 * lp.replicates / 100);
  EXPECT_EQ(lp.one_sided, RangeLimit::upper);
  EXPECT_GT(lp.bound, 0.0);
  EXPECT_LT(lp.bound, s.selected.model.get(Term::LP)->value);
  const auto& warnings = s.result.summary.warnings;
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("LP is bounded on one side only: >= ") != std::string::npos;
  }));
  EXPECT_NE(gmwm_lines(s).find("GMWM one-sided: LP >= "), std::string::npos);
  const nlohmann::json entry = to_json(s)["uncertainty"]["parameters"].back();
  EXPECT_EQ(entry["one_sided"], "upper");
  EXPECT_EQ(entry["bound"].get<double>(), lp.bound);
  EXPECT_EQ(entry["at_limit"].get<int>(), lp.at_limit);
  EXPECT_TRUE(to_json(s)["uncertainty"]["parameters"].front()["one_sided"].is_null());

  spec.bandwidth_hz = 12.5;
  options.uncertainty = GmwmUncertainty::asymptotic;
  const GmwmSelection slow = gmwm_select(test::simulate(spec, 100'000, 3), spec.rate_hz, "g", "deg/s", options);
  EXPECT_TRUE(slow.trust.trusted) << slow.trust.reason;
}

// --fit-range: only the levels within it, a given first level kept even when the fit is poor; a range with fewer
// than two levels is refused.
TEST(Gmwm, HonoursTheFitRange) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.bandwidth_hz = 5.0;  // a low-pass the model below lacks: poor from the first level
  spec.ar1 = {{0.003, 2.0}};
  const std::vector<double> x = test::simulate(spec, 200'000, 4);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = parse_terms("N,GM");
  options.uncertainty = GmwmUncertainty::asymptotic;
  options.tau_min = 0.1;
  options.tau_max = 100.0;
  const GmwmSelection s = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  ASSERT_FALSE(s.wavelet.levels.empty());
  EXPECT_DOUBLE_EQ(s.wavelet.levels.front().tau, 0.16);
  EXPECT_DOUBLE_EQ(s.wavelet.levels.back().tau, 81.92);
  EXPECT_EQ(s.result.summary.points, static_cast<int>(s.wavelet.levels.size()));
  ASSERT_TRUE(s.result.summary.tau_min);
  EXPECT_DOUBLE_EQ(*s.result.summary.tau_min, 0.16);
  // Above the 5 Hz filter (32 ms) N is nearer the truth than from every level (the first levels left in).
  options.tau_min = options.tau_max = std::nullopt;
  options.raise_first_level_when_poor = false;
  const GmwmSelection all = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  EXPECT_LT(std::abs(s.selected.model.get(Term::N)->value - 0.005),
            std::abs(all.selected.model.get(Term::N)->value - 0.005));
  options.tau_min = 30.0;
  options.tau_max = 60.0;
  EXPECT_THROW((void)gmwm_select(x, spec.rate_hz, "g", "deg/s", options), InputError);
}

// Gaps: the segments' coefficients pooled (allan/wavelet_variance.hpp), so an offset between two segments is no
// random walk; taken as contiguous, the same samples need one.
TEST(Gmwm, AnalysesAroundGaps) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.ar1 = {{0.003, 1.0}};
  std::vector<double> x = test::simulate(spec, 200'000, 6);
  for (std::size_t i = 100'000; i < x.size(); ++i) x[i] += 0.05;
  GmwmSelectionOptions options;
  options.terms = parse_terms("N,K,R,GM");
  options.uncertainty = GmwmUncertainty::asymptotic;
  const std::vector<std::size_t> breaks = {100'000};
  const GmwmSelection around = gmwm_select(x, spec.rate_hz, "g", "deg/s", options, {}, breaks);
  EXPECT_EQ(to_string(around.candidates.front().terms), "N,GM");
  EXPECT_NEAR(around.selected.model.get(Term::GM)->value / 0.003, 1.0, 0.2);
  const GmwmSelection across = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  EXPECT_NE(to_string(across.candidates.front().terms), "N,GM");
}

// Outliers (0.2 % of the samples, 20 times the white noise's sigma) raise the plain wavelet variance at the short
// scales and so N; the robust wavelet variance keeps N near the truth.
TEST(Gmwm, RobustWaveletVarianceResistsOutliers) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.ar1 = {{0.003, 2.0}};
  std::vector<double> x = test::simulate(spec, 200'000, 12);
  const double spike = 20.0 * spec.white / std::sqrt(tau0);
  for (std::size_t i = 250; i < x.size(); i += 500) x[i] += (i % 1000 == 250 ? spike : -spike);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = parse_terms("N,GM");
  options.uncertainty = GmwmUncertainty::asymptotic;
  options.raise_first_level_when_poor = false;
  const double plain = gmwm_select(x, spec.rate_hz, "g", "deg/s", options).selected.model.get(Term::N)->value;
  options.wavelet.robust = true;
  const GmwmSelection robust = gmwm_select(x, spec.rate_hz, "g", "deg/s", options);
  const double resistant = robust.selected.model.get(Term::N)->value;
  EXPECT_GT(plain / spec.white, 1.1);
  EXPECT_LT(std::abs(resistant / spec.white - 1.0), 0.05);
  EXPECT_TRUE(robust.wavelet.robust);
}

// The Haar wavelet variance of a sampled sinusoid, A^2 sin^4(pi f tau) / (2 m^2 sin^2(pi f tau0)), against the
// estimate from 2^20 samples of one (at 0.56 Hz, and at 37 Hz where the sampled form departs from the continuous
// A^2 sin^4(pi f tau) / (2 (pi f tau)^2) by 38 % at the first level).
TEST(GmwmProcess, SinusoidWaveletVarianceMatchesItsSimulation) {
  for (double f : {0.56, 37.0}) {
    NoiseModel model;
    model.sample_interval = tau0;
    model.sinusoids.push_back({Estimate{0.02, 0.0, "deg/s"}, f, tau0});
    const std::vector<double> y = gmwm_simulate(model, 1u << 20, 5);
    const allan::WaveletVariance wv = allan::haar_wavelet_variance(y, 1.0 / tau0);
    int checked = 0;
    for (const allan::WaveletLevel& l : wv.levels) {
      const double exact = gmwm_variance(model.sinusoids[0], l.tau);
      if (l.edf < 100.0 || exact < 1e-3 * 0.02 * 0.02) continue;  // where the line shows, with many coefficients
      EXPECT_NEAR(l.variance / exact, 1.0, 0.01) << f << " Hz at tau " << l.tau;
      ++checked;
    }
    EXPECT_GE(checked, 3) << f;  // 37 Hz shows above 1e-3 A^2 at m = 1, 2, 4 only (1/m^2; sin(pi f 8 tau0) ~ 0.1)
    const double x = std::numbers::pi * f * tau0, continuous = std::pow(std::sin(x), 4) / (2.0 * x * x);
    if (f > 10.0) {  // near Nyquist only the sampled form holds
      EXPECT_GT(std::abs(continuous * 0.02 * 0.02 / wv.levels[0].variance - 1.0), 0.1);
    }
  }
}

// A log with a line (N 0.004, K 2e-5, a 0.0064 amplitude line at 0.56 Hz; 10^6 samples at 100 Hz): with the line
// in the model N and K are within 2 sigma of the truth; without it the line is read as noise and N comes out more
// than 20 % and 3 sigmas high (measured: +31 %, 4.8 sigma).
TEST(Gmwm, FitsALineInsteadOfDistortingTheNoise) {
  NoiseModel truth;
  truth.sample_interval = tau0;
  truth.set(Term::N, {Estimate{0.004, 0.0, ""}});
  truth.set(Term::K, {Estimate{2e-5, 0.0, ""}});
  truth.sinusoids.push_back({Estimate{0.0064, 0.0, ""}, 0.56, tau0});
  const std::vector<double> y = gmwm_simulate(truth, 1'000'000, 21);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = parse_terms("N,K");
  options.uncertainty = GmwmUncertainty::asymptotic;
  options.estimate.lines = {0.56};
  const GmwmSelection with = gmwm_select(y, 1.0 / tau0, "ax", "m/s^2", options);
  ASSERT_EQ(with.selected.model.sinusoids.size(), 1u);
  for (Term t : {Term::N, Term::K}) {
    const Estimate e = *with.selected.model.get(t);
    EXPECT_LT(std::abs(e.value - truth.get(t)->value), 2.0 * e.sigma)
        << to_string(t) << " " << e.value << " +- " << e.sigma;
  }
  const Estimate line = with.selected.model.sinusoids[0].amplitude;
  EXPECT_LT(std::abs(line.value - 0.0064), 2.0 * line.sigma) << line.value << " +- " << line.sigma;
  options.estimate.lines.clear();
  const GmwmSelection without = gmwm_select(y, 1.0 / tau0, "ax", "m/s^2", options);
  const Estimate n = *without.selected.model.get(Term::N);
  EXPECT_GT(n.value - 0.004, 3.0 * n.sigma) << n.value << " +- " << n.sigma;
  EXPECT_GT(n.value / 0.004 - 1.0, 0.2) << n.value;
  EXPECT_GT(with.result.summary.p_value, without.result.summary.p_value);
}

TEST(Gmwm, RefusesWhatItCannotFit) {
  const std::vector<double> x = test::simulate(three_ar1(), 2000, 1);
  GmwmSelectionOptions options;
  options.terms = parse_terms("N,B");
  options.select = false;
  EXPECT_THROW((void)gmwm_select(x, 100.0, "g", "deg/s", options), UsageError);
  options.terms = parse_terms("N,K,GM,GM2,GM3");
  EXPECT_THROW((void)gmwm_select(std::span(x).first(40), 100.0, "g", "deg/s", options), InputError);
}

}  // namespace
}  // namespace imutk::noise
