#include "imutk/kalman/tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "imutk/core/error.hpp"
#include "imutk/kalman/replay.hpp"
#include "imutk/kalman/tilt.hpp"
#include "scenario.hpp"

namespace imutk::kalman {
namespace {

noise::NoiseModel gyro_fit(double n, double n_sigma, double k, double k_sigma, const std::string& units = "deg/s") {
  noise::NoiseModel model;
  model.channel = "gx";
  model.units = units;
  model.set(noise::Term::N, {noise::Estimate{n, n_sigma, units + "*sqrt(s)"}});
  if (k > 0.0) model.set(noise::Term::K, {noise::Estimate{k, k_sigma, units + "/sqrt(s)"}});
  return model;
}

AngleMeasurement angle_std(double std_deg) {
  AngleMeasurement m;
  m.angle_std_deg = std_deg;
  m.angle_std_source = "test";
  return m;
}

// A rotation through 180 deg of tilt: the atan2 series is unwrapped (no 360 deg jump), as the gyro integral is.
TEST(Tilt, SeriesThroughHalfATurnIsUnwrapped) {
  std::vector<double> first, second;
  for (int k = 0; k <= 720; ++k) {
    const double angle = (90.0 + 0.5 * k) * std::numbers::pi / 180.0;  // 90 .. 450 deg
    first.push_back(std::sin(angle));
    second.push_back(std::cos(angle));
  }
  const std::vector<double> tilt = accel_tilt_deg(first, second);
  for (std::size_t k = 0; k < tilt.size(); ++k) EXPECT_NEAR(tilt[k], 90.0 + 0.5 * double(k), 1e-9) << k;
  EXPECT_NEAR(accel_tilt_deg(0.0, -1.0), 180.0, 1e-12);  // one sample alone stays in (-180, 180]
}

TEST(Tuning, ConstantsFromNoiseTermsWithUnits) {
  const KalmanTuning t = tune(gyro_fit(0.005, 0.0001, 5e-4, 1e-4), angle_std(0.42));
  EXPECT_DOUBLE_EQ(t.constants.q_angle, 0.005 * 0.005);
  EXPECT_DOUBLE_EQ(t.q_angle_sigma, 2 * 0.005 * 0.0001);
  EXPECT_DOUBLE_EQ(t.constants.q_bias, 5e-4 * 5e-4);
  EXPECT_DOUBLE_EQ(t.q_bias_sigma, 2 * 5e-4 * 1e-4);
  EXPECT_DOUBLE_EQ(t.constants.r_measure, 0.42 * 0.42);
  EXPECT_DOUBLE_EQ(t.dt, 0.02);
  EXPECT_EQ(t.q_bias_basis, "rate random walk K");
  ASSERT_FALSE(t.derivation.empty());
  for (const auto& step : t.derivation) EXPECT_FALSE(step.units.empty()) << step.quantity;
  EXPECT_GT(t.defaults_comparison.error_ratio, 1.0);  // the defaults cannot beat the matched filter
  // Radians in, degrees out.
  const double d = 180.0 / std::numbers::pi;
  const KalmanTuning r = tune(gyro_fit(0.005 / d, 0.0, 5e-4 / d, 1e-5 / d, "rad/s"), angle_std(0.42));
  EXPECT_NEAR(r.constants.q_angle, 0.005 * 0.005, 1e-18);
  EXPECT_NEAR(r.constants.q_bias, 5e-4 * 5e-4, 1e-18);
  // MPU-6050 counts: 131 LSB per deg/s.
  const KalmanTuning c = tune(gyro_fit(0.005 * 131, 0.0, 5e-4 * 131, 1e-5, "counts"), angle_std(0.42));
  EXPECT_NEAR(c.constants.q_angle, 0.005 * 0.005, 1e-15);
}

TEST(Tuning, GaussMarkovEquivalentOfBiasInstability) {
  noise::NoiseModel gyro = gyro_fit(0.005, 0.0, 0.0, 0.0);
  gyro.set(noise::Term::B, {noise::Estimate{0.004, 0.0004, "deg/s"}});
  const KalmanTuning t = tune(gyro, angle_std(0.42));
  EXPECT_EQ(t.q_bias_basis, "Gauss-Markov equivalent of bias instability B (no usable K)");
  // Independent check on the analytic Allan variance of a first-order Gauss-Markov process:
  // its peak must equal the bias-instability floor sqrt(2 ln2/pi) B at tau = N^2 / ((2 ln2/pi) B^2).
  const double floor = std::sqrt(2.0 * std::numbers::ln2 / std::numbers::pi) * 0.004;
  const double tau_floor = 0.005 * 0.005 / (floor * floor);
  double q = t.constants.q_bias, correlation_time = 0.0;
  for (const auto& step : t.derivation)
    if (step.quantity == "T_GM") correlation_time = step.value;
  ASSERT_GT(correlation_time, 0.0);
  const auto allan = [&](double tau) {
    const double x = tau / correlation_time;
    return q * correlation_time * correlation_time / tau * (1.0 - (3.0 - 4.0 * std::exp(-x) + std::exp(-2.0 * x)) / (2.0 * x));
  };
  double peak_tau = 0.0, peak = 0.0;
  for (double tau = tau_floor / 10.0; tau < tau_floor * 10.0; tau *= 1.001)
    if (allan(tau) > peak) {
        peak = allan(tau);
        peak_tau = tau;
      }
  EXPECT_NEAR(std::sqrt(peak) / floor, 1.0, 1e-3);
  EXPECT_NEAR(peak_tau / tau_floor, 1.0, 2e-3);
  // A given correlation time takes precedence.
  TuningOptions options;
  options.bias_correlation_time_s = 100.0;
  const KalmanTuning given = tune(gyro, angle_std(0.42), options);
  EXPECT_NEAR(given.constants.q_bias, 2.0 * std::pow(floor / 0.61736, 2) / 100.0, 1e-12);
  // A K that the fit could not resolve (sigma >= value) gives way to B.
  gyro.set(noise::Term::K, {noise::Estimate{1e-5, 2e-5, "deg/s/sqrt(s)"}});
  EXPECT_EQ(tune(gyro, angle_std(0.42)).q_bias_basis, t.q_bias_basis);
}

TEST(Tuning, MeasurementVariancePropagatedThroughAtan2MatchesSimulation) {
  // Two accelerometer axes with white noise N_a = 2e-4 g sqrt(s) sampled at 1 kHz (noise bandwidth 500 Hz),
  // cube tilted 44 deg; the angle variance of atan2(ay, az) must match the propagation within 5 %.
  const double n_a = 2e-4, rate = 1000.0, tilt = 44.0;
  noise::NoiseModel ay, az;
  ay.channel = "ay";
  az.channel = "az";
  ay.units = az.units = "g";
  ay.set(noise::Term::N, {noise::Estimate{n_a, 0.0, "g*sqrt(s)"}});
  az.set(noise::Term::N, {noise::Estimate{n_a, 0.0, "g*sqrt(s)"}});
  AngleMeasurement m;
  m.accel_first = ay;
  m.accel_second = az;
  TuningOptions options;
  options.accel_noise_bandwidth_hz = rate / 2.0;
  options.tilt_deg = tilt;
  const KalmanTuning t = tune(gyro_fit(0.005, 0.0, 5e-4, 1e-4), m, options);

  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, n_a * std::sqrt(rate));  // sampled white noise: std N sqrt(fs)
  const double s = std::sin(tilt * std::numbers::pi / 180.0), c = std::cos(tilt * std::numbers::pi / 180.0);
  const int samples = 200'000;
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double angle = accel_tilt_deg(s + normal(rng), c + normal(rng));
    sum += angle;
    sum_squares += angle * angle;
  }
  const double variance = sum_squares / samples - (sum / samples) * (sum / samples);
  EXPECT_NEAR(t.constants.r_measure / variance, 1.0, 0.05);
  EXPECT_EQ(t.r_measure_basis, "accelerometer white noise through atan2");
  // In m/s^2 the same noise gives the same R.
  ay.units = az.units = "m/s^2";
  for (noise::NoiseModel* axis : {&ay, &az}) axis->terms.at(noise::Term::N)[0].value = n_a * 9.80665;
  m.accel_first = ay;
  m.accel_second = az;
  EXPECT_NEAR(tune(gyro_fit(0.005, 0.0, 5e-4, 1e-4), m, options).constants.r_measure, t.constants.r_measure, 1e-12);
}

// The tuned filter is slow (bandwidth 0.02-0.08 Hz) and starts, like the library, from P = 0 and bias 0, so it
// needs minutes to learn the gyro's 0.5 deg/s offset, and its error is correlated over tens of seconds: the
// comparison leaves out the first 10 minutes and averages over two hours.
constexpr double long_replay_s = 7200.0;
constexpr std::size_t settle_samples = 30'000;

TEST(Tuning, ReplayedErrorMatchesTheSteadyStatePrediction) {
  test::Scenario scenario;  // N = 0.005, K = 5e-4 at 50 Hz
  scenario.duration_s = long_replay_s;
  for (const double sigma : {0.92, 0.42, 0.11}) {
    scenario.sigma_angle = sigma;
    scenario.seed = 11;
    const auto data = test::make_scenario(scenario);
    const KalmanTuning t = tune(gyro_fit(scenario.n, 0.0, scenario.k, 0.0), angle_std(sigma));
    const auto run = replay(data.gyro, data.accel_angle, data.dt, t.constants, Precision::float32);
    const double measured = angle_error(run.filtered, data.truth, settle_samples).rms;
    EXPECT_NEAR(measured / t.steady_state.angle_std, 1.0, 0.10)
        << "sigma " << sigma << ": replay " << measured << " predicted " << t.steady_state.angle_std;
  }
}

// Table 4.1's placement levels: the tuned constants match or beat the library defaults at every level, and beat
// them clearly (by more than 20 %) where the angle is noisy.
TEST(Tuning, TunedBeatsDefaultsAtEveryTableFourOneLevel) {
  test::Scenario scenario;
  scenario.duration_s = long_replay_s;
  for (const double sigma : {0.92, 0.87, 0.59, 0.52, 0.42, 0.11}) {
    scenario.sigma_angle = sigma;
    scenario.seed = 4;
    const auto data = test::make_scenario(scenario);
    const KalmanTuning t = tune(gyro_fit(scenario.n, 0.0, scenario.k, 0.0), angle_std(sigma));
    const auto tuned = replay(data.gyro, data.accel_angle, data.dt, t.constants, Precision::float32);
    const auto defaults = replay(data.gyro, data.accel_angle, data.dt, {}, Precision::float32);
    const double tuned_rms = angle_error(tuned.filtered, data.truth, settle_samples).rms;
    const double default_rms = angle_error(defaults.filtered, data.truth, settle_samples).rms;
    std::printf("sigma %.2f deg: R %.4f, tuned rms %.4f deg (predicted %.4f), defaults rms %.4f deg (predicted "
                "%.4f), ratio %.2f\n",
                sigma, t.constants.r_measure, tuned_rms, t.steady_state.angle_std, default_rms,
                t.defaults_comparison.angle_error_std, default_rms / tuned_rms);
    EXPECT_LE(tuned_rms, default_rms * 1.01) << sigma;
    if (sigma >= 0.5) {
      EXPECT_LT(tuned_rms, 0.8 * default_rms) << sigma;
    }
  }
}

TEST(Tuning, RejectsBadInputs) {
  EXPECT_THROW(tune(gyro_fit(-0.005, 0.0, 5e-4, 0.0), angle_std(0.4)), InputError);
  EXPECT_THROW(tune(gyro_fit(0.0, 0.0, 5e-4, 0.0), angle_std(0.4)), InputError);
  EXPECT_THROW(tune(gyro_fit(0.005, 0.0, 5e-4, 0.0), angle_std(0.0)), InputError);
  EXPECT_THROW(tune(gyro_fit(0.005, 0.0, 5e-4, 0.0), angle_std(-1.0)), InputError);
  EXPECT_THROW(tune(gyro_fit(0.005, 0.0, 5e-4, 0.0, "m/s^2"), angle_std(0.4)), InputError);
  noise::NoiseModel no_n = gyro_fit(0.005, 0.0, 5e-4, 0.0);
  no_n.erase(noise::Term::N);
  EXPECT_THROW(tune(no_n, angle_std(0.4)), InputError);
  EXPECT_THROW(tune(gyro_fit(0.005, 0.0, 0.0, 0.0), angle_std(0.4)), InputError);  // no K, B or Gauss-Markov
  EXPECT_THROW(tune(gyro_fit(0.005, 0.0, 5e-4, 0.0), AngleMeasurement{}), UsageError);
  TuningOptions zero_rate;
  zero_rate.rate_hz = 0.0;
  EXPECT_THROW(tune(gyro_fit(0.005, 0.0, 5e-4, 0.0), angle_std(0.4), zero_rate), UsageError);
}

}  // namespace
}  // namespace imutk::kalman
