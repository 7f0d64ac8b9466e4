#include "imutk/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::sim {
namespace {

constexpr double kRadPerSecToRpm = 60.0 / (2.0 * std::numbers::pi);

// The H-bridge: |v| limited by the supply, duty in 1/pwm_steps steps (round to nearest).
double applied_voltage(double command, const DriverParameters& d) {
  double v = std::clamp(command, -d.supply_voltage, d.supply_voltage);
  if (d.pwm_steps > 0) v = std::round(v / d.supply_voltage * d.pwm_steps) / d.pwm_steps * d.supply_voltage;
  return v;
}

}  // namespace

void check_run_limits(const ControllerSpec& controller, const SensorNoise& sensors, const RunOptions& o) {
  const auto rate = [](double hz, const char* what) {
    if (!(hz > 0.0 && hz <= max_simulated_rate_hz))
      throw UsageError(std::string(what) + " " + format_number(hz) + " Hz is outside (0, " +
                       format_number(max_simulated_rate_hz) + "] Hz, the rates the simulation supports");
  };
  rate(controller.rate_hz, "the control loop rate");
  rate(sensors.rate_hz, "the sensor rate");
  rate(o.record_rate_hz, "the trajectory recording rate");
  if (!(o.duration > 0.0)) throw UsageError("run duration must be positive, not " + format_number(o.duration) + " s");
  if (!(o.hold_time >= 0.0)) throw UsageError("the hold time must be zero or positive");
  const double steps = (o.duration + o.hold_time) * std::max(controller.rate_hz, sensors.rate_hz);
  if (!(steps <= max_steps_per_run))
    throw UsageError("a run of " + format_number(o.duration) + " s at " +
                     format_number(std::max(controller.rate_hz, sensors.rate_hz)) + " Hz needs " + format_number(steps) +
                     " steps, more than the " + format_number(max_steps_per_run) +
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

// The running sums and the recorded trajectory of one run, taken at every sensor sample.
struct SampleRecorder {
  long record_every = 1;
  bool record_trajectory = false;
  long samples = 0;
  double sum_angle2 = 0.0, sum_current2 = 0.0;

  void take(const State& s, double t, double estimate_deg, double accel_deg, const DriveInput& drive,
            RunResult& result) {
    const double angle_deg = s[kAngle] * deg_per_rad;
    sum_angle2 += angle_deg * angle_deg;
    sum_current2 += s[kCurrent] * s[kCurrent];
    result.peak_angle_deg = std::max(result.peak_angle_deg, std::abs(angle_deg));
    result.peak_wheel_rpm = std::max(result.peak_wheel_rpm, std::abs(s[kWheelSpeed]) * kRadPerSecToRpm);
    if (record_trajectory && samples % record_every == 0) {
      Trajectory& tr = result.trajectory;
      tr.time.push_back(t);
      tr.angle_deg.push_back(angle_deg);
      tr.estimate_deg.push_back(estimate_deg);
      tr.accel_angle_deg.push_back(accel_deg);
      tr.voltage.push_back(drive.enabled ? drive.voltage : 0.0);
      tr.current.push_back(s[kCurrent]);
      tr.wheel_rpm.push_back(s[kWheelSpeed] * kRadPerSecToRpm);
    }
    ++samples;
  }
};

// One closed-loop run: the firmware's loop at the control rate (filter, controller, H-bridge) over the plant
// integrated by CVODE, the sensors sampled at their own rate in between.
template <typename Real>
class ClosedLoopRun {
 public:
  ClosedLoopRun(const Plant& plant, const ControllerSpec& spec, const SensorNoise& noise, const RunOptions& o)
      : plant_(plant), spec_(spec), noise_(noise), o_(o), Tc_(1.0 / spec.rate_hz), Ts_(1.0 / noise.rate_hz),
        controller_(spec), imu_(noise, o.seed), filter_(o.filter), integrator_(plant, o.solver),
        x_(plant.initial_state(o.initial_angle, o.initial_rate)) {
    recorder_.record_every = std::max(1L, std::lround(noise.rate_hz / o.record_rate_hz));
    recorder_.record_trajectory = o.record_trajectory;
  }

  RunResult run() {
    hold_before_release();
    take_sample(x_, 0.0);
    sensor_index_ = 1;
    const long controls = static_cast<long>(std::floor(o_.duration * spec_.rate_hz + 1e-9));
    for (long k = 0; k < controls && !fallen_; ++k) control_interval(k);
    result_.stayed_up = !fallen_;
    if (!fallen_) result_.time_to_fall = controls * Tc_;
    result_.rms_angle_deg = std::sqrt(recorder_.sum_angle2 / recorder_.samples);
    result_.rms_current = std::sqrt(recorder_.sum_current2 / recorder_.samples);
    result_.saturation_fraction = intervals_ > 0 ? static_cast<double>(saturated_) / intervals_ : 0.0;
    result_.solver = integrator_.statistics();
    return result_;
  }

 private:
  void take_sample(const State& s, double t) {
    if (noise_.position) {
      double dx[kMaxStates];
      plant_.derivatives(s.data(), drive_, dx);
      const double tilt = accelerometer_tilt({s[kAngle], s[kRate], dx[kRate]}, *noise_.position,
                                             plant_.parameters().body.gravity);
      latest_ = imu_.sample(tilt, s[kRate], dx[kWheelSpeed]);  // the gyro takes the rate, the accelerometer the tilt
    } else {
      latest_ = imu_.sample(s[kAngle], s[kRate], plant_.wheel_acceleration(s.data(), drive_));
    }
    recorder_.take(s, t, filter_.angle(), latest_.accel_angle_deg, drive_, result_);
  }

  // Held still before release: the sensors run at their rate, the filter at the loop rate, the motor is off.
  void hold_before_release() {
    latest_ = imu_.sample(x_[kAngle], 0.0, 0.0);
    filter_.set_angle(latest_.accel_angle_deg);  // the firmware starts the filter at the accelerometer angle
    const long hold_samples = std::lround(o_.hold_time * noise_.rate_hz);
    for (long j = 1; j <= hold_samples; ++j) {
      latest_ = imu_.sample(x_[kAngle], 0.0, 0.0);
      if (static_cast<long>(std::floor(j * Ts_ * spec_.rate_hz + 1e-9)) >
          static_cast<long>(std::floor((j - 1) * Ts_ * spec_.rate_hz + 1e-9))) {
        filter_.update(latest_.accel_angle_deg, latest_.gyro_rate_dps, Tc_);
      }
    }
  }

  // Control step k: the filter and controller on the latest sample, then the plant held at that drive to the next
  // control instant.
  void control_interval(long k) {
    const PlantParameters& p = plant_.parameters();
    const double t0 = k * Tc_, t1 = (k + 1) * Tc_;
    if (!drive_.enabled && p.driver.shutdown_recovery >= 0.0 && t0 >= fault_time_ + p.driver.shutdown_recovery) {
      drive_.enabled = true;
    }
    filter_.update(latest_.accel_angle_deg, latest_.gyro_rate_dps, Tc_);
    const double command = controller_.step(
        ControllerInput{filter_.angle(), filter_.rate(), x_[kWheelSpeed], x_[kCurrent]});
    drive_.voltage = drive_.enabled ? applied_voltage(command, p.driver) : 0.0;
    ++intervals_;
    if (std::abs(command) >= std::min(spec_.clamp_voltage, p.driver.supply_voltage) - 1e-12) ++saturated_;
    // Zero-order hold: CVODE stops at every control instant and goes on with the new drive (integrator.hpp).
    if (k == 0) {
      integrator_.restart(t0, x_, drive_, t1);
    } else {
      integrator_.hold(drive_, t1);
    }
    integrate_to(t1);
  }

  // Integrates to t1, stopping at every sensor sample due, an overcurrent trip (the bridge opens and the run goes
  // on with the motor off) or the fall.
  void integrate_to(double t1) {
    for (;;) {
      const double ts = sensor_index_ * Ts_;
      const bool sample_due = ts <= t1 + 1e-12 * t1;
      // A sample within rounding of the control instant (3 kHz sensors, 1 kHz loop) is taken at the instant
      // itself, so that the interval always ends at CVODE's stop time.
      const bool at_instant = ts >= t1 - 1e-12 * t1;
      const double target = sample_due && !at_instant ? ts : t1;
      const AdvanceResult r = integrator_.advance(target);
      x_ = integrator_.state();
      if (r.event == PlantEvent::lie_down) {
        fallen_ = true;
        result_.time_to_fall = r.time;
        return;
      }
      if (r.event == PlantEvent::overcurrent) {
        if (!result_.shutdown) result_.shutdown_time = r.time;
        result_.shutdown = true;
        fault_time_ = r.time;
        drive_.enabled = false;
        x_[kCurrent] = 0.0;  // the bridge opens; the winding current collapses within microseconds
        integrator_.restart(r.time, x_, drive_, t1);
        continue;
      }
      if (!sample_due) return;
      take_sample(x_, ts);
      ++sensor_index_;
      if (at_instant) return;
    }
  }

  const Plant& plant_;
  const ControllerSpec& spec_;
  const SensorNoise& noise_;
  const RunOptions& o_;
  const double Tc_, Ts_;  // control and sensor periods
  Controller controller_;
  ImuSimulator imu_;
  FilterRunner<Real> filter_;
  PlantIntegrator integrator_;
  State x_;
  RunResult result_;
  SampleRecorder recorder_;
  DriveInput drive_{0.0, true};
  double fault_time_ = 0.0;
  long sensor_index_ = 0;  // next sensor sample at sensor_index_ * Ts_
  long saturated_ = 0, intervals_ = 0;
  ImuSample latest_{};
  bool fallen_ = false;
};

template <typename Real>
RunResult run(const Plant& plant, const ControllerSpec& spec, const SensorNoise& noise, const RunOptions& o) {
  check_run_limits(spec, noise, o);
  return ClosedLoopRun<Real>(plant, spec, noise, o).run();
}

}  // namespace

RunResult simulate_run(const Plant& plant, const ControllerSpec& controller, const SensorNoise& sensors,
                       const RunOptions& options) {
  return options.double_filter ? run<double>(plant, controller, sensors, options)
                               : run<float>(plant, controller, sensors, options);
}

}  // namespace imutk::sim
