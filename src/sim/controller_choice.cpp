#include "imutk/sim/controller_choice.hpp"

#include "imutk/sim/loop_analysis.hpp"

namespace imutk::sim {

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (ControllerKind kind : controller_kinds) names.push_back(to_string(kind));
  return names;
}

std::string controller_names_text() {
  std::string text;
  for (const std::string& name : controller_names()) text += (text.empty() ? "" : " | ") + name;
  return text;
}

ControllerSpec make_controller(const ControllerChoice& choice, const Plant& plant,
                               const kalman::FilterConstants<double>& filter) {
  ControllerSpec controller;
  switch (choice.kind) {
    case ControllerKind::thesis:
      controller = thesis_controller();
      controller.rate_hz = choice.rate_hz;
      controller.delay_samples = choice.delay_samples;
      break;
    case ControllerKind::pid:
      controller = tune_pid(plant, choice.rate_hz, filter, choice.delay_samples);
      if (choice.ki) controller.ki = *choice.ki;
      if (choice.kd) controller.kd = *choice.kd;
      break;
    case ControllerKind::lqr:
      controller = lqr_controller(plant, choice.rate_hz, {}, choice.delay_samples);
      break;
  }
  if (choice.kp && choice.kind != ControllerKind::lqr) controller.kp = *choice.kp;
  return controller;
}

}  // namespace imutk::sim
