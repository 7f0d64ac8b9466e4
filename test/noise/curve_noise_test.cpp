#include "imutk/noise/curve_noise.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/atomic_file.hpp"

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

}  // namespace
}  // namespace imutk::noise
