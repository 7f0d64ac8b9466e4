#include "imutk/sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"

namespace imutk::sim {
ControllerSpec thesis_controller() { return ControllerSpec{}; }

ControllerSpec lqr_controller(const Plant& plant, double rate_hz, const LqrWeights& w, int delay_samples) {
  if (!(rate_hz > 0.0)) throw UsageError("controller rate must be positive");
  const Linearization lin = plant.linearize();
  const DiscreteModel model = with_input_delay(discretize(lin.A, lin.B, 1.0 / rate_hz), delay_samples);
  const Eigen::Index n = model.A.rows();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
  Q(0, 0) = 1.0 / std::pow(w.angle_deg * rad_per_deg, 2);
  Q(1, 1) = 1.0 / std::pow(w.rate_dps * rad_per_deg, 2);
  Q(2, 2) = 1.0 / std::pow(w.wheel_speed_rad_s, 2);
  Q(3, 3) = 1.0 / std::pow(w.current_a, 2);
  Eigen::MatrixXd R(1, 1);
  R(0, 0) = 1.0 / std::pow(w.voltage_v, 2);
  const LqrDesign design = design_lqr(model, Q, R);
  ControllerSpec spec;
  spec.kind = ControllerKind::lqr;
  spec.rate_hz = rate_hz;
  spec.delay_samples = delay_samples;
  spec.kp = spec.ki = spec.kd = 0.0;
  spec.weights = w;
  spec.lqr_gain = design.gain;
  spec.lqr_spectral_radius = design.closed_loop_spectral_radius;
  return spec;
}

std::string to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::thesis: return "thesis";
    case ControllerKind::pid: return "pid";
    case ControllerKind::lqr: return "lqr";
  }
  return "unknown";
}

ControllerKind controller_kind(const std::string& name) {
  if (name == "thesis") return ControllerKind::thesis;
  if (name == "pid") return ControllerKind::pid;
  if (name == "lqr") return ControllerKind::lqr;
  throw UsageError("unknown controller '" + name + "' (expected thesis, pid or lqr)");
}

nlohmann::json to_json(const ControllerSpec& s) {
  nlohmann::json j{{"kind", to_string(s.kind)},
                   {"rate_hz", s.rate_hz},
                   {"clamp_voltage_v", s.clamp_voltage},
                   {"delay_samples", s.delay_samples}};
  if (s.kind == ControllerKind::lqr) {
    j["gain"] = std::vector<double>(s.lqr_gain.data(), s.lqr_gain.data() + s.lqr_gain.size());
    j["gain_state"] = "[angle rad, rate rad/s, wheel speed rad/s, current A, pending commands V (oldest first)]";
    j["weights"] = {{"angle_deg", s.weights.angle_deg},       {"rate_dps", s.weights.rate_dps},
                    {"wheel_speed_rad_s", s.weights.wheel_speed_rad_s}, {"current_a", s.weights.current_a},
                    {"voltage_v", s.weights.voltage_v}};
    j["design_spectral_radius"] = s.lqr_spectral_radius;
  } else {
    j["kp_v_per_deg"] = s.kp;
    j["ki_v_per_deg_s"] = s.ki;
    j["kd_v_s_per_deg"] = s.kd;
  }
  return j;
}

Controller::Controller(ControllerSpec spec) : spec_(std::move(spec)) {
  if (!(spec_.rate_hz > 0.0)) throw UsageError("controller rate must be positive");
  if (spec_.delay_samples < 0) throw UsageError("controller delay must be >= 0 samples");
  if (spec_.kind == ControllerKind::lqr && spec_.lqr_gain.size() != 4 + spec_.delay_samples) {
    throw UsageError("LQR gain does not match the state and delay");
  }
  pending_.assign(static_cast<std::size_t>(spec_.delay_samples), 0.0);
}

double Controller::step(const ControllerInput& in) {
  const double dt = 1.0 / spec_.rate_hz;
  double command = 0.0;
  switch (spec_.kind) {
    case ControllerKind::thesis:
      command = spec_.kp * in.angle_deg;
      break;
    case ControllerKind::pid: {
      const double unclamped = spec_.kp * in.angle_deg + spec_.ki * (integral_ + dt * in.angle_deg) +
                               spec_.kd * in.rate_dps;
      // Conditional integration: the integral does not wind up while the output is clamped.
      if (std::abs(unclamped) < spec_.clamp_voltage) integral_ += dt * in.angle_deg;
      command = spec_.kp * in.angle_deg + spec_.ki * integral_ + spec_.kd * in.rate_dps;
      break;
    }
    case ControllerKind::lqr: {
      const Eigen::RowVectorXd& K = spec_.lqr_gain;
      command = -(K[0] * in.angle_deg * rad_per_deg + K[1] * in.rate_dps * rad_per_deg + K[2] * in.wheel_speed +
                  K[3] * in.current);
      for (std::size_t k = 0; k < pending_.size(); ++k) command -= K[4 + static_cast<Eigen::Index>(k)] * pending_[k];
      break;
    }
  }
  command = std::clamp(command, -spec_.clamp_voltage, spec_.clamp_voltage);
  last_command_ = command;
  if (pending_.empty()) return command;
  const double apply = pending_.front();
  pending_.erase(pending_.begin());
  pending_.push_back(command);
  return apply;
}

}  // namespace imutk::sim
