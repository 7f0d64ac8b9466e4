#include "imutk/noise/curve_noise.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "imutk/allan/batch.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

allan::AllanCurve white_curve(allan::Deviation deviation, const std::string& channel, const std::string& units) {
  std::vector<double> samples(100000);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> white(0.0, 0.05);
  for (double& x : samples) x = white(rng);
  const auto factors = allan::averaging_factors(
      "octave", 100.0, allan::max_averaging_factor(deviation, samples.size() + 1), samples.size());
  allan::AllanCurve curve = allan::compute(samples, 100.0, allan::DataType::rate, deviation, factors);
  curve.channel = channel;
  curve.units = units;
  return curve;
}

TEST(CurveNoise, AnalysesTheAllanCurvesOnlyAndWritesTheirFiles) {
  const std::vector<allan::AllanCurve> curves = {white_curve(allan::Deviation::oadev, "gx", "deg/s"),
                                                 white_curve(allan::Deviation::mdev, "gx", "deg/s"),
                                                 white_curve(allan::Deviation::adev, "ax", "m/s^2")};
  const auto analyses = curve_noise(curves, {});
  ASSERT_EQ(analyses.size(), 3u);
  EXPECT_TRUE(analyses[0] && analyses[2]);
  EXPECT_FALSE(analyses[1]);  // MDEV: no IEEE 952 fit
  ASSERT_TRUE(analyses[0]->fit.model.get(Term::N));
  EXPECT_NEAR(analyses[0]->fit.model.get(Term::N)->value, 0.005, 0.0005);  // sigma 0.05 at 100 Hz
  const std::string table = curve_noise_table(analyses);
  EXPECT_EQ(table.front(), '\n');
  EXPECT_NE(table.find("gx"), std::string::npos);
  EXPECT_EQ(curve_noise_table({std::nullopt}), "");

  const auto dir = std::filesystem::temp_directory_path() / ("imutk-curve-noise-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_curve_noise_files({(dir / "fit.svg").string(), (dir / "imu.yaml").string(), "", "/imu"}, curves, analyses,
                          100.0);
  EXPECT_NE(read_file(dir / "fit.svg").find("<svg"), std::string::npos);
  const std::string yaml = read_file(dir / "imu.yaml");
  EXPECT_NE(yaml.find("rostopic: /imu"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("update_rate: 100"), std::string::npos) << yaml;
  EXPECT_FALSE(std::filesystem::exists(dir / "vins.yaml"));
  std::filesystem::remove_all(dir);
}

// White noise with a line at `line_hz` far above its floor, at 100 Hz.
std::vector<double> white_with_line(std::uint64_t seed, double line_hz) {
  std::vector<double> samples(400000);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> white(0.0, 0.02);
  for (std::size_t t = 0; t < samples.size(); ++t)
    samples[t] = white(rng) + 0.01 * std::sin(2.0 * std::numbers::pi * line_hz * static_cast<double>(t) / 100.0);
  return samples;
}

// Issue 25: the analysis taken in two stages, the samples' first, is the one-call analysis to the byte; the spectrum's
// line is in both fits, so the stage that reads the samples is the one that feeds the fit.
TEST(CurveNoise, StagedAnalysisIsTheOneCallAnalysis) {
  const std::vector<double> y = white_with_line(5, 3.3);
  const auto factors = allan::averaging_factors(
      "octave", 100.0, allan::max_averaging_factor(allan::Deviation::oadev, y.size() + 1), y.size());
  allan::AllanCurve curve = allan::compute(y, 100.0, allan::DataType::rate, allan::Deviation::oadev, factors);
  curve.channel = "ax";
  curve.units = "m/s^2";
  const ChannelNoiseOptions options;
  const ChannelNoise whole = analyse(curve, options, y);
  const ChannelNoise staged =
      analyse(curve, options, analyse_samples(y, 100.0, allan::DataType::rate, "ax", "m/s^2", options));
  ASSERT_EQ(whole.fit.model.sinusoids.size(), 1u);
  EXPECT_NEAR(whole.fit.model.sinusoids[0].frequency, 3.3, 0.01);
  EXPECT_EQ(to_json(staged).dump(), to_json(whole).dump());
  // Without the sample stage there is no spectrum and no line to model.
  const ChannelNoise curve_only = analyse(curve, options, SampleNoise{});
  EXPECT_FALSE(curve_only.spectrum);
  EXPECT_TRUE(curve_only.fit.model.sinusoids.empty());
}

// Issue 25: allan-variance --fit's order (the sample stage of every channel, then the deviations consuming the
// samples, then the fits) gives the curves and analyses of the order that keeps the samples, to the byte.
TEST(CurveNoise, ConsumingOrderGivesTheSameAnalyses) {
  const std::vector<std::vector<double>> kept = {white_with_line(6, 3.3), white_with_line(7, 7.1)};
  const std::array<std::string, 2> names = {"gx", "gy"};
  std::vector<allan::ChannelInput> channels;
  for (std::size_t c = 0; c < kept.size(); ++c)
    channels.push_back({names[c], Unit("deg/s"), kept[c], 100.0, allan::DataType::rate, {}});
  allan::BatchOptions batch;
  batch.deviations = {allan::Deviation::oadev, allan::Deviation::mdev};
  const ChannelNoiseOptions options;
  const std::vector<allan::AllanCurve> curves = allan::compute_all(channels, batch);
  const auto analyses = curve_noise(curves, options, channels);

  const std::vector<SampleNoise> from_samples = channel_sample_noise(channels, options);
  std::vector<std::vector<double>> consumed = kept;
  const std::vector<allan::AllanCurve> consumed_curves = allan::compute_all(channels, std::move(consumed), batch);
  const auto consumed_analyses = curve_noise(consumed_curves, options, from_samples);
  ASSERT_EQ(consumed_analyses.size(), 4u);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    ASSERT_EQ(consumed_curves[i].points.size(), curves[i].points.size()) << i;
    for (std::size_t k = 0; k < curves[i].points.size(); ++k)
      EXPECT_TRUE(consumed_curves[i].points[k].dev == curves[i].points[k].dev &&
                  consumed_curves[i].points[k].lo == curves[i].points[k].lo &&
                  consumed_curves[i].points[k].hi == curves[i].points[k].hi)
          << i << " " << k;
    ASSERT_EQ(consumed_analyses[i].has_value(), analyses[i].has_value()) << i;
    if (analyses[i]) {
      EXPECT_EQ(to_json(*consumed_analyses[i]).dump(), to_json(*analyses[i]).dump()) << i;
    }
  }
  ASSERT_TRUE(analyses[0] && analyses[2]);  // the OADEV curves, each with its own channel's line
  ASSERT_EQ(consumed_analyses[2]->fit.model.sinusoids.size(), 1u);
  EXPECT_NEAR(consumed_analyses[2]->fit.model.sinusoids[0].frequency, 7.1, 0.01);
}

// The GMWM is the sample stage's: without it the curve's stage refuses, and a channel that is not rate samples is
// refused by name, the first such channel in order.
TEST(CurveNoise, GmwmNeedsTheSampleStage) {
  ChannelNoiseOptions options;
  options.method = FitMethod::gmwm;
  allan::AllanCurve curve = white_curve(allan::Deviation::oadev, "gz", "deg/s");
  EXPECT_THROW((void)analyse(curve, options, SampleNoise{}), UsageError);
  const std::vector<double> y(1000, 1.0);
  const std::vector<allan::ChannelInput> angles = {{"rx", Unit("deg"), y, 100.0, allan::DataType::angle, {}},
                                                   {"ry", Unit("deg"), y, 100.0, allan::DataType::angle, {}}};
  try {
    (void)channel_sample_noise(angles, options);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'rx'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imutk::noise
