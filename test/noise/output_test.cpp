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

TEST(NoiseUnits, KindFromUnit) {
  EXPECT_EQ(kind_name(Unit("deg/s")), "gyro");
  EXPECT_EQ(kind_name(Unit("\xC2\xB0/s")), "gyro");
  EXPECT_EQ(kind_name(Unit("rad s^-1")), "gyro");
  EXPECT_EQ(kind_name(Unit("deg/h")), "gyro");  // once known to the Kalman conversion only
  EXPECT_EQ(kind_name(Unit("m s^-2")), "accelerometer");
  EXPECT_EQ(kind_name(Unit("m/s\xC2\xB2")), "accelerometer");
  EXPECT_EQ(kind_name(Unit("g")), "accelerometer");
  EXPECT_EQ(kind_name(Unit("mg")), "accelerometer");  // likewise
  EXPECT_EQ(kind_name(Unit("counts")), "unknown");    // no physical scale without the sensor's range
  EXPECT_EQ(kind_name(Unit("")), "unknown");
}

TEST(NoiseUnits, MilliGAndDegreesPerHourConvertLikeTheirReferenceUnits) {
  // B = 1 mg is 1000 ug; B = 3600 deg/h is 1 deg/s, so 3600 deg/h (datasheet unit) per deg/s.
  EXPECT_NEAR(find(convert(Term::B, {1.0, 0, ""}, Unit("mg")), "ug")->value, 1000.0, 1e-9);
  EXPECT_NEAR(find(convert(Term::B, {3600.0, 0, ""}, Unit("deg/h")), "deg/h")->value, 3600.0, 1e-9);
}

TEST(NoiseUnits, GyroDatasheetUnits) {
  // N = 0.01 deg/sqrt(s) is 0.6 deg/sqrt(h); B = 0.001 deg/s is 3.6 deg/h; K = 1e-4 deg/s^1.5 is 21.6 deg/h^1.5.
  const auto n = convert(Term::N, {0.01, 0.001, ""}, Unit("deg/s"));
  EXPECT_NEAR(find(n, "deg/sqrt(h)")->value, 0.6, 1e-12);
  EXPECT_NEAR(find(n, "deg/sqrt(h)")->sigma, 0.06, 1e-12);
  EXPECT_NEAR(find(n, "rad/s/sqrt(Hz)")->value, 0.01 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(find(convert(Term::B, {0.001, 0, ""}, Unit("deg/s")), "deg/h")->value, 3.6, 1e-12);
  EXPECT_NEAR(find(convert(Term::K, {1e-4, 0, ""}, Unit("deg/s")), "deg/h/sqrt(h)")->value, 21.6, 1e-9);
  // A rad/s channel converts to the same degrees.
  const double n_rad = 0.01 * std::numbers::pi / 180.0;
  EXPECT_NEAR(find(convert(Term::N, {n_rad, 0, ""}, Unit("rad/s")), "deg/sqrt(h)")->value, 0.6, 1e-12);
}

TEST(NoiseUnits, AccelerometerDatasheetUnits) {
  // VRW 0.001 m/s^2/sqrt(Hz) = 0.06 m/s/sqrt(h); B 9.80665e-5 m/s^2 = 10 ug; from g units the same.
  EXPECT_NEAR(find(convert(Term::N, {0.001, 0, ""}, Unit("m/s^2")), "m/s/sqrt(h)")->value, 0.06, 1e-12);
  EXPECT_NEAR(find(convert(Term::B, {9.80665e-5, 0, ""}, Unit("m/s^2")), "ug")->value, 10.0, 1e-9);
  EXPECT_NEAR(find(convert(Term::B, {1e-5, 0, ""}, Unit("g")), "ug")->value, 10.0, 1e-9);
  EXPECT_NEAR(find(convert(Term::K, {2e-5, 0, ""}, Unit("m/s^2")), "m/s^3/sqrt(Hz)")->value, 2e-5, 1e-18);
  EXPECT_TRUE(convert(Term::N, {1, 0, ""}, Unit("counts")).empty());
  EXPECT_THROW((void)kalibr_density(1.0, Unit("counts")), UsageError);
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

std::string line_of(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

// Issue 19: every value says where it came from (fit or bound) and its axis's fit quality; a sensor with a poor fit
// on any axis is refused unless accepted, and then each of its values says so.
TEST(NoiseKalibr, ValuesCarryTheirEvidenceAndPoorFitsAreRefusedUnlessAccepted) {
  NoiseModel gyro_x, accel;
  gyro_x.channel = "gx";
  gyro_x.units = "deg/s";
  gyro_x.set(Term::N, {test::value(0.01)});
  gyro_x.set(Term::K, {test::value(1e-4)});
  accel.channel = "ax";
  accel.units = "m/s^2";
  accel.set(Term::N, {test::value(0.002, "m/s^2")});
  std::vector<ChannelNoise> channels{channel(gyro_x), channel(accel)};
  channels[1].upper_bounds[Term::K] = UpperBound{3e-4, 1000.0, 0.95, "m/s^2/sqrt(s)"};
  channels[0].fit.summary.good = false;
  channels[0].fit.summary.reduced_chi2 = 869.0;
  channels[0].fit.summary.p_value = 0.0;
  EXPECT_THROW((void)kalibr_densities(channels), InputError);
  const KalibrDensities d = kalibr_densities(channels, true);
  EXPECT_EQ(d.at("accelerometer_random_walk").source, DensitySource::bound);
  EXPECT_EQ(d.at("gyroscope_noise_density").source, DensitySource::fit);
  const std::string yaml = kalibr_yaml(d, {"/imu0", 200.0}), vins = vins_yaml(d);
  for (const auto& [key, vins_key] : {std::pair{"accelerometer_noise_density:", "acc_n:"},
                                      {"accelerometer_random_walk:", "acc_w:"},
                                      {"gyroscope_noise_density:", "gyr_n:"},
                                      {"gyroscope_random_walk:", "gyr_w:"}}) {
    for (const std::string& line : {line_of(yaml, key), line_of(vins, vins_key)}) {
      EXPECT_TRUE(line.find("from the fit of") != std::string::npos || line.find("upper bound") != std::string::npos)
          << line;
      EXPECT_NE(line.find("reduced chi^2"), std::string::npos) << line;
      const bool gyro = std::string(key).rfind("gyro", 0) == 0;
      EXPECT_EQ(line.find("POOR FIT ACCEPTED") != std::string::npos, gyro) << line;
    }
  }
  EXPECT_NE(line_of(yaml, "accelerometer_random_walk:").find("upper bound from the curve of ax"), std::string::npos);
  EXPECT_NO_THROW((void)kalibr_densities({channels[1], channel(gyro_x)}));  // a good gyro fit passes
}

// Issue 21: user text in a comment never breaks a line for a YAML or C reader, nor makes it refuse the file.
TEST(NoiseKalibr, CommentTextHasNoLineBreakOrControlCharacter) {
  EXPECT_EQ(file_comment_text("a\u2028b\x01" "c\xc2\x85" "d\xff" "e\u2029f\r\ng"), "a_b_c_d_e_f__g");
  EXPECT_EQ(file_comment_text(std::string("g\0x", 3)), "g_x");
  EXPECT_EQ(file_comment_text("gx \xc2\xb0/s \xe2\x88\x9a \xf0\x9f\x98\x80"), "gx \xc2\xb0/s \xe2\x88\x9a \xf0\x9f\x98\x80");
  EXPECT_EQ(file_comment_text("\xc0\xaf\xed\xa0\x80"), "_____");  // overlong '/', a surrogate
  EXPECT_THROW(check_rostopic("/imu0\nx: 1"), UsageError);
  EXPECT_THROW(check_rostopic(""), UsageError);
  EXPECT_NO_THROW(check_rostopic("/cam0/imu_0"));
}

// Issue 19: a bound written into a file is not contradicted by the data. White noise through the sensor's filter
// lies below N/sqrt(tau) at the first taus; read from the fit range (here from 5 s) the white-noise bound is not
// below N, which the filtered first taus would have put it under.
TEST(NoiseUpperBound, WhiteNoiseBoundComesFromTheFitRangeNotTheFilteredTaus) {
  const double n = 0.01;
  NoiseModel truth;
  truth.channel = "gx";
  truth.units = "deg/s";
  truth.set(Term::N, {test::value(n)});
  truth.set(Term::LP, {test::value(3.0, "Hz")});
  truth.sample_interval = 0.01;
  truth.set(Term::K, {test::value(1e-4)});
  const allan::AllanCurve curve = test::model_curve(truth, 100.0, 3600.0);
  ChannelNoiseOptions options;
  options.fit.terms = parse_terms("B,K");  // no N: its bound is what a file would get
  options.fit.tau_min = 5.0;
  const ChannelNoise noise = analyse(curve, options);
  ASSERT_TRUE(noise.upper_bounds.count(Term::N));
  EXPECT_GE(noise.upper_bounds.at(Term::N).value, n);
  EXPECT_GE(noise.upper_bounds.at(Term::N).tau, 5.0);
  ASSERT_TRUE(term_upper_bound(curve, Term::N));
  EXPECT_LT(term_upper_bound(curve, Term::N)->value, n);  // what the whole curve would have given
}

}  // namespace
}  // namespace imutk::noise
