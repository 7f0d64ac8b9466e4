#pragma once
// The controller of a balance prediction as a user chooses it, with the one set of defaults that balance-sim and
// placement-compare --simulate share: a full-state LQR at the IMU's 1 kHz with the firmware's one sample of
// computation delay. The LQR is the default because a placement study asks how much the sensor noise costs the
// best loop the plant allows, not one hand-tuned gain; the thesis' own 50 Hz proportional loop stays one option away
// (--controller thesis --rate 50). The run count and length defaults are MonteCarloOptions' (200 runs of 10 s).
// What was used is stated in BalancePrediction (controller, options) and its JSON.
#include <optional>

#include "imutk/kalman/angle_filter.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/plant.hpp"

namespace imutk::sim {

struct ControllerChoice {
  ControllerKind kind = ControllerKind::lqr;
  double rate_hz = 1000.0;
  int delay_samples = 1;
  std::optional<double> kp, ki, kd;  // overrides: kp for thesis and pid, ki and kd for pid
};

// The controller for the plant: the thesis' gains, tune_pid's (for `filter`), or an LQR design.
[[nodiscard]] ControllerSpec make_controller(const ControllerChoice& choice, const Plant& plant,
                                             const kalman::FilterConstants<double>& filter = {});

}  // namespace imutk::sim
