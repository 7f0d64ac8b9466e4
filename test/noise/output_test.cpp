// Units, JSON, table, Kalibr YAML and figure of a noise analysis.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <random>

#include "curve_support.hpp"
#include "imutk/core/error.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/noise/kalibr.hpp"
#include "imutk/noise/plot.hpp"

namespace imutk::noise {
namespace {

const Estimate* find(const std::vector<Estimate>& list, const std::string& units) {
  for (const Estimate& e : list)
    if (e.units == units) return &e;
  return nullptr;
}

TEST(NoiseUnits, KindFromUnitString) {
  EXPECT_EQ(detect_kind("deg/s"), ChannelKind::gyro_deg);
  EXPECT_EQ(detect_kind("\xC2\xB0/s"), ChannelKind::gyro_deg);
  EXPECT_EQ(detect_kind("rad s^-1"), ChannelKind::gyro_rad);
  EXPECT_EQ(detect_kind("m s^-2"), ChannelKind::accel_ms2);
  EXPECT_EQ(detect_kind("m/s\xC2\xB2"), ChannelKind::accel_ms2);
  EXPECT_EQ(detect_kind("g"), ChannelKind::accel_g);
  EXPECT_EQ(detect_kind("counts"), ChannelKind::unknown);
  EXPECT_EQ(detect_kind(""), ChannelKind::unknown);
}

TEST(NoiseUnits, GyroDatasheetUnits) {
  // N = 0.01 deg/sqrt(s) is 0.6 deg/sqrt(h); B = 0.001 deg/s is 3.6 deg/h; K = 1e-4 deg/s^1.5 is 21.6 deg/h^1.5.
  const auto n = convert(Term::N, {0.01, 0.001, ""}, ChannelKind::gyro_deg);
  EXPECT_NEAR(find(n, "deg/sqrt(h)")->value, 0.6, 1e-12);
  EXPECT_NEAR(find(n, "deg/sqrt(h)")->sigma, 0.06, 1e-12);
  EXPECT_NEAR(find(n, "rad/s/sqrt(Hz)")->value, 0.01 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(find(convert(Term::B, {0.001, 0, ""}, ChannelKind::gyro_deg), "deg/h")->value, 3.6, 1e-12);
  EXPECT_NEAR(find(convert(Term::K, {1e-4, 0, ""}, ChannelKind::gyro_deg), "deg/h/sqrt(h)")->value, 21.6, 1e-9);
  // A rad/s channel converts to the same degrees.
  const double n_rad = 0.01 * std::numbers::pi / 180.0;
  EXPECT_NEAR(find(convert(Term::N, {n_rad, 0, ""}, ChannelKind::gyro_rad), "deg/sqrt(h)")->value, 0.6, 1e-12);
}

TEST(NoiseUnits, AccelerometerDatasheetUnits) {
  // VRW 0.001 m/s^2/sqrt(Hz) = 0.06 m/s/sqrt(h); B 9.80665e-5 m/s^2 = 10 ug; from g units the same.
  EXPECT_NEAR(find(convert(Term::N, {0.001, 0, ""}, ChannelKind::accel_ms2), "m/s/sqrt(h)")->value, 0.06, 1e-12);
  EXPECT_NEAR(find(convert(Term::B, {9.80665e-5, 0, ""}, ChannelKind::accel_ms2), "ug")->value, 10.0, 1e-9);
  EXPECT_NEAR(find(convert(Term::B, {1e-5, 0, ""}, ChannelKind::accel_g), "ug")->value, 10.0, 1e-9);
  EXPECT_NEAR(find(convert(Term::K, {2e-5, 0, ""}, ChannelKind::accel_ms2), "m/s^3/sqrt(Hz)")->value, 2e-5, 1e-18);
  EXPECT_TRUE(convert(Term::N, {1, 0, ""}, ChannelKind::unknown).empty());
  EXPECT_THROW((void)kalibr_density(1.0, ChannelKind::unknown), UsageError);
}

ChannelNoise analysed(const std::string& units, std::optional<double> k = 2e-4) {
  NoiseModel truth;
  truth.channel = "gx";
  truth.units = units;
  truth.set(Term::N, {test::value(0.01, units)});
  truth.set(Term::B, {test::value(0.004, units)});
  if (k) truth.set(Term::K, {test::value(*k, units)});
  allan::AllanCurve curve = test::model_curve(truth, 200.0, 43200.0);
  return analyse(curve);
}

TEST(NoiseJson, LayoutHasPresentTermsOnly) {
  const nlohmann::json j = to_json(analysed("deg/s"));
  EXPECT_EQ(j.at("kind"), "gyro");
  const auto& fit = j.at("fit");
  EXPECT_TRUE(fit.contains("N") && fit.contains("B") && fit.contains("K"));
  EXPECT_FALSE(fit.contains("Q") || fit.contains("R") || fit.contains("GM"));
  EXPECT_NEAR(fit.at("N").at("value").get<double>(), 0.01, 1e-4);
  EXPECT_GT(fit.at("N").at("sigma").get<double>(), 0.0);
  EXPECT_EQ(fit.at("N").at("units"), "deg/s*sqrt(s)");
  EXPECT_TRUE(fit.at("reduced_chi2").is_number());
  EXPECT_EQ(fit.at("terms_tried"), "Q,N,B,K,R");
  EXPECT_TRUE(j.at("slope").contains("N"));
  EXPECT_NEAR(j.at("converted").at("N").at("deg/sqrt(h)").at("value").get<double>(), 0.6, 0.006);
  EXPECT_NEAR(j.at("kalibr").at("gyroscope_noise_density").get<double>(), 0.01 * std::numbers::pi / 180.0, 1e-5);
  // Unknown units: native values only.
  const nlohmann::json raw = to_json(analysed("counts"));
  EXPECT_TRUE(raw.at("converted").empty());
  EXPECT_FALSE(raw.contains("kalibr"));
}

TEST(NoiseTable, ShowsTermsDroppedAndDatasheetUnits) {
  const std::string table = format_table({analysed("deg/s")});
  EXPECT_NE(table.find("noise model gx [deg/s]"), std::string::npos) << table;
  EXPECT_NE(table.find("deg/sqrt(h)"), std::string::npos) << table;
  EXPECT_NE(table.find("dropped Q"), std::string::npos) << table;
}

ChannelNoise channel(const NoiseModel& model) {
  ChannelNoise c;
  c.channel = model.channel;
  c.units = model.units;
  c.kind = detect_kind(model.units);
  c.fit.model = model;
  return c;
}

TEST(NoiseKalibr, YamlHasDensitiesInKalibrUnits) {
  NoiseModel gyro_x, gyro_y, accel;
  gyro_x.channel = "gx";
  gyro_x.units = "deg/s";
  gyro_x.set(Term::N, {test::value(0.01)});
  gyro_x.set(Term::K, {test::value(1e-4)});
  gyro_y = gyro_x;
  gyro_y.channel = "gy";
  gyro_y.set(Term::N, {test::value(0.02)});
  accel.channel = "ax";
  accel.units = "m/s^2";
  accel.set(Term::N, {test::value(0.002, "m/s^2")});
  std::vector<ChannelNoise> channels{channel(gyro_x), channel(gyro_y), channel(accel)};
  // The accelerometer has no K: without a bound the file cannot be complete, so it is refused.
  EXPECT_THROW((void)kalibr_densities(channels), InputError);
  channels[2].upper_bounds[Term::K] = UpperBound{3e-4, 1000.0, 0.95, "m/s^2/sqrt(s)"};
  const KalibrDensities d = kalibr_densities(channels);
  const YAML::Node yaml = YAML::Load(kalibr_yaml(d, {"/imu0", 199.99999997}));
  const double deg = std::numbers::pi / 180.0;
  EXPECT_NEAR(yaml["gyroscope_noise_density"].as<double>(), 0.02 * deg, 1e-9);  // the larger axis
  EXPECT_NEAR(yaml["gyroscope_random_walk"].as<double>(), 1e-4 * deg, 1e-11);
  EXPECT_NEAR(yaml["accelerometer_noise_density"].as<double>(), 0.002, 1e-9);
  EXPECT_NEAR(yaml["accelerometer_random_walk"].as<double>(), 3e-4, 1e-12);  // its upper bound, with a note
  EXPECT_NE(kalibr_yaml(d, {"/imu0", 200.0}).find("upper bound"), std::string::npos);
  EXPECT_EQ(yaml["rostopic"].as<std::string>(), "/imu0");
  EXPECT_EQ(yaml["update_rate"].as<double>(), 200.0);  // nominal, not the measured 199.99999997
  EXPECT_THROW((void)kalibr_yaml(d, {"/imu0", 0.0}), UsageError);
  const YAML::Node vins = YAML::Load(vins_yaml(d).substr(vins_yaml(d).find('\n') + 1));
  EXPECT_NEAR(vins["gyr_n"].as<double>(), 0.02 * deg, 1e-9);
  EXPECT_NEAR(vins["acc_w"].as<double>(), 3e-4, 1e-12);

  // Channels neither gyro nor accelerometer, or a log without accelerometers: refused, never an incomplete file.
  NoiseModel volts = accel;
  volts.units = "V";
  EXPECT_THROW((void)kalibr_densities({channel(gyro_x), channel(volts)}), InputError);
  EXPECT_THROW((void)kalibr_densities({channel(gyro_x)}), InputError);
  EXPECT_EQ(nominal_rate(99.999999997817), 100.0);
  EXPECT_EQ(nominal_rate(94.7), 94.7);
  EXPECT_NEAR(nominal_rate(123.456), 123.456, 1e-12);
}

TEST(NoiseFigure, PanelHasDataFitAsymptotesAndReadOffs) {
  NoiseModel truth;
  truth.channel = "gx";
  truth.units = "deg/s";
  truth.set(Term::N, {test::value(0.01)});
  truth.set(Term::B, {test::value(0.004)});
  truth.set(Term::K, {test::value(2e-4)});
  const allan::AllanCurve curve = test::model_curve(truth, 200.0, 43200.0);
  const ChannelNoise noise = analyse(curve);
  const figure::Figure fig = noise_figure({curve}, {noise});
  ASSERT_EQ(fig.panels.size(), 1u);
  const figure::Panel& panel = fig.panels.front();
  EXPECT_TRUE(panel.log_x && panel.log_y);
  EXPECT_EQ(panel.y_label, "OADEV [deg/s]");
  // data, fit, three asymptotes (N, B, K), read-offs
  ASSERT_EQ(panel.series.size(), 6u);
  EXPECT_EQ(panel.series[0].y_lo.size(), curve.points.size());
  const std::string svg = figure::render(fig, figure::Format::svg);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // Several channels on one panel.
  const figure::Figure both = noise_figure({curve, curve}, {noise, noise}, {.one_panel_per_channel = false});
  EXPECT_EQ(both.panels.size(), 1u);
  EXPECT_THROW((void)noise_figure({curve}, {}), UsageError);
}

}  // namespace
}  // namespace imutk::noise
