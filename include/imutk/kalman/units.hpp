#pragma once
// Scale factors from a channel's native units to the filter's units (deg/s for the gyro, g for the accelerometer),
// through core/unit.hpp's one table of unit names. Raw MPU-6050 counts use the firmware's full-scale settings
// (131 LSB per deg/s, 16384 LSB per g).
#include "imutk/core/unit.hpp"

namespace imutk::kalman {

struct SensorScales {
  double gyro_counts_per_dps = 131.0;    // MPU-6050 at +-250 deg/s
  double accel_counts_per_g = 16384.0;   // MPU-6050 at +-2 g
};

// deg/s per one unit of `units`: any angular rate of the unit table (deg/s, rad/s, deg/h, ...), or counts.
// Throws InputError naming the unit when it is neither.
double gyro_to_dps(const Unit& units, const SensorScales& scales = {});

// g per one unit of `units`: any acceleration of the unit table (g, mg, m/s^2, ...), or counts. Throws InputError
// otherwise.
double accel_to_g(const Unit& units, const SensorScales& scales = {});

}  // namespace imutk::kalman
