// The accelerometer away from the pivot: exact at the pivot, the linearised model's error elsewhere, in the
// kinematics alone and in a closed-loop run.
#include "imutk/sim/lever_arm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "imutk/core/angle.hpp"
#include "imutk/sim/closed_loop.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/lqr.hpp"
#include "imutk/sim/plant.hpp"

namespace imutk::sim {
namespace {

constexpr double g = 9.82;

TEST(LeverArm, ExactAtThePivotWhateverTheMotion) {
  for (const double angle : {-0.7, -0.01, 0.0, 0.003, 0.4})
    for (const double rate : {-3.0, 0.0, 2.0})
      for (const double acceleration : {-50.0, 0.0, 20.0})
        EXPECT_NEAR(accelerometer_tilt({angle, rate, acceleration}, {}, g), angle, 1e-15)
            << angle << " " << rate << " " << acceleration;
}

TEST(LeverArm, ErrorFollowsTheLinearisedModelToSecondOrder) {
  // The lever arm of the cube's far corner, motions of the size the LQR causes; halving the motion must shrink the
  // departure from the linear prediction four times (it is second order), while the error itself halves.
  const LeverArm arm{0.05, 0.22};
  double previous_departure = 0.0, previous_error = 0.0;
  for (const double scale : {1.0, 0.5, 0.25}) {
    const BodyMotion motion{0.01 * scale, 0.3 * scale, 4.0 * scale};
    const double error = accelerometer_tilt(motion, arm, g) - motion.angle;
    const double predicted = linearised_tilt_error(motion, arm, g);
    EXPECT_LT(std::abs(error - predicted), 0.02 * std::abs(predicted)) << scale;
    EXPECT_NEAR(predicted, -(4.0 * scale * 0.22) / g + 0.09 * scale * scale * 0.05 / g, 1e-15);
    const double departure = std::abs(error - predicted);
    if (previous_departure > 0.0) {
      EXPECT_NEAR(departure / previous_departure, 0.25, 0.03) << scale;
      EXPECT_NEAR(error / previous_error, 0.5, 0.02) << scale;
    }
    previous_departure = departure;
    previous_error = error;
  }
}

// A closed-loop LQR run with noise-free accelerometer readings recorded at every sensor sample.
Trajectory noise_free_run(const Plant& plant, std::optional<LeverArm> position) {
  SensorNoise sensors;
  sensors.accel.angle_std = 0.0;
  sensors.position = position;
  RunOptions o;
  o.duration = 2.0;
  o.initial_angle = deg_to_rad(1.0);
  o.record_trajectory = true;
  o.record_rate_hz = sensors.rate_hz;
  const RunResult r = simulate_run(plant, lqr_controller(plant, 1000.0), sensors, o);
  EXPECT_TRUE(r.stayed_up);
  return r.trajectory;
}

TEST(LeverArm, ClosedLoopAccelerometerIsExactAtThePivot) {
  const Plant plant{PlantParameters{}};
  const Trajectory t = noise_free_run(plant, LeverArm{});
  ASSERT_GT(t.time.size(), 1000u);
  for (std::size_t k = 0; k < t.time.size(); ++k) ASSERT_NEAR(t.accel_angle_deg[k], t.angle_deg[k], 1e-12) << k;
}

TEST(LeverArm, ClosedLoopErrorMatchesTheLinearisedPrediction) {
  // At 0.2 m up the body the accelerometer's error is -y alpha / g; alpha from the recorded true angle's second
  // differences at the 1 kHz sensor instants.
  const Plant plant{PlantParameters{}};
  const LeverArm arm{0.0, 0.2};
  const Trajectory t = noise_free_run(plant, arm);
  const double dt = t.time[2] - t.time[1];
  double error2 = 0.0, departure2 = 0.0;
  for (std::size_t k = 2; k + 1 < t.time.size(); ++k) {
    const double alpha = (t.angle_deg[k + 1] - 2 * t.angle_deg[k] + t.angle_deg[k - 1]) / (dt * dt) * rad_per_deg;
    const double rate = (t.angle_deg[k + 1] - t.angle_deg[k - 1]) / (2 * dt) * rad_per_deg;
    const double predicted = linearised_tilt_error({0.0, rate, alpha}, arm, plant.parameters().body.gravity);
    const double error = (t.accel_angle_deg[k] - t.angle_deg[k]) * rad_per_deg;
    error2 += error * error;
    departure2 += (error - predicted) * (error - predicted);
  }
  EXPECT_GT(std::sqrt(error2 / t.time.size()), deg_to_rad(0.01));  // the lever arm matters at this size
  EXPECT_LT(std::sqrt(departure2 / error2), 0.05);
}

}  // namespace
}  // namespace imutk::sim
