#include "imutk/kalman/placement_tuning.hpp"

#include <gtest/gtest.h>

namespace imutk::kalman {
namespace {

noise::NoiseModel gyro() {
  noise::NoiseModel model;
  model.channel = "gx";
  model.units = "deg/s";
  model.set(noise::Term::N, {Estimate{0.005, 0.0001, "deg/s*sqrt(s)"}});
  model.set(noise::Term::K, {Estimate{0.0005, 0.0001, "deg/s/sqrt(s)"}});
  return model;
}

TEST(PlacementTuning, OneTuningPerGroupWithItsPooledStdAsRMeasure) {
  const std::vector<PlacementNoise> groups = {{{"A", "top", {{"motor", "enabled"}}}, {0.2, 0.01, "deg"}},
                                              {{"E", "base", {{"motor", "disabled"}}}, {0.5, 0.02, "deg"}}};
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
  EXPECT_EQ(entries[1].description, "Placement E (motor disabled): base (pooled angle std 0.5 deg)");
  bool named = false;
  for (const DerivationStep& step : tunings[1].tuning.derivation)
    named |= step.expression == "stationary accelerometer-angle std, placement E (motor disabled) pooled_std";
  EXPECT_TRUE(named);

  const std::string table = format_placement_tunings(tunings);
  EXPECT_NE(table.find("\nE (motor disabled)  0.5000"), std::string::npos) << table;
  EXPECT_NE(table.find("units: pooled_std"), std::string::npos);
}

// The groups of a placement-compare study carry only the conditions not at their first level, any factor: the
// name, the source of R_measure and the macro prefix all come from qualified_name's parts; the motor is one of them.
TEST(PlacementTuning, GroupsOfAStudyAreNamedOnceWithTheirConditions) {
  TuningOptions options;
  options.rate_hz = 50.0;
  const std::vector<PlacementNoise> groups = {{{"arm", "on the arm", {}}, {0.2, 0.01, "deg"}},
                                              {{"arm", "on the arm", {{"mount", "screw"}}}, {0.3, 0.01, "deg"}},
                                              {{"E", "", {{"motor", "disabled"}}}, {0.1, 0.01, "deg"}}};
  const auto tunings = tune_placements(groups, gyro(), options);
  const auto entries = placement_header_entries(tunings);
  EXPECT_EQ(entries[0].prefix, "KALMAN_ARM");
  EXPECT_EQ(entries[1].prefix, "KALMAN_ARM_MOUNT_SCREW");
  EXPECT_EQ(entries[2].prefix, "KALMAN_E_MOTOR_DISABLED");
  EXPECT_EQ(entries[1].description, "Placement arm (mount screw): on the arm (pooled angle std 0.3 deg)");
  EXPECT_EQ(entries[2].description, "Placement E (motor disabled) (pooled angle std 0.1 deg)");
  const std::string table = format_placement_tunings(tunings);
  EXPECT_EQ(table.rfind("group ", 0), 0u) << table;
  EXPECT_EQ(table.find("motor "), table.find("motor disabled)")) << table;  // no motor column
  EXPECT_NE(table.find("\narm (mount screw)   0.3000"), std::string::npos) << table;
}

TEST(PlacementTuning, PrefixKeepsOnlyLettersAndDigitsWithSingleUnderscores) {
  TuningOptions options;
  options.rate_hz = 50.0;
  const auto tunings = tune_placements({{{"E (motor disabled)", "", {}}, {0.3, 0.0, "deg"}}}, gyro(), options);
  EXPECT_EQ(placement_header_entries(tunings).front().prefix, "KALMAN_E_MOTOR_DISABLED");
}

}  // namespace
}  // namespace imutk::kalman
