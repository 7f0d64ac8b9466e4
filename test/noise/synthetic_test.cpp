// The fit against logs from the project's generator with known terms (12 h at 200 Hz, generated once per binary),
// and the calibration of its sigmas on 50 seeded shorter logs. Under the sanitizers (10-20x slower) the short
// variant: a 2-hour log and 10 calibration logs, with the assertions that such a log can support (issue 25: CI time).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/synth/generator.hpp"
#include "sanitized_build.hpp"

namespace imutk::noise {
namespace {

constexpr double rate = 200.0;
constexpr double twelve_hours = 12.0 * 3600.0;
constexpr double log_duration = test::sanitized_build ? 2.0 * 3600.0 : twelve_hours;

// Truths (deg/s units): N 0.01 deg/s*sqrt(s) = 0.6 deg/sqrt(h); B 0.005 deg/s = 18 deg/h, floor from ~9 s to
// ~370 s; K 3e-4 deg/s/sqrt(s), dominating beyond ~1000 s; Q 2e-4 deg*s... quantization visible below ~0.1 s.
synth::ChannelSpec channel(const std::string& name, double white, double flicker, double walk, double quantization) {
  synth::ChannelSpec c;
  c.name = name;
  c.units = "deg/s";
  c.white = white;
  c.flicker = flicker;
  c.random_walk = walk;
  c.quantization = quantization;
  return c;
}

allan::AllanCurve oadev(const io::Channel& channel, double rate_hz = rate, const std::string& taus = "octave") {
  const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, channel.samples.size() + 1);
  const std::vector<long> factors = allan::averaging_factors(taus, rate_hz, max_m, channel.samples.size());
  allan::AllanCurve curve =
      allan::compute(channel.samples, rate_hz, allan::DataType::rate, allan::Deviation::oadev, factors);
  curve.channel = channel.name;
  curve.units = channel.units.text();
  return curve;
}

// The 12-hour log and its curves, made once for the whole binary.
const std::map<std::string, allan::AllanCurve>& twelve_hour_curves() {
  static const std::map<std::string, allan::AllanCurve> curves = [] {
    synth::LogSpec spec;
    spec.rate_hz = rate;
    spec.duration_s = log_duration;
    spec.seed = 20261213;
    spec.with_time = false;
    spec.channels = {channel("wbk", 0.01, 0.005, 3e-4, 0.0), channel("qwbk", 0.01, 0.005, 3e-4, 2e-3),
                     channel("white", 0.01, 0.0, 0.0, 0.0), channel("walk", 0.0, 0.0, 1e-3, 0.0)};
    const io::ImuLog log = synth::generate(spec);
    std::map<std::string, allan::AllanCurve> out;
    for (const io::Channel& c : log.channels) out.emplace(c.name, oadev(c));
    return out;
  }();
  return curves;
}

void expect_inside_2_sigma(const std::optional<Estimate>& e, double truth, const char* name) {
  ASSERT_TRUE(e) << name << " missing";
  EXPECT_LE(std::abs(e->value - truth), 2.0 * e->sigma) << name << " " << e->value << " +- " << e->sigma;
}

TEST(NoiseSynthetic, WhiteFlickerRandomWalkTwelveHours) {
  const FitResult r = fit(twelve_hour_curves().at("wbk"));
  ASSERT_TRUE(r.summary.converged) << r.summary.termination;
  ASSERT_TRUE(r.model.get(Term::N) && r.model.get(Term::B) && r.model.get(Term::K));
  EXPECT_NEAR(r.model.get(Term::N)->value / 0.01, 1.0, 0.03);
  EXPECT_NEAR(r.model.get(Term::B)->value / 0.005, 1.0, 0.25);
  expect_inside_2_sigma(r.model.get(Term::K), 3e-4, "K");
  EXPECT_LT(r.model.get(Term::K)->sigma / r.model.get(Term::K)->value, 0.30);
  EXPECT_FALSE(r.model.get(Term::R));
}

TEST(NoiseSynthetic, WithQuantizationTwelveHours) {
  const FitResult r = fit(twelve_hour_curves().at("qwbk"));
  ASSERT_TRUE(r.summary.converged) << r.summary.termination;
  ASSERT_TRUE(r.model.get(Term::Q) && r.model.get(Term::N) && r.model.get(Term::B) && r.model.get(Term::K));
  EXPECT_NEAR(r.model.get(Term::Q)->value / 2e-3, 1.0, 0.05);
  EXPECT_NEAR(r.model.get(Term::N)->value / 0.01, 1.0, 0.03);
  EXPECT_NEAR(r.model.get(Term::B)->value / 0.005, 1.0, 0.25);
  expect_inside_2_sigma(r.model.get(Term::K), 3e-4, "K");
}

TEST(NoiseSynthetic, PureWhiteKeepsOnlyN) {
  const FitResult r = fit(twelve_hour_curves().at("white"));
  ASSERT_TRUE(r.model.get(Term::N));
  EXPECT_NEAR(r.model.get(Term::N)->value / 0.01, 1.0, 0.01);
  EXPECT_FALSE(r.model.get(Term::Q) || r.model.get(Term::B) || r.model.get(Term::K) || r.model.get(Term::R))
      << to_json(ChannelNoise{"", "", r, {}, {}, {}}).dump();
}

// The generator's random walk is a sampled discrete walk, y_k = y_{k-1} + K sqrt(tau0) w_k, whose Allan variance is
// exactly K^2 tau/3 + K^2 tau0^2/(6 tau): besides K it holds a white-like term N = K tau0 / sqrt(6) (2.04e-6 here),
// which 8.6 million samples resolve. Over the whole curve the fit must find exactly that; from 1 s on, where the
// extra term is below 1e-5 of the curve, K alone.
TEST(NoiseSynthetic, PureRandomWalkKeepsOnlyK) {
  const allan::AllanCurve& curve = twelve_hour_curves().at("walk");
  const FitResult whole = fit(curve);
  ASSERT_TRUE(whole.model.get(Term::K) && whole.model.get(Term::N));
  EXPECT_NEAR(whole.model.get(Term::N)->value / (1e-3 / rate / std::sqrt(6.0)), 1.0, 0.01);
  EXPECT_FALSE(whole.model.get(Term::Q) || whole.model.get(Term::B) || whole.model.get(Term::R));

  FitOptions from_one_second;
  from_one_second.tau_min = 1.0;
  const FitResult r = fit(curve, from_one_second);
  ASSERT_TRUE(r.model.get(Term::K));
  expect_inside_2_sigma(r.model.get(Term::K), 1e-3, "K");
  EXPECT_FALSE(r.model.get(Term::Q) || r.model.get(Term::N) || r.model.get(Term::B) || r.model.get(Term::R))
      << format_table({ChannelNoise{"walk", "deg/s", r, {}, {}, {}}});
}

TEST(NoiseSynthetic, SlopeMethodReadsTheWhiteAndFlickerTerms) {
  const SlopeResult s = slope_method(twelve_hour_curves().at("wbk"));
  ASSERT_TRUE(s.model.get(Term::N) && s.model.get(Term::B));
  EXPECT_NEAR(s.model.get(Term::N)->value / 0.01, 1.0, 0.1);
  EXPECT_NEAR(s.model.get(Term::B)->value / 0.005, 1.0, 0.3);
}

// Calibration: 50 seeded 1-hour logs at 100 Hz (N, B and K all visible); each true value inside its reported
// 2 sigma in at least 90 % of the runs (the first 10 seeds under the sanitizers).
TEST(NoiseSynthetic, SigmasAreCalibratedOnFiftyShorterLogs) {
  const int runs = test::sanitized_build ? 10 : 50;
  int inside_n = 0, inside_b = 0, inside_k = 0, all = 0;
  for (int run = 0; run < runs; ++run) {
    synth::LogSpec spec;
    spec.rate_hz = 100.0;
    spec.duration_s = 3600.0;
    spec.seed = 5000 + static_cast<std::uint64_t>(run);
    spec.with_time = false;
    spec.channels = {channel("g", 0.01, 0.005, 1e-3, 0.0)};
    const FitResult r = fit(oadev(synth::generate(spec).channels.front(), spec.rate_hz));
    auto in = [](const std::optional<Estimate>& e, double truth) {
      return e && std::abs(e->value - truth) <= 2.0 * e->sigma;
    };
    const bool n = in(r.model.get(Term::N), 0.01), b = in(r.model.get(Term::B), 0.005), k = in(r.model.get(Term::K), 1e-3);
    inside_n += n;
    inside_b += b;
    inside_k += k;
    all += n && b && k;
  }
  EXPECT_GE(inside_n, 0.9 * runs) << inside_n;
  EXPECT_GE(inside_b, 0.9 * runs) << inside_b;
  EXPECT_GE(inside_k, 0.9 * runs) << inside_k;
  RecordProperty("all_three_inside", all);
}

}  // namespace
}  // namespace imutk::noise
