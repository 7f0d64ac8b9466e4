// The vibration field: interpolation through the measurements, uncertainty that grows away from them, the
// extrapolation flag, and a known field recovered.
#include "imutk/sim/vibration_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "imutk/core/error.hpp"

namespace imutk::sim {
namespace {

// A smooth field: log std linear in x and y (0.3 deg at the origin, doubling over 0.2 m in x).
double known_std(double x, double y) { return 0.3 * std::exp(std::log(2.0) * x / 0.2 + 0.5 * y); }

std::vector<FieldSample> grid_samples(double log_variance) {
  std::vector<FieldSample> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double x = -0.1 + 0.1 * i, y = 0.05 + 0.08 * j;
      std::string name(1, 'P');  // not "P" + ...: GCC 12 warns falsely (-Wrestrict) on that concatenation
      out.push_back({name.append(std::to_string(3 * i + j)), {x, y}, known_std(x, y), log_variance});
    }
  return out;
}

TEST(VibrationField, PassesThroughPreciseMeasurements) {
  const VibrationField field(grid_samples(1e-6));
  for (const FieldSample& s : field.samples()) {
    const FieldPrediction p = field.at(s.position);
    EXPECT_NEAR(std::log(p.std_deg), std::log(s.std_deg), 0.01) << s.name;
    EXPECT_LT(p.log_sd, 0.01) << s.name;
    EXPECT_FALSE(p.extrapolated) << s.name;
  }
}

TEST(VibrationField, RecoversAKnownFieldBetweenMeasurementsWithinItsInterval) {
  const VibrationField field(grid_samples(1e-4));
  for (const std::array<double, 2> p : {std::array{-0.05, 0.09}, std::array{0.05, 0.17}, std::array{0.0, 0.13}}) {
    const FieldPrediction f = field.at(p);
    EXPECT_LE(f.interval.lo, known_std(p[0], p[1])) << p[0] << " " << p[1];
    EXPECT_GE(f.interval.hi, known_std(p[0], p[1])) << p[0] << " " << p[1];
    EXPECT_NEAR(f.std_deg / known_std(p[0], p[1]), 1.0, 0.05) << p[0] << " " << p[1];
  }
}

TEST(VibrationField, UncertaintyGrowsAwayFromTheMeasurementsWhichAreMarkedExtrapolation) {
  const VibrationField field(grid_samples(1e-4));
  const FieldPrediction inside = field.at({0.0, 0.13});
  const FieldPrediction near = field.at({0.15, 0.13});
  const FieldPrediction far = field.at({100.0, 100.0});  // hundreds of length scales away
  EXPECT_FALSE(inside.extrapolated);
  EXPECT_TRUE(near.extrapolated);
  EXPECT_TRUE(far.extrapolated);
  EXPECT_LT(inside.log_sd, near.log_sd);
  EXPECT_LT(near.log_sd, far.log_sd);
  EXPECT_NEAR(far.std_deg, field.mean_std_deg(), 1e-6 * field.mean_std_deg());  // back to the fitted mean
  EXPECT_GE(far.log_sd, field.signal_sd());
}

TEST(VibrationField, NoisyMeasurementsPullTheFieldLess) {
  // One outlying placement: with its recordings scattered, the field passes farther from it.
  std::vector<FieldSample> precise = grid_samples(1e-4), scattered = grid_samples(1e-4);
  precise[4].std_deg *= 2.0;
  scattered[4].std_deg *= 2.0;
  scattered[4].log_variance = 0.25;
  const double at = std::log(precise[4].std_deg);
  EXPECT_LT(std::abs(std::log(VibrationField(precise).at(precise[4].position).std_deg) - at),
            std::abs(std::log(VibrationField(scattered).at(scattered[4].position).std_deg) - at));
}

TEST(VibrationField, LogRatioOfAPointWithItselfIsZeroWithNoSpread) {
  const VibrationField field(grid_samples(1e-4));
  const Estimate same = field.log_ratio({0.02, 0.1}, {0.02, 0.1});
  EXPECT_NEAR(same.value, 0.0, 1e-12);
  EXPECT_NEAR(same.sigma, 0.0, 1e-6);
  const Estimate apart = field.log_ratio({0.1, 0.1}, {-0.1, 0.1});
  EXPECT_NEAR(apart.value, std::log(known_std(0.1, 0.1) / known_std(-0.1, 0.1)), 0.05);
  EXPECT_GT(apart.sigma, 0.0);
}

TEST(VibrationField, RefusesTooLittleData) {
  EXPECT_THROW((void)VibrationField({{"A", {0, 0}, 0.5, 0.01}}), InputError);
  EXPECT_THROW((void)VibrationField({{"A", {0, 0}, 0.5, 0.01}, {"B", {0, 0}, 0.4, 0.01}}), InputError);
  EXPECT_THROW((void)VibrationField({{"A", {0, 0}, 0.5, 0.01}, {"B", {0.1, 0}, -0.4, 0.01}}), InputError);
}

}  // namespace
}  // namespace imutk::sim
