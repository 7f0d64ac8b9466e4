#include "imutk/kalman/placement_tuning.hpp"

#include <gtest/gtest.h>

namespace imutk::kalman {
namespace {

noise::NoiseModel gyro() {
  noise::NoiseModel model;
  model.channel = "gx";
  model.units = "deg/s";
  model.N = Estimate{0.005, 0.0001, "deg/s*sqrt(s)"};
  model.K = Estimate{0.0005, 0.0001, "deg/s/sqrt(s)"};
  return model;
}

TEST(PlacementTuning, OneTuningPerGroupWithItsPooledStdAsRMeasure) {
  const std::vector<PlacementNoise> groups = {{{"A", "enabled", "top"}, {0.2, 0.01, "deg"}},
                                              {{"E", "disabled", "base"}, {0.5, 0.02, "deg"}}};
  TuningOptions options;
  options.rate_hz = 50.0;
  const auto tunings = tune_placements(groups, gyro(), options);
  ASSERT_EQ(tunings.size(), 2u);
  EXPECT_DOUBLE_EQ(tunings[0].tuning.constants.r_measure, 0.2 * 0.2);
  EXPECT_DOUBLE_EQ(tunings[1].tuning.constants.r_measure, 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(tunings[1].pooled_std, 0.5);
  EXPECT_DOUBLE_EQ(tunings[0].tuning.constants.q_angle, tunings[1].tuning.constants.q_angle);  // one gyro fit

  const auto entries = placement_header_entries(tunings);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].prefix, "KALMAN_A");                  // the first group's motor level is not repeated
  EXPECT_EQ(entries[1].prefix, "KALMAN_E_MOTOR_DISABLED");  // another level is
  EXPECT_NE(entries[1].description.find("pooled angle std 0.5 deg"), std::string::npos) << entries[1].description;

  const std::string table = format_placement_tunings(tunings);
  EXPECT_NE(table.find("\nE      disabled  0.5000"), std::string::npos) << table;
  EXPECT_NE(table.find("units: pooled_std"), std::string::npos);
}

TEST(PlacementTuning, PrefixKeepsOnlyLettersAndDigitsWithSingleUnderscores) {
  TuningOptions options;
  options.rate_hz = 50.0;
  const auto tunings = tune_placements({{{"E (motor disabled)", "", ""}, {0.3, 0.0, "deg"}}}, gyro(), options);
  EXPECT_EQ(placement_header_entries(tunings).front().prefix, "KALMAN_E_MOTOR_DISABLED");
}

}  // namespace
}  // namespace imutk::kalman
