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

// A closed-loop run with noise-free accelerometer readings recorded at every sensor sample.
Trajectory noise_free_run(const Plant& plant, const ControllerSpec& controller, std::optional<LeverArm> position) {
  SensorNoise sensors;
  sensors.accel.angle_std = 0.0;
  sensors.position = position;
  RunOptions o;
  o.duration = 2.0;
  o.initial_angle = deg_to_rad(1.0);
  o.record_trajectory = true;
  o.record_rate_hz = sensors.rate_hz;
  return simulate_run(plant, controller, sensors, o).trajectory;
}

TEST(LeverArm, ClosedLoopAccelerometerIsExactAtThePivot) {
  const Plant plant{PlantParameters{}};
  const Trajectory t = noise_free_run(plant, lqr_controller(plant, 1000.0), LeverArm{});
  ASSERT_GT(t.time.size(), 1000u);  // it balanced for the whole run
  for (std::size_t k = 0; k < t.time.size(); ++k) ASSERT_NEAR(t.accel_angle_deg[k], t.angle_deg[k], 1e-12) << k;
}

TEST(LeverArm, ClosedLoopErrorMatchesTheLinearisedPrediction) {
  // The cube released at 1 deg with the motor commanded to 0 V falls under gravity alone (a smooth alpha). An
  // accelerometer 0.2 m up and 0.03 m aside reads -(y alpha - x omega^2) / g less than the tilt (the tangential term
  // dominates: a falling body's accelerometer feels part of gravity cancelled), alpha and omega from the recorded
  // true angle's differences at the 1 kHz sensor instants, up to 5 deg of tilt (where the error reaches 0.15 rad
  // and atan2's curvature about 2 % of it).
  const Plant plant{PlantParameters{}};
  ControllerSpec idle = thesis_controller();
  idle.kp = 0.0;
  const LeverArm arm{0.03, 0.2};
  const Trajectory t = noise_free_run(plant, idle, arm);
  const double dt = t.time[2] - t.time[1];
  double error2 = 0.0, departure2 = 0.0;
  std::size_t compared = 0;
  for (std::size_t k = 2; k + 1 < t.time.size() && std::abs(t.angle_deg[k]) < 5.0; ++k, ++compared) {
    const double alpha = (t.angle_deg[k + 1] - 2 * t.angle_deg[k] + t.angle_deg[k - 1]) / (dt * dt) * rad_per_deg;
    const double rate = (t.angle_deg[k + 1] - t.angle_deg[k - 1]) / (2 * dt) * rad_per_deg;
    const double predicted = linearised_tilt_error({0.0, rate, alpha}, arm, plant.parameters().body.gravity);
    const double error = (t.accel_angle_deg[k] - t.angle_deg[k]) * rad_per_deg;
    EXPECT_LT(error, 0.0) << k;
    error2 += error * error;
    departure2 += (error - predicted) * (error - predicted);
  }
  ASSERT_GT(compared, 150u);
  EXPECT_GT(std::sqrt(error2 / compared), deg_to_rad(1.0));  // the lever arm matters at this size
  EXPECT_LT(std::sqrt(departure2 / error2), 0.04);
}

}  // namespace
}  // namespace imutk::sim
