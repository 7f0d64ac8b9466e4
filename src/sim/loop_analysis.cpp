#include "imutk/sim/loop_analysis.hpp"

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/kalman/steady_state.hpp"
#include "imutk/sim/lqr.hpp"

namespace imutk::sim {

Eigen::MatrixXd closed_loop_matrix(const Plant& plant, const ControllerSpec& spec,
                                   const kalman::FilterConstants<double>& filter, double g) {
  const double T = 1.0 / spec.rate_hz;
  const Linearization lin = plant.linearize();
  const DiscreteModel dm = discretize(lin.A, lin.B, T);
  const kalman::SteadyState steady = kalman::steady_state(filter, T);
  const double k0 = steady.gain[0], k1 = steady.gain[1];
  const int d = spec.delay_samples;
  // State s[k] = [x (4), angle estimate a[k-1] (deg), bias estimate b[k-1] (deg/s), integral I[k-1], q_1..q_d].
  const int ia = 4, ib = 5, ii = 6, iq = 7, n = 7 + d;
  using Row = Eigen::RowVectorXd;
  auto unit = [n](int k) { Row r = Row::Zero(n); r[k] = 1.0; return r; };
  // Measurements of x[k] in the filter's units.
  const Row z = deg_per_rad * unit(kAngle), r = deg_per_rad * unit(kRate);
  // TKJ filter: predicted angle p = a + T (r - b); a' = p + k0 (z - p); b' = b + k1 (z - p); rate out = r - b.
  const Row p = unit(ia) + T * (r - unit(ib));
  const Row a_new = p + k0 * (z - p);
  const Row b_new = unit(ib) + k1 * (z - p);
  const Row rate_out = r - unit(ib);
  const Row i_new = unit(ii) + T * a_new;
  Row v = Row::Zero(n);
  switch (spec.kind) {
    case ControllerKind::thesis:
      v = g * spec.kp * a_new;
      break;
    case ControllerKind::pid:
      v = g * (spec.kp * a_new + spec.ki * i_new + spec.kd * rate_out);
      break;
    case ControllerKind::lqr: {
      const Eigen::RowVectorXd& K = spec.lqr_gain;
      v = -g * (K[0] * a_new / deg_per_rad + K[1] * rate_out / deg_per_rad + K[2] * unit(kWheelSpeed) +
                K[3] * unit(kCurrent));
      for (int k = 0; k < d; ++k) v -= g * K[4 + k] * unit(iq + k);
      break;
    }
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  M.topLeftCorner(4, 4) = dm.A;
  if (d == 0) {
    M.topRows(4) += dm.B * v;
  } else {
    M.block(0, iq, 4, 1) = dm.B;
    for (int k = 0; k + 1 < d; ++k) M(iq + k, iq + k + 1) = 1.0;
    M.row(iq + d - 1) = v;
  }
  M.row(ia) = a_new;
  M.row(ib) = b_new;
  M.row(ii) = spec.kind == ControllerKind::pid ? i_new : Row::Zero(n);
  return M;
}

namespace {

// The intervals of gain factors g in [1e-3, 1e3] for which the linear loop is stable (spectral radius below 1): a
// scan on a log grid, each crossing refined by bisection.
std::vector<Interval> stable_gain_intervals(const std::function<double(double)>& radius) {
  std::vector<Interval> intervals;
  const int points = 241;
  double previous_g = 0.0;
  bool previous_stable = false;
  for (int k = 0; k < points; ++k) {
    const double g = std::pow(10.0, -3.0 + 6.0 * k / (points - 1));
    const bool stable = radius(g) < 1.0;
    if (k > 0 && stable != previous_stable) {
      double lo = previous_g, hi = g;
      for (int it = 0; it < 40; ++it) {
        const double mid = std::sqrt(lo * hi);
        ((radius(mid) < 1.0) == previous_stable ? lo : hi) = mid;
      }
      const double crossing = std::sqrt(lo * hi);
      if (stable) intervals.push_back({crossing, 1e3});
      else if (!intervals.empty()) intervals.back().hi = crossing;
    } else if (k == 0 && stable) {
      intervals.push_back({1e-3, 1e3});
    }
    previous_g = g;
    previous_stable = stable;
  }
  return intervals;
}

// What the analysis means, in the order a reader needs it.
std::vector<std::string> loop_findings(const LoopAnalysis& a, const ControllerSpec& spec, const PlantParameters& p) {
  std::vector<std::string> findings;
  findings.push_back("open-loop unstable pole " + format_fixed(a.open_loop_unstable_pole, 2) +
                     " 1/s: a tilt error grows e-fold every " + format_fixed(1e3 * a.open_loop_time_constant, 0) +
                     " ms");
  const std::string delay = spec.delay_samples == 0   ? std::string("no computation delay")
                            : spec.delay_samples == 1 ? std::string("1 sample of computation delay")
                                                      : std::to_string(spec.delay_samples) + " samples of computation delay";
  findings.push_back("loop period " + format_fixed(1e3 * a.loop_period, 1) + " ms with " + delay +
                     ": effective delay " + format_fixed(1e3 * a.effective_delay, 0) + " ms");
  if (a.stable) {
    findings.push_back("linear closed loop stable: spectral radius " + format_fixed(a.spectral_radius, 4) +
                       "; gain margin x" + format_number(a.gain_margin_up.value_or(0.0), digits::ratio) + " up, x" +
                       format_number(a.gain_margin_down.value_or(0.0), digits::ratio) + " down");
  } else {
    findings.push_back("linear closed loop UNSTABLE at the nominal gains: spectral radius " +
                       format_fixed(a.spectral_radius, 4) + ", errors double every " +
                       format_fixed(1e3 * a.error_doubling_time, 0) + " ms");
    if (a.stable_gain_intervals.empty()) {
      findings.push_back(
          "no scaling of the gains in [0.001, 1000] stabilises the linear loop" +
          std::string(spec.kind == ControllerKind::thesis
                          ? ": a proportional-only law gives no damping of the body rate, and the filter lag and "
                            "delay only add phase lag"
                          : ""));
    } else {
      for (const Interval& i : a.stable_gain_intervals) {
        findings.push_back("the linear loop would be stable with the gains scaled by " +
                           format_number(i.lo, digits::ratio) + " .. " + format_number(i.hi, digits::ratio));
      }
    }
  }
  findings.push_back("Kalman filter (steady state) accelerometer bandwidth " + format_fixed(a.filter_bandwidth_hz, 2) +
                     " Hz at this rate");
  if (a.saturation_angle_deg > 0) {
    findings.push_back("the command reaches the " + format_fixed(spec.clamp_voltage, 0) + " V clamp at " +
                       format_fixed(a.saturation_angle_deg, 1) + " deg of tilt");
  }
  if (a.shutdown_voltage > 0) {
    std::string s = "a stalled motor draws the " + format_fixed(p.driver.shutdown_current, 1) +
                    " A shutdown current at " + format_fixed(a.shutdown_voltage, 2) + " V";
    if (spec.kind != ControllerKind::lqr && spec.kp > 0) {
      s += ", which a proportional command of " + format_fixed(spec.kp, 2) + " V/deg asks for at " +
           format_fixed(a.shutdown_voltage / spec.kp, 2) + " deg of tilt";
    }
    findings.push_back(s);
  }
  return findings;
}

}  // namespace

LoopAnalysis analyse_loop(const Plant& plant, const ControllerSpec& spec,
                          const kalman::FilterConstants<double>& filter) {
  LoopAnalysis a;
  const Eigen::Matrix4d A = plant.linearize().A;
  a.open_loop_unstable_pole = A.eigenvalues().real().maxCoeff();
  a.open_loop_time_constant = 1.0 / a.open_loop_unstable_pole;
  a.loop_period = 1.0 / spec.rate_hz;
  a.effective_delay = (spec.delay_samples + 0.5) * a.loop_period;
  a.filter_bandwidth_hz = kalman::accel_bandwidth_hz(kalman::steady_state(filter, a.loop_period), a.loop_period);
  const auto radius = [&](double g) {
    return closed_loop_matrix(plant, spec, filter, g).eigenvalues().cwiseAbs().maxCoeff();
  };
  a.spectral_radius = radius(1.0);
  a.stable = a.spectral_radius < 1.0;
  if (!a.stable) a.error_doubling_time = a.loop_period * std::log(2.0) / std::log(a.spectral_radius);
  a.stable_gain_intervals = stable_gain_intervals(radius);
  for (const Interval& interval : a.stable_gain_intervals) {
    if (interval.lo <= 1.0 && 1.0 <= interval.hi) {
      a.gain_margin_up = interval.hi;
      a.gain_margin_down = interval.lo;
    }
  }
  const PlantParameters& p = plant.parameters();
  a.shutdown_voltage = p.driver.shutdown_current > 0 ? p.driver.shutdown_current * p.motor.resistance : 0.0;
  if (spec.kind != ControllerKind::lqr && spec.kp > 0) a.saturation_angle_deg = spec.clamp_voltage / spec.kp;

  a.findings = loop_findings(a, spec, p);
  return a;
}

ControllerSpec tune_pid(const Plant& plant, double rate_hz, const kalman::FilterConstants<double>& filter,
                        int delay_samples) {
  ControllerSpec spec;
  spec.kind = ControllerKind::pid;
  spec.rate_hz = rate_hz;
  spec.delay_samples = delay_samples;
  spec.ki = 0.0;
  double best = 1e300, best_kp = 0.0, best_kd = 0.0;
  const int grid = 30;
  // Keep 1 deg of tilt below the voltage at which a stalled motor trips the driver's over-current shutdown.
  const PlantParameters& p = plant.parameters();
  const double kp_max = p.driver.shutdown_current > 0
                            ? std::min(100.0, p.driver.shutdown_current * p.motor.resistance)
                            : 100.0;
  for (int a = 0; a < grid; ++a) {
    for (int b = 0; b < grid; ++b) {
      spec.kp = 0.3 * std::pow(kp_max / 0.3, a / double(grid - 1));
      spec.kd = 0.003 * std::pow(1000.0, b / double(grid - 1));
      const double rho = closed_loop_matrix(plant, spec, filter).eigenvalues().cwiseAbs().maxCoeff();
      if (rho < best) {
        best = rho;
        best_kp = spec.kp;
        best_kd = spec.kd;
      }
    }
  }
  spec.kp = best_kp;
  spec.kd = best_kd;
  return spec;
}

nlohmann::json to_json(const LoopAnalysis& a) {
  nlohmann::json intervals = nlohmann::json::array();
  for (const Interval& i : a.stable_gain_intervals) intervals.push_back({i.lo, i.hi});
  nlohmann::json j{{"open_loop_unstable_pole_per_s", a.open_loop_unstable_pole},
                   {"open_loop_time_constant_s", a.open_loop_time_constant},
                   {"loop_period_s", a.loop_period},
                   {"effective_delay_s", a.effective_delay},
                   {"filter_bandwidth_hz", a.filter_bandwidth_hz},
                   {"spectral_radius", a.spectral_radius},
                   {"stable", a.stable},
                   {"error_doubling_time_s", a.error_doubling_time},
                   {"stable_gain_factor_intervals", intervals},
                   {"gain_margin_up", a.gain_margin_up ? nlohmann::json(*a.gain_margin_up) : nlohmann::json()},
                   {"gain_margin_down", a.gain_margin_down ? nlohmann::json(*a.gain_margin_down) : nlohmann::json()},
                   {"saturation_angle_deg", a.saturation_angle_deg},
                   {"shutdown_voltage_v", a.shutdown_voltage},
                   {"findings", a.findings}};
  return j;
}

}  // namespace imutk::sim
