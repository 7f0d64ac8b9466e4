#include "imutk/kalman/units.hpp"

#include "imutk/core/error.hpp"

namespace imutk::kalman {

double gyro_to_dps(const Unit& units, const SensorScales& scales) {
  if (units.quantity() == Quantity::angular_rate) return units.to_deg_per_s();
  if (units.quantity() == Quantity::counts) return 1.0 / scales.gyro_counts_per_dps;
  throw InputError("gyro channel units '" + units.text() + "' are not a rate (expected deg/s, rad/s, deg/h or counts)");
}

double accel_to_g(const Unit& units, const SensorScales& scales) {
  if (units.quantity() == Quantity::acceleration) return units.to_g();
  if (units.quantity() == Quantity::counts) return 1.0 / scales.accel_counts_per_g;
  throw InputError("accelerometer channel units '" + units.text() +
                   "' are not an acceleration (expected g, mg, m/s^2 or counts)");
}

}  // namespace imutk::kalman
