// Issue 19 item 1: a periodic line is found in the spectrum, modelled as a sinusoid in the Allan fit, and never makes
// the fit drop N or abandon the short taus.
#include <gtest/gtest.h>

#include <cmath>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/synth/generator.hpp"

namespace imutk::noise {
namespace {

constexpr double rate = 100.0;

allan::AllanCurve oadev(const std::vector<double>& y, const std::string& taus = "octave") {
  const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, y.size() + 1);
  const std::vector<long> factors = allan::averaging_factors(taus, rate, max_m, y.size());
  allan::AllanCurve curve = allan::compute(y, rate, allan::DataType::rate, allan::Deviation::oadev, factors);
  curve.channel = "ax";
  curve.units = "m/s^2";
  return curve;
}

// The sampled form of IEEE 952's sinusoid variance against the Allan variance of a noise-free sampled sinusoid
// (the overlapping estimator averages over the phase), near and far from Nyquist.
TEST(LineModel, SinusoidVarianceMatchesSampledSinusoid) {
  for (double f : {0.56, 3.3, 41.0}) {
    synth::ChannelSpec c;
    c.sine = 0.2;
    c.sine_hz = f;
    const std::vector<double> y = synth::generate_channel(c, rate, 400000, 1, 0);
    const allan::AllanCurve curve = oadev(y, "log:40");
    for (const allan::AllanPoint& p : curve.points) {
      if (p.tau > 40.0) break;  // few averages of a deterministic signal: the phase is no longer averaged out
      const double model = sinusoid_variance(0.04, f, p.tau, 1.0 / rate);
      if (model < 1e-6 * 0.04) continue;  // at a zero of sin(pi f tau) the relative error means nothing
      EXPECT_NEAR(p.dev * p.dev / model, 1.0, 0.03) << f << " Hz, tau " << p.tau;
    }
  }
  // The continuous limit is the Annex's formula.
  const double x = std::numbers::pi * 0.5 * 0.7;
  EXPECT_NEAR(sinusoid_variance(1.0, 0.5, 0.7, 0.0), std::pow(std::sin(x) * std::sin(x) / x, 2.0), 1e-15);
}

// The accelerometer: white noise through a low-pass and a line at 0.56 Hz about 70x the floor. The default
// fit keeps N, models the line, starts at the first tau and agrees with the slope read-off of N.
TEST(LineModel, LineIsModelledAndNKept) {
  synth::ChannelSpec c;
  c.units = "m/s^2";
  c.white = 0.004;
  c.white_bandwidth_hz = 20.0;
  c.random_walk = 2e-5;
  c.sine = 0.0064;  // 70x the 2 N^2 floor in a 16384-sample Hann bin
  c.sine_hz = 0.56;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<double> y = synth::generate_channel(c, rate, 1000000, seed, 0);
    const allan::AllanCurve curve = oadev(y);
    ChannelNoiseOptions options;
    options.fit = FitOptions::real_sensor();
    const ChannelNoise noise = analyse(curve, options, y);
    ASSERT_TRUE(noise.spectrum);
    ASSERT_EQ(noise.spectrum->lines.size(), 1u) << seed;
    EXPECT_NEAR(noise.spectrum->lines[0].frequency, 0.56, noise.spectrum->resolution_hz);
    const FitSummary& s = noise.fit.summary;
    EXPECT_TRUE(s.good) << seed << ": reduced chi^2 " << s.reduced_chi2;
    EXPECT_FALSE(s.tau_min) << seed << ": " << s.tau_min_reason;
    const std::optional<Estimate> n = noise.fit.model.get(Term::N), read = noise.slope.model.get(Term::N);
    ASSERT_TRUE(n) << seed;
    EXPECT_LE(std::abs(n->value - c.white), 2.0 * n->sigma) << seed;
    ASSERT_TRUE(read) << seed;
    EXPECT_NEAR(n->value / read->value, 1.0, 0.05) << seed;
    ASSERT_EQ(noise.fit.model.sinusoids.size(), 1u) << seed;
    const Estimate& a = noise.fit.model.sinusoids[0].amplitude;
    EXPECT_LE(std::abs(a.value - c.sine), 2.0 * a.sigma + 0.05 * c.sine) << seed << ": " << a.value << " +- " << a.sigma;
  }
}

// Without the line the fit must not invent one: the spectrum of white and low-passed noise has none.
TEST(LineModel, NoLineNoSinusoid) {
  synth::ChannelSpec c;
  c.white = 0.004;
  c.white_bandwidth_hz = 20.0;
  const std::vector<double> y = synth::generate_channel(c, rate, 300000, 4, 0);
  ChannelNoiseOptions options;
  options.fit = FitOptions::real_sensor();
  const ChannelNoise noise = analyse(oadev(y), options, y);
  ASSERT_TRUE(noise.spectrum);
  EXPECT_TRUE(noise.spectrum->lines.empty());
  EXPECT_TRUE(noise.fit.model.sinusoids.empty());
}

}  // namespace
}  // namespace imutk::noise
