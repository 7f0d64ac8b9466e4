// The placement map: its grid, best point and region, the gain over a reference, the refusals, and the lever arm
// deciding the optimum when the vibration field is the same everywhere.
#include "imutk/sim/placement_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "imutk/core/error.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/plant_parameters.hpp"

namespace imutk::sim {
namespace {

PlantParameters cube() {
  PlantParameters p;
  const double h = 0.17 / std::sqrt(2.0);
  p.body.cross_section = CrossSection{{0.0, 0.0}, {h, h}, {-h, h}};
  return p;
}

// Measured placements with the same noise everywhere.
VibrationField flat_field(double std_deg) {
  return VibrationField({{"low", {0.0, 0.03}, std_deg, 1e-4},
                         {"left", {-0.1, 0.12}, std_deg, 1e-4},
                         {"right", {0.1, 0.12}, std_deg, 1e-4},
                         {"top", {0.0, 0.22}, std_deg, 1e-4}});
}

PlacementMapOptions small_map(const std::string& reference) {
  PlacementMapOptions o;
  o.columns = o.rows = 3;
  o.monte_carlo.runs = 12;
  o.monte_carlo.duration = 2.0;
  o.resamples = 300;
  o.reference = reference;
  return o;
}

TEST(PlacementMap, WithTheSameNoiseEverywhereTheLeverArmPutsTheOptimumNearThePivot) {
  const Plant plant(cube());
  const VibrationField field = flat_field(0.05);
  std::vector<MeasuredPlacement> measured;
  for (const auto& s : field.samples()) measured.push_back({s.name, s.position, s.std_deg});
  const PlacementMap map = map_placements(plant, lqr_controller(plant, 1000.0), field, SensorNoise{}, measured,
                                          small_map("top"));
  ASSERT_EQ(map.points.size(), 9u);
  // Grid points sit 0.04, 0.08, ... 0.20 m up from the pivot: the best is among the three nearest it.
  const auto& best = map.points[map.best];
  EXPECT_LT(best.position[1], 0.09);
  EXPECT_EQ(best.score.stayed_up, best.score.runs);
  EXPECT_TRUE(std::find(map.region.begin(), map.region.end(), map.best) != map.region.end());
  EXPECT_GT(map.probability_best, 0.0);
  ASSERT_TRUE(map.gain);
  EXPECT_EQ(map.gain->reference, "top");
  // 0.22 m up, the motor's reaction torque corrupts the accelerometer so much that the LQR loses the cube.
  EXPECT_EQ(map.gain->at_reference.stayed_up, 0u);
  EXPECT_DOUBLE_EQ(map.gain->success_difference, 1.0);
  EXPECT_GT(map.gain->success_difference_ci.lo, 0.5);
  EXPECT_FALSE(map.gain->rms_difference_deg);  // no run stayed up at both
  EXPECT_NEAR(map.gain->distance_m, std::hypot(best.position[0], best.position[1] - 0.22), 1e-12);
  // The grid, the four measured placements, the optimum at the top of its noise interval and at the field's four
  // other levels, which the gain's resamples draw from.
  EXPECT_EQ(map.gain->field_levels, 5);
  EXPECT_EQ(map.runs_simulated, (9u + 4u + 1u + 4u) * 12u);
}

TEST(PlacementMap, RefusesAPlantWithoutCrossSectionAndAnUnknownReference) {
  const VibrationField field = flat_field(0.3);
  const Plant plain{PlantParameters{}};
  EXPECT_THROW((void)map_placements(plain, thesis_controller(), field, SensorNoise{}, {}, small_map("")), UsageError);
  const Plant plant(cube());
  EXPECT_THROW((void)map_placements(plant, thesis_controller(), field, SensorNoise{}, {}, small_map("nowhere")),
               UsageError);
  PlacementMapOptions huge = small_map("");
  huge.columns = 201;
  EXPECT_THROW((void)map_placements(plant, thesis_controller(), field, SensorNoise{}, {}, huge), UsageError);
}

}  // namespace
}  // namespace imutk::sim
