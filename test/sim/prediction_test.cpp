#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "imutk/core/error.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/sim/prediction_report.hpp"
#include "shared_data.hpp"

namespace imutk::sim {
namespace {

TEST(Intervals, ClopperPearsonAndWilsonKnownValues) {
  // k = 0 of 10: upper limit 1 - 0.025^(1/10).
  const Interval zero = clopper_pearson(0, 10, 0.95);
  EXPECT_EQ(zero.lo, 0.0);
  EXPECT_NEAR(zero.hi, 1.0 - std::pow(0.025, 0.1), 1e-12);
  // 5 of 10: [0.187086, 0.812914] (Clopper & Pearson's exact limits).
  const Interval half = clopper_pearson(5, 10, 0.95);
  EXPECT_NEAR(half.lo, 0.187086, 1e-6);
  EXPECT_NEAR(half.hi, 0.812914, 1e-6);
  // Wilson, 0 of 10: upper z^2 / (n + z^2).
  const double z = 1.959963984540054;
  EXPECT_NEAR(wilson(0, 10, 0.95).hi, z * z / (10 + z * z), 1e-12);
  // Newcombe's worked example (Statistics in Medicine 17, 1998, table II, method 10): 56/70 - 48/80 -> [0.0524, 0.3339].
  const Interval d = newcombe_difference(56, 70, 48, 80, 0.95);
  EXPECT_NEAR(d.lo, 0.0524, 5e-4);
  EXPECT_NEAR(d.hi, 0.3339, 5e-4);
}

TEST(Prediction, ThesisHardwareAndControllerFallWithinSeconds) {
  const Plant plant{PlantParameters{}};
  MonteCarloOptions o;
  o.runs = 20;
  o.duration = 5.0;
  const std::vector<PlacementScenario> placements = {thesis_table_4_1_scenarios()[4]};  // E, the quietest enabled
  const BalancePrediction p = predict_balance(plant, thesis_controller(), placements, o);
  ASSERT_EQ(p.groups.size(), 1u);
  const GroupPrediction& g = p.groups[0];
  EXPECT_LE(g.success_rate, 0.2);
  EXPECT_GE(g.time_to_fall.fallen, 16);
  EXPECT_LT(g.time_to_fall.median, 3.0);
  EXPECT_GT(g.saturation_fraction, 0.05);
  EXPECT_FALSE(p.analysis.stable);
  EXPECT_FALSE(p.comparison.has_value());
  EXPECT_GT(p.solver.steps, 0);
}

TEST(Prediction, LqrAtOneKilohertzBalancesAndRanksPlacements) {
  const Plant plant{PlantParameters{}};
  MonteCarloOptions o;
  o.runs = 8;
  o.duration = 3.0;
  const auto table = thesis_table_4_1_scenarios();
  const std::vector<PlacementScenario> placements = {table[0], table[5]};  // A (0.92 deg) and E motor off (0.11 deg)
  const BalancePrediction p = predict_balance(plant, lqr_controller(plant, 1000.0), placements, o);
  for (const GroupPrediction& g : p.groups) {
    EXPECT_EQ(g.successes, g.runs) << g.scenario.group.position;
    EXPECT_LT(g.rms_angle_deg, 0.5);
    EXPECT_EQ(g.shutdown_fraction, 0.0);
  }
  ASSERT_TRUE(p.comparison.has_value());
  // Same seeds and initial tilts in both: the noisier accelerometer gives the larger RMS tilt, and the interval
  // says the difference is real.
  EXPECT_EQ(p.comparison->best, "E (motor disabled)");
  EXPECT_EQ(p.comparison->worst, "A");  // named as placement-compare names the group
  EXPECT_GT(p.comparison->rms_angle_difference_deg, 0.0);
  EXPECT_GT(p.comparison->rms_angle_difference_ci.lo, 0.0);
  EXPECT_NEAR(p.comparison->success_rate_difference, 0.0, 1e-12);
  EXPECT_LT(p.comparison->success_rate_difference_ci.lo, 0.0);
  EXPECT_GT(p.comparison->success_rate_difference_ci.hi, 0.0);

  const nlohmann::json j = to_json(p);  // const: at() does not insert
  for (const char* key :
       {"name", "position", "conditions", "runs", "success_rate", "success_ci", "time_to_fall", "rms_angle_deg",
        "peak_angle_deg", "rms_current_a", "peak_wheel_rpm", "saturation_fraction"}) {
    EXPECT_TRUE(j.at("groups").at(0).contains(key)) << key;
  }
  EXPECT_FALSE(j.at("groups").at(0).contains("motor"));  // the motor state is one of the conditions
  EXPECT_EQ(j.at("controller").at("kind"), "lqr");
  EXPECT_TRUE(j.at("groups").at(0).at("time_to_fall").at("median_s").is_null());
  EXPECT_EQ(j.at("groups").at(1).at("name"), "E (motor disabled)");
  const std::string text = format_table(p);
  EXPECT_NE(text.find("best E"), std::string::npos);
  // The name column fits the longest name: the accelerometer std starts at the same place in every row.
  const auto column_of = [&](const std::string& row_start, const std::string& value) {
    const std::size_t row = text.find("\n" + row_start + " ");
    return row == std::string::npos ? std::string::npos : text.find(value, row) - row;
  };
  EXPECT_EQ(column_of("A", "0.92"), column_of("E (motor disabled)", "0.11"));
  EXPECT_EQ(prediction_figure(p).panels.size(), 2u);
}

TEST(Prediction, RejectsBadOptions) {
  const Plant plant{PlantParameters{}};
  MonteCarloOptions o;
  EXPECT_THROW(predict_balance(plant, thesis_controller(), {}, o), UsageError);
  o.runs = 0;
  EXPECT_THROW(predict_balance(plant, thesis_controller(), thesis_table_4_1_scenarios(), o), UsageError);
}

TEST(PlantFiles, ShippedVariantsLoadWithTheirDisagreements) {
  const auto root = test::project_root();
  const PlantParameters text = load_plant(root / "data/plants/thesis-text.json");
  const PlantParameters script = load_plant(root / "data/plants/thesis-script.json");
  EXPECT_EQ(text.gear.ratio, 10.0);
  EXPECT_EQ(text.driver.supply_voltage, 24.0);
  EXPECT_EQ(script.gear.ratio, 5.2);
  EXPECT_EQ(script.driver.supply_voltage, 48.0);
  EXPECT_NEAR(text.motor.rotor_inertia, 138e-7, 1e-15);
  EXPECT_NEAR(text.body.com_distance, 0.17 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(text.body.lie_down_angle, std::numbers::pi / 4, 1e-15);
}

TEST(PlantFiles, MalformedFilesAreInputErrors) {
  test::TempDir dir;
  std::ofstream(dir / "bad.json") << "{\n  \"body\": {\"mass_kg\": \"heavy\"}\n}\n";
  EXPECT_THROW(load_plant(dir / "bad.json"), InputError);
  std::ofstream(dir / "broken.json") << "{\n  \"body\": \n";
  try {
    load_plant(dir / "broken.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_GE(e.line(), 2u);
  }
  std::ofstream(dir / "negative.json") << "{\"motor\": {\"resistance_ohm\": -1}}";
  EXPECT_THROW(load_plant(dir / "negative.json"), InputError);
  EXPECT_THROW(load_plant(dir / "absent.json"), IoError);
}

}  // namespace
}  // namespace imutk::sim
