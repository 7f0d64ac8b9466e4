#include "imutk/sim/lever_arm.hpp"

#include <cmath>

namespace imutk::sim {

double accelerometer_tilt(const BodyMotion& m, const LeverArm& r, double g) {
  const double w2 = m.rate * m.rate;
  const double fx = m.acceleration * r.y - w2 * r.x - g * std::sin(m.angle);
  const double fy = -m.acceleration * r.x - w2 * r.y + g * std::cos(m.angle);
  return std::atan2(-fx, fy);
}

double linearised_tilt_error(const BodyMotion& m, const LeverArm& r, double g) {
  return -(m.acceleration * r.y - m.rate * m.rate * r.x) / g;
}

}  // namespace imutk::sim
