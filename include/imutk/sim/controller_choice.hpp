#pragma once
// The controller of a balance prediction as a user chooses it, with the one set of defaults that balance-sim and
// placement-compare --simulate share: the thesis' own proportional loop at 50 Hz with the firmware's one sample of
// computation delay (the robot as built), so that a prediction answers "how does this placement do on the robot as
// it is"; the LQR and tuned PID designs are one option away (--controller lqr --rate 1000). The run count and
// length defaults are MonteCarloOptions' (200 runs of 10 s). What was used is stated in BalancePrediction
// (controller, options), its JSON and placement-compare's report text.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "imutk/kalman/angle_filter.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/plant.hpp"

namespace imutk::sim {

struct ControllerChoice {
  ControllerKind kind = ControllerKind::thesis;
  double rate_hz = 50.0;
  int delay_samples = 1;
  std::optional<double> kp, ki, kd;  // overrides: kp for thesis and pid, ki and kd for pid
};

// The controllers a user can choose, in the order the commands list them; their names are to_string(kind).
inline constexpr std::array<ControllerKind, 3> controller_kinds{ControllerKind::thesis, ControllerKind::pid,
                                                                ControllerKind::lqr};
[[nodiscard]] std::vector<std::string> controller_names();           // {"thesis", "pid", "lqr"}
[[nodiscard]] std::string controller_names_text();                   // "thesis | pid | lqr"

// The controller for the plant: the thesis' gains, tune_pid's (for `filter`), or an LQR design.
[[nodiscard]] ControllerSpec make_controller(const ControllerChoice& choice, const Plant& plant,
                                             const kalman::FilterConstants<double>& filter = {});

}  // namespace imutk::sim
