// The terms real sensors add (issue 10): the sensor's low-pass on N (LP) and two Gauss-Markov processes (GM, GM2).
// Recovery on logs from the project's generator, and calibration of the reported sigmas on seeded model curves with
// chi-squared scatter, as fit_test.cpp and synthetic_test.cpp do for the power-law terms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curve_support.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"
#include "imutk/noise/fit.hpp"
#include "imutk/synth/generator.hpp"

namespace imutk::noise {
namespace {

using test::value;

allan::AllanCurve generated_oadev(const synth::ChannelSpec& channel, double rate_hz, double duration_s,
                                  std::uint64_t seed) {
  synth::LogSpec spec;
  spec.rate_hz = rate_hz;
  spec.duration_s = duration_s;
  spec.seed = seed;
  spec.with_time = false;
  spec.channels = {channel};
  const io::ImuLog log = synth::generate(spec);
  const auto& samples = log.channels.front().samples;
  const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, samples.size() + 1);
  const std::vector<long> factors = allan::averaging_factors("octave", rate_hz, max_m, samples.size());
  allan::AllanCurve curve = allan::compute(samples, rate_hz, allan::DataType::rate, allan::Deviation::oadev, factors);
  curve.channel = channel.name;
  curve.units = channel.units;
  return curve;
}

TEST(RealSensorFit, LowPassBandwidthAndWhiteDensityAreRecoveredFromAGeneratedLog) {
  synth::ChannelSpec gx;
  gx.white = 0.01;
  gx.white_bandwidth_hz = 5.0;  // a 100 Hz sensor with a 5 Hz digital low-pass
  const FitResult r = fit(generated_oadev(gx, 100.0, 7200.0, 11), FitOptions::real_sensor());
  ASSERT_TRUE(r.model.get(Term::N) && r.model.has(Term::LP)) << r.summary.reduced_chi2;
  EXPECT_NEAR(r.model.get(Term::N)->value / 0.01, 1.0, 0.03);
  const Estimate bandwidth = *r.model.get(Term::LP);
  EXPECT_NEAR(bandwidth.value / 5.0, 1.0, 0.1);
  EXPECT_LE(std::abs(bandwidth.value - 5.0), 3.0 * bandwidth.sigma);
  EXPECT_TRUE(r.summary.good) << r.summary.reduced_chi2;
  EXPECT_FALSE(r.summary.tau_min) << r.summary.tau_min_reason;  // the model bends; no need to cut points
}

// Unfiltered white noise: no Markov process, N right, and a low-pass, when the likelihood-ratio test lets one in on
// the chance scatter of the first points (5 % of logs at 95 %), bends the first tau by under 2 %.
TEST(RealSensorFit, UnfilteredWhiteNoiseGetsNoMarkovProcessAndNoVisibleFilter) {
  synth::ChannelSpec gx;
  gx.white = 0.01;
  for (std::uint64_t seed : {12u, 14u, 15u}) {
    const FitResult r = fit(generated_oadev(gx, 100.0, 7200.0, seed), FitOptions::real_sensor());
    ASSERT_TRUE(r.model.get(Term::N));
    EXPECT_FALSE(r.model.has(Term::GM) || r.model.has(Term::GM2)) << seed;
    EXPECT_NEAR(r.model.get(Term::N)->value / 0.01, 1.0, 0.03) << seed;
    const double first = allan_variance(r.model, 0.01) / (r.model.get(Term::N)->value * r.model.get(Term::N)->value / 0.01);
    EXPECT_GT(first, 0.98) << seed;
  }
}

TEST(RealSensorFit, GaussMarkovProcessIsRecoveredFromAGeneratedLog) {
  synth::ChannelSpec gx;
  gx.white = 0.01;
  gx.gauss_markov_sigma = 0.01;
  gx.gauss_markov_tau = 20.0;
  const FitResult r = fit(generated_oadev(gx, 100.0, 6.0 * 3600.0, 13), FitOptions::real_sensor());
  ASSERT_TRUE(r.model.get(Term::N) && r.model.has(Term::GM)) << r.summary.reduced_chi2;
  EXPECT_NEAR(r.model.get(Term::N)->value / 0.01, 1.0, 0.03);
  const Estimate sigma = *r.model.get(Term::GM), time = *r.model.get(Term::GM, parameter::correlation_time);
  EXPECT_LE(std::abs(sigma.value - 0.01), 3.0 * sigma.sigma) << sigma.value << " +- " << sigma.sigma;
  EXPECT_LE(std::abs(time.value - 20.0), 3.0 * time.sigma) << time.value << " +- " << time.sigma;
  EXPECT_TRUE(r.summary.good) << r.summary.reduced_chi2;
}

NoiseModel two_process_truth() {
  NoiseModel truth;
  truth.channel = "gx";
  truth.units = "deg/s";
  truth.set(Term::N, {value(0.01)});
  truth.set(Term::GM, {value(0.01), value(2.0, "s")});
  truth.set(Term::GM2, {value(0.002), value(500.0, "s")});
  return truth;
}

TEST(RealSensorFit, TwoGaussMarkovProcessesAreSeparated) {
  const FitResult r = fit(test::model_curve(two_process_truth(), 100.0, 12.0 * 3600.0), FitOptions::real_sensor());
  ASSERT_TRUE(r.model.has(Term::GM) && r.model.has(Term::GM2));
  EXPECT_NEAR(r.model.get(Term::GM, parameter::correlation_time)->value / 2.0, 1.0, 0.1);
  EXPECT_NEAR(r.model.get(Term::GM2, parameter::correlation_time)->value / 500.0, 1.0, 0.2);
  EXPECT_NEAR(r.model.get(Term::GM)->value / 0.01, 1.0, 0.05);
  EXPECT_NEAR(r.model.get(Term::GM2)->value / 0.002, 1.0, 0.1);
}

// Each new parameter inside its reported 2 sigma in at least 90 % of 100 seeded curves (95 % for exact sigmas).
TEST(RealSensorFit, SigmasOfTheNewTermsAreCalibrated) {
  NoiseModel truth = two_process_truth();
  truth.erase(Term::GM2);
  truth.set(Term::LP, {value(8.0, "Hz")});
  truth.sample_interval = 0.01;
  FitOptions options;
  options.terms = parse_terms("N,LP,GM");
  options.eliminate = false;
  const int runs = 100;
  int inside[3] = {};
  for (int seed = 0; seed < runs; ++seed) {
    std::mt19937_64 rng(5000 + seed);
    const FitResult r = fit(test::model_curve(truth, 100.0, 3.0 * 3600.0, &rng), options);
    ASSERT_TRUE(r.model.has(Term::LP) && r.model.has(Term::GM));
    const Estimate estimates[] = {*r.model.get(Term::LP), *r.model.get(Term::GM),
                                  *r.model.get(Term::GM, parameter::correlation_time)};
    const double truths[] = {8.0, 0.01, 2.0};
    for (int j = 0; j < 3; ++j) inside[j] += std::abs(estimates[j].value - truths[j]) <= 2.0 * estimates[j].sigma;
  }
  const char* names[] = {"LP bandwidth", "GM sigma", "GM correlation time"};
  for (int j = 0; j < 3; ++j) EXPECT_GE(inside[j], 0.9 * runs) << names[j] << ": " << inside[j];
}

// Issue 19: any length of log gives a fit or "too few points to fit N terms", never a crash (16 to 127 samples used
// to read a null pointer in the start values); constant and one-tau curves likewise.
TEST(RealSensorFit, ShortAndDegenerateCurvesGiveAFitOrTooFewPoints) {
  const auto fit_or_too_few = [](const allan::AllanCurve& curve, const std::string& what) {
    try {
      const FitResult r = fit(curve, FitOptions::real_sensor());
      EXPECT_FALSE(r.model.terms.empty()) << what;
      for (const auto& [term, parameters] : r.model.terms)
        for (const Estimate& e : parameters) EXPECT_TRUE(std::isfinite(e.value) && e.value > 0.0) << what;
      return true;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("too few points to fit 8 terms"), std::string::npos) << what << e.what();
      return false;
    }
  };
  synth::ChannelSpec gx;
  gx.white = 0.01;
  int fitted = 0;
  for (double samples : {16.0, 17.0, 24.0, 40.0, 64.0, 100.0, 127.0, 128.0, 200.0})
    fitted += fit_or_too_few(generated_oadev(gx, 100.0, samples / 100.0, 3), std::to_string(samples) + " samples");
  EXPECT_GE(fitted, 8);  // a curve of two or more points is fitted
  allan::AllanCurve constant = generated_oadev(gx, 100.0, 2.0, 4);
  for (allan::AllanPoint& p : constant.points) p.dev = 0.0;
  EXPECT_FALSE(fit_or_too_few(constant, "constant"));
  allan::AllanCurve one = generated_oadev(gx, 100.0, 2.0, 5);
  one.points.resize(1);
  EXPECT_FALSE(fit_or_too_few(one, "one tau"));
  one = generated_oadev(gx, 100.0, 2.0, 5);
  one.points.resize(2);
  EXPECT_TRUE(fit_or_too_few(one, "two taus"));
}

// Issue 19: one label per term. The correlated terms are renamed by correlation time after the fit; a dropped one
// must take the name the kept one left, so that no term is both kept and dropped.
TEST(RealSensorFit, EveryTriedTermIsEitherKeptOrDroppedNeverBoth) {
  for (double correlation_time : {3.0, 60.0, 600.0}) {
    NoiseModel truth;
    truth.channel = "gx";
    truth.units = "deg/s";
    truth.set(Term::N, {value(0.01)});
    truth.set(Term::GM, {value(0.003), value(correlation_time, "s")});
    for (int seed = 0; seed < 3; ++seed) {
      std::mt19937_64 rng(700 + seed);
      const FitResult r = fit(test::model_curve(truth, 100.0, 6.0 * 3600.0, &rng), FitOptions::real_sensor());
      for (const TermInfo& entry : term_table()) {
        if (!r.summary.terms_tried.contains(entry.id)) continue;  // GM3 (the GMWM's) is not in real_sensor()
        int labels = r.model.has(entry.id) ? 1 : 0;
        for (const DroppedTerm& d : r.summary.dropped) labels += d.term == entry.id ? 1 : 0;
        // The model average's third label (issue 19 item 2): unresolved, with its interval.
        for (const TermInclusion& t : r.summary.inclusion) labels += t.term == entry.id && t.upper ? 1 : 0;
        EXPECT_EQ(labels, 1) << entry.name << " (correlation time " << correlation_time << ", seed " << seed << ")";
      }
      for (const std::string& w : r.summary.warnings)
        for (const DroppedTerm& d : r.summary.dropped)
          EXPECT_NE(w.rfind(std::string(to_string(d.term)) + " ", 0), 0u) << "a warning about dropped " << w;
    }
  }
}

}  // namespace
}  // namespace imutk::noise
