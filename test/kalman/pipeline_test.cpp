// From a synthetic log with known noise to the filter constants, through the project's own Allan engine and noise
// fit and the allan-variance JSON layout (noise/analysis.hpp): the evidence that the constants are right.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/kalman/tuning_io.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/synth/generator.hpp"

namespace imutk::kalman {
namespace {

TEST(Pipeline, SyntheticLogToConstantsWithinTheStatedTolerances) {
  // 2 h at 100 Hz. Gyro: N = 0.005 deg/sqrt(s), K = 2e-4 deg/s/sqrt(s). Accelerometers: N = 2e-4 g sqrt(s) per axis,
  // white up to Nyquist (noise bandwidth 50 Hz), gravity on az, the cube level (tilt 0).
  const double n = 0.005, k = 2e-4, n_a = 2e-4, rate = 100.0;
  synth::LogSpec spec;
  spec.rate_hz = rate;
  spec.duration_s = 7200.0;
  spec.seed = 5;
  synth::ChannelSpec gx, ay, az;
  gx.name = "gx";
  gx.units = "deg/s";
  gx.white = n;
  gx.random_walk = k;
  ay.name = "ay";
  az.name = "az";
  ay.units = az.units = "g";
  ay.white = az.white = n_a;
  az.bias = 1.0;
  spec.channels = {gx, ay, az};
  const io::ImuLog log = synth::generate(spec);

  nlohmann::json document = {{"results", nlohmann::json::array()}};
  for (const auto& channel : log.channels) {
    const auto factors = allan::averaging_factors(
        "log:10", rate, allan::max_averaging_factor(allan::Deviation::oadev, channel.samples.size() + 1),
        channel.samples.size());
    allan::AllanCurve curve = allan::compute(channel.samples, rate, allan::DataType::rate, allan::Deviation::oadev,
                                             factors);
    curve.channel = channel.name;
    curve.units = channel.units.text();
    document["results"].push_back(
        {{"channel", channel.name}, {"units", channel.units.text()}, {"noise", noise::to_json(noise::analyse(curve))}});
  }
  const auto models = noise::read_fit_file(document.dump(), "pipeline").models();
  AngleMeasurement measurement;
  measurement.accel_first = noise::find_channel(models, "ay", "pipeline");
  measurement.accel_second = noise::find_channel(models, "az", "pipeline");
  TuningOptions options;
  options.rate_hz = 50.0;
  options.accel_noise_bandwidth_hz = rate / 2.0;
  options.tilt_deg = 0.0;
  const KalmanTuning t = tune(noise::find_channel(models, "gx", "pipeline"), measurement, options);

  const double r_truth = std::pow(n_a * std::sqrt(rate) * 180.0 / std::numbers::pi, 2);  // per-sample variance
  std::printf("pipeline: Q_angle %.4g +- %.2g (truth %.4g), Q_bias %.4g +- %.2g (truth %.4g, %s), R %.4g +- %.2g "
              "(truth %.4g)\n",
              t.constants.q_angle, t.q_angle_sigma, n * n, t.constants.q_bias, t.q_bias_sigma, k * k,
              t.q_bias_basis.c_str(), t.constants.r_measure, t.r_measure_sigma, r_truth);
  EXPECT_NEAR(t.constants.q_angle / (n * n), 1.0, 0.10);
  EXPECT_NEAR(t.constants.r_measure / r_truth, 1.0, 0.05);
  EXPECT_EQ(t.q_bias_basis, "rate random walk K");
  ASSERT_GT(t.q_bias_sigma, 0.0);
  EXPECT_LE(std::abs(t.constants.q_bias - k * k), 2.0 * t.q_bias_sigma);  // 2-sigma (95 %) coverage
  EXPECT_LT(t.q_bias_sigma, 0.5 * k * k);  // and the fit did resolve K
}

}  // namespace
}  // namespace imutk::kalman
