#include "imutk/sim/loop_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>
#include <numbers>
#include <nlohmann/json.hpp>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"
#include "imutk/kalman/steady_state.hpp"
#include "imutk/sim/lqr.hpp"

namespace imutk::sim {
namespace {
constexpr double kRadToDeg = deg_per_rad;

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}
}  // namespace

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
  const Row z = kRadToDeg * unit(kAngle), r = kRadToDeg * unit(kRate);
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
      v = -g * (K[0] * a_new / kRadToDeg + K[1] * rate_out / kRadToDeg + K[2] * unit(kWheelSpeed) +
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
  findings.push_back(format("open-loop unstable pole %.2f 1/s: a tilt error grows e-fold every %.0f ms",
                            a.open_loop_unstable_pole, 1e3 * a.open_loop_time_constant));
  findings.push_back(format("loop period %.1f ms with %.0f sample(s) of computation delay: effective delay %.0f ms",
                            1e3 * a.loop_period, spec.delay_samples, 1e3 * a.effective_delay));
  if (a.stable) {
    findings.push_back(format("linear closed loop stable: spectral radius %.4f; gain margin x%.3g up, x%.3g down",
                              a.spectral_radius, a.gain_margin_up.value_or(0.0), a.gain_margin_down.value_or(0.0)));
  } else {
    findings.push_back(
        format("linear closed loop UNSTABLE at the nominal gains: spectral radius %.4f, errors "
               "double every %.0f ms",
               a.spectral_radius, 1e3 * a.error_doubling_time));
    if (a.stable_gain_intervals.empty()) {
      findings.push_back(
          "no scaling of the gains in [0.001, 1000] stabilises the linear loop" +
          std::string(spec.kind == ControllerKind::thesis
                          ? ": a proportional-only law gives no damping of the body rate, and the filter lag and "
                            "delay only add phase lag"
                          : ""));
    } else {
      for (const Interval& i : a.stable_gain_intervals) {
        findings.push_back(
            format("the linear loop would be stable with the gains scaled by %.3g .. %.3g", i.lo, i.hi));
      }
    }
  }
  findings.push_back(
      format("Kalman filter (steady state) accelerometer bandwidth %.2f Hz at this rate", a.filter_bandwidth_hz));
  if (a.saturation_angle_deg > 0) {
    findings.push_back(
        format("the command reaches the %.0f V clamp at %.1f deg of tilt", spec.clamp_voltage, a.saturation_angle_deg));
  }
  if (a.shutdown_voltage > 0) {
    std::string s = format("a stalled motor draws the %.1f A shutdown current at %.2f V", p.driver.shutdown_current,
                           a.shutdown_voltage);
    if (spec.kind != ControllerKind::lqr && spec.kp > 0) {
      s += format(", which a proportional command of %.2f V/deg asks for at %.2f deg of tilt", spec.kp,
                  a.shutdown_voltage / spec.kp);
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
