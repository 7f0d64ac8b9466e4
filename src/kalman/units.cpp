#include "imutk/kalman/units.hpp"

#include <numbers>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"

namespace imutk::kalman {

double gyro_to_dps(const std::string& units, const SensorScales& scales) {
  if (units == "deg/s" || units == "dps" || units == "°/s") return 1.0;
  if (units == "rad/s") return deg_per_rad;
  if (units == "deg/h") return 1.0 / 3600.0;
  if (units == "counts" || units == "LSB" || units == "lsb") return 1.0 / scales.gyro_counts_per_dps;
  throw InputError("gyro channel units '" + units + "' are not a rate (expected deg/s, rad/s, deg/h or counts)");
}

double accel_to_g(const std::string& units, const SensorScales& scales) {
  if (units == "g") return 1.0;
  if (units == "mg") return 1e-3;
  if (units == "m/s^2" || units == "m/s2" || units == "m/s²") return 1.0 / scales.gravity_m_s2;
  if (units == "counts" || units == "LSB" || units == "lsb") return 1.0 / scales.accel_counts_per_g;
  throw InputError("accelerometer channel units '" + units +
                   "' are not an acceleration (expected g, mg, m/s^2 or counts)");
}

}  // namespace imutk::kalman
