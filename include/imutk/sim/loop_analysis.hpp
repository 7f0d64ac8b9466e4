#pragma once
// Why a loop balances or not, from the linear model: the plant linearised at upright and discretised at the loop
// rate (zero-order hold), the Kalman filter at its steady-state gain, the controller and its computation delay,
// all composed into one discrete closed-loop matrix. Its spectral radius says whether small errors die out; scaling
// every controller gain by a factor g and finding where the radius crosses 1 gives the gain margins.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "imutk/core/vocabulary.hpp"
#include "imutk/kalman/angle_filter.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/plant.hpp"

namespace imutk::sim {

struct LoopAnalysis {
  double open_loop_unstable_pole = 0.0;   // 1/s, largest real part of the continuous plant's poles
  double open_loop_time_constant = 0.0;   // s, 1 / that pole
  double loop_period = 0.0;               // s
  double effective_delay = 0.0;           // s: computation delay + half a period of zero-order hold
  double filter_bandwidth_hz = 0.0;       // of the Kalman filter's accelerometer path at steady state
  double spectral_radius = 0.0;           // of the closed loop at the nominal gains
  bool stable = false;
  double error_doubling_time = 0.0;       // s, when unstable: T ln 2 / ln(radius); 0 when stable
  // Factors on the controller's gains for which the linear loop is stable, searched over 1e-3 .. 1e3.
  std::vector<Interval> stable_gain_intervals;
  std::optional<double> gain_margin_up, gain_margin_down;  // factors from the interval holding 1, if any
  double saturation_angle_deg = 0.0;      // tilt at which a proportional command reaches the clamp (0 for LQR)
  double shutdown_voltage = 0.0;          // V at which a stalled motor draws the driver's shutdown current
  std::vector<std::string> findings;      // plain-language reasons
};

// The discrete closed-loop matrix at gains scaled by `gain_factor` (state: plant, filter angle and bias,
// PID integral, pending commands).
Eigen::MatrixXd closed_loop_matrix(const Plant& plant, const ControllerSpec& controller,
                                   const kalman::FilterConstants<double>& filter, double gain_factor = 1.0);

LoopAnalysis analyse_loop(const Plant& plant, const ControllerSpec& controller,
                          const kalman::FilterConstants<double>& filter);

nlohmann::json to_json(const LoopAnalysis& analysis);

// A PD law on the angle (ki = 0) whose kp [V/deg] and kd [V/(deg/s)] minimise the linear closed loop's spectral
// radius over a logarithmic grid (kp 0.3 .. min(100, stall shutdown voltage per degree), kd 0.003 .. 3), with the given filter in the loop. Without
// wheel-speed feedback that radius stays at or just above 1 (the wheel speed drifts while the body is held up),
// so the result balances for seconds, not indefinitely; analyse_loop reports the radius.
ControllerSpec tune_pid(const Plant& plant, double rate_hz, const kalman::FilterConstants<double>& filter,
                        int delay_samples = 1);

}  // namespace imutk::sim
