#include "imutk/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"

namespace imutk::sim {
namespace {

constexpr double kRadToDeg = deg_per_rad;
constexpr double kRadPerSecToRpm = 60.0 / (2.0 * std::numbers::pi);

// The H-bridge: |v| limited by the supply, duty in 1/pwm_steps steps (round to nearest).
double applied_voltage(double command, const DriverParameters& d) {
  double v = std::clamp(command, -d.supply_voltage, d.supply_voltage);
  if (d.pwm_steps > 0) v = std::round(v / d.supply_voltage * d.pwm_steps) / d.pwm_steps * d.supply_voltage;
  return v;
}

std::string shortest(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

void check_run_limits(const ControllerSpec& controller, const SensorNoise& sensors, const RunOptions& o) {
  const auto rate = [](double hz, const char* what) {
    if (!(hz > 0.0 && hz <= max_simulated_rate_hz))
      throw UsageError(std::string(what) + " " + shortest(hz) + " Hz is outside (0, " +
                       shortest(max_simulated_rate_hz) + "] Hz, the rates the simulation supports");
  };
  rate(controller.rate_hz, "the control loop rate");
  rate(sensors.rate_hz, "the sensor rate");
  rate(o.record_rate_hz, "the trajectory recording rate");
  if (!(o.duration > 0.0)) throw UsageError("run duration must be positive, not " + shortest(o.duration) + " s");
  if (!(o.hold_time >= 0.0)) throw UsageError("the hold time must be zero or positive");
  const double steps = (o.duration + o.hold_time) * std::max(controller.rate_hz, sensors.rate_hz);
  if (!(steps <= max_steps_per_run))
    throw UsageError("a run of " + shortest(o.duration) + " s at " +
                     shortest(std::max(controller.rate_hz, sensors.rate_hz)) + " Hz needs " + shortest(steps) +
                     " steps, more than the " + shortest(max_steps_per_run) +
                     " one run simulates; shorten the duration or lower the rates");
}

namespace {

template <typename Real>
struct FilterRunner {
  kalman::AngleFilter<Real> filter;
  explicit FilterRunner(const kalman::FilterConstants<double>& c)
      : filter(kalman::FilterConstants<Real>{Real(c.q_angle), Real(c.q_bias), Real(c.r_measure)}) {}
  void set_angle(double a) { filter.set_angle(Real(a)); }
  void update(double z, double r, double dt) { filter.update(Real(z), Real(r), Real(dt)); }
  double angle() const { return double(filter.angle()); }
  double rate() const { return double(filter.rate()); }
};

template <typename Real>
RunResult run(const Plant& plant, const ControllerSpec& spec, const SensorNoise& noise, const RunOptions& o) {
  check_run_limits(spec, noise, o);
  const PlantParameters& p = plant.parameters();
  const double Tc = 1.0 / spec.rate_hz;
  const double Ts = 1.0 / noise.rate_hz;
  const long controls = static_cast<long>(std::floor(o.duration * spec.rate_hz + 1e-9));
  const long record_every = std::max(1L, std::lround(noise.rate_hz / o.record_rate_hz));

  Controller controller(spec);
  ImuSimulator imu(noise, o.seed);
  FilterRunner<Real> filter(o.filter);
  PlantIntegrator integrator(plant, o.solver);
  State x = plant.initial_state(o.initial_angle, o.initial_rate);

  RunResult result;
  DriveInput drive{0.0, true};
  double fault_time = 0.0;
  long sensor_index = 0;  // next sensor sample at sensor_index * Ts
  long samples = 0, saturated = 0, intervals = 0;
  double sum_angle2 = 0.0, sum_current2 = 0.0;
  ImuSample latest{};
  bool fallen = false;

  auto take_sample = [&](const State& s, double t) {
    latest = imu.sample(s[kAngle], s[kRate], plant.wheel_acceleration(s.data(), drive));
    const double angle_deg = s[kAngle] * kRadToDeg;
    sum_angle2 += angle_deg * angle_deg;
    sum_current2 += s[kCurrent] * s[kCurrent];
    result.peak_angle_deg = std::max(result.peak_angle_deg, std::abs(angle_deg));
    result.peak_wheel_rpm = std::max(result.peak_wheel_rpm, std::abs(s[kWheelSpeed]) * kRadPerSecToRpm);
    if (o.record_trajectory && samples % record_every == 0) {
      Trajectory& tr = result.trajectory;
      tr.time.push_back(t);
      tr.angle_deg.push_back(angle_deg);
      tr.estimate_deg.push_back(filter.angle());
      tr.voltage.push_back(drive.enabled ? drive.voltage : 0.0);
      tr.current.push_back(s[kCurrent]);
      tr.wheel_rpm.push_back(s[kWheelSpeed] * kRadPerSecToRpm);
    }
    ++samples;
  };

  // Held still before release: the sensors run at their rate, the filter at the loop rate, the motor is off.
  latest = imu.sample(x[kAngle], 0.0, 0.0);
  filter.set_angle(latest.accel_angle_deg);  // the firmware starts the filter at the accelerometer angle
  const long hold_samples = std::lround(o.hold_time * noise.rate_hz);
  for (long j = 1; j <= hold_samples; ++j) {
    latest = imu.sample(x[kAngle], 0.0, 0.0);
    if (static_cast<long>(std::floor(j * Ts * spec.rate_hz + 1e-9)) >
        static_cast<long>(std::floor((j - 1) * Ts * spec.rate_hz + 1e-9))) {
      filter.update(latest.accel_angle_deg, latest.gyro_rate_dps, Tc);
    }
  }

  take_sample(x, 0.0);
  sensor_index = 1;

  for (long k = 0; k < controls && !fallen; ++k) {
    const double t0 = k * Tc, t1 = (k + 1) * Tc;
    if (!drive.enabled && p.driver.shutdown_recovery >= 0.0 && t0 >= fault_time + p.driver.shutdown_recovery) {
      drive.enabled = true;
    }
    filter.update(latest.accel_angle_deg, latest.gyro_rate_dps, Tc);
    const double command = controller.step(
        ControllerInput{filter.angle(), filter.rate(), x[kWheelSpeed], x[kCurrent]});
    drive.voltage = drive.enabled ? applied_voltage(command, p.driver) : 0.0;
    ++intervals;
    if (std::abs(command) >= std::min(spec.clamp_voltage, p.driver.supply_voltage) - 1e-12) ++saturated;
    // Zero-order hold: CVODE stops at every control instant and goes on with the new drive (integrator.hpp).
    if (k == 0) {
      integrator.restart(t0, x, drive, t1);
    } else {
      integrator.hold(drive, t1);
    }
    for (;;) {
      const double ts = sensor_index * Ts;
      const bool sample_due = ts <= t1 + 1e-12 * t1;
      // A sample within rounding of the control instant (3 kHz sensors, 1 kHz loop) is taken at the instant
      // itself, so that the interval always ends at CVODE's stop time.
      const bool at_instant = ts >= t1 - 1e-12 * t1;
      const double target = sample_due && !at_instant ? ts : t1;
      const AdvanceResult r = integrator.advance(target);
      x = integrator.state();
      if (r.event == PlantEvent::lie_down) {
        fallen = true;
        result.time_to_fall = r.time;
        break;
      }
      if (r.event == PlantEvent::overcurrent) {
        if (!result.shutdown) result.shutdown_time = r.time;
        result.shutdown = true;
        fault_time = r.time;
        drive.enabled = false;
        x[kCurrent] = 0.0;  // the bridge opens; the winding current collapses within microseconds
        integrator.restart(r.time, x, drive, t1);
        continue;
      }
      if (sample_due) {
        take_sample(x, ts);
        ++sensor_index;
        if (at_instant) break;
      } else {
        break;
      }
    }
  }
  result.stayed_up = !fallen;
  if (!fallen) result.time_to_fall = controls * Tc;
  result.rms_angle_deg = std::sqrt(sum_angle2 / samples);
  result.rms_current = std::sqrt(sum_current2 / samples);
  result.saturation_fraction = intervals > 0 ? static_cast<double>(saturated) / intervals : 0.0;
  result.solver = integrator.statistics();
  return result;
}

}  // namespace

RunResult simulate_run(const Plant& plant, const ControllerSpec& controller, const SensorNoise& sensors,
                       const RunOptions& options) {
  return options.double_filter ? run<double>(plant, controller, sensors, options)
                               : run<float>(plant, controller, sensors, options);
}

}  // namespace imutk::sim
