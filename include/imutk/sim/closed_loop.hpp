#pragma once
// One balancing attempt: the plant integrated by CVODE, sampled by the simulated IMU at its own rate, the
// firmware's Kalman filter and a controller at the loop rate (zero-order hold on the drive between control
// instants), the driver's supply saturation, PWM duty quantisation and over-current shutdown.
#include <cstdint>
#include <vector>

#include "imutk/kalman/angle_filter.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/integrator.hpp"
#include "imutk/sim/plant.hpp"
#include "imutk/sim/sensors.hpp"

namespace imutk::sim {

// What one run can simulate: rates up to 100 kHz (IMUs sample at up to 32 kHz) and up to 1e8 sensor samples or
// control steps (a day at 1 kHz); beyond them a run would not finish in reasonable time or its step counts overflow.
inline constexpr double max_simulated_rate_hz = 1e5;
inline constexpr double max_steps_per_run = 1e8;

struct RunOptions {
  double duration = 10.0;       // s
  double initial_angle = 0.0;   // rad
  double initial_rate = 0.0;    // rad/s
  std::uint64_t seed = 1;       // sensor noise
  // Seconds the cube is held still at its initial tilt before release, the filter running and the motor off (as
  // one starts it by hand); without it the filter starts from a single noisy accelerometer sample.
  double hold_time = 1.0;
  bool double_filter = false;   // false: the filter in float, as the firmware computes it
  kalman::FilterConstants<double> filter;  // default: the TKJ library's
  SolverOptions solver = closed_loop_solver_options();
  bool record_trajectory = false;
  double record_rate_hz = 200.0;  // trajectory samples per second (at sensor instants)
};

struct Trajectory {
  // accel_angle_deg: the accelerometer's tilt as the filter received it (noise and lever-arm error included).
  std::vector<double> time, angle_deg, estimate_deg, accel_angle_deg, voltage, current, wheel_rpm;
};

struct RunResult {
  bool stayed_up = false;
  double time_to_fall = 0.0;      // s, when it lay down (duration when it stayed up)
  double rms_angle_deg = 0.0;     // over the time it was up, true angle
  double peak_angle_deg = 0.0;
  double rms_current = 0.0;       // A
  double peak_wheel_rpm = 0.0;
  double saturation_fraction = 0.0;  // of control intervals with the command at the clamp or the supply
  bool shutdown = false;          // the driver's over-current protection tripped
  double shutdown_time = 0.0;     // s, first trip
  SolverStatistics solver;
  Trajectory trajectory;          // when requested
};

// Throws UsageError naming the limit when the rates, duration or hold time fall outside what a run can simulate.
void check_run_limits(const ControllerSpec& controller, const SensorNoise& sensors, const RunOptions& options);

RunResult simulate_run(const Plant& plant, const ControllerSpec& controller, const SensorNoise& sensors,
                       const RunOptions& options);

}  // namespace imutk::sim
