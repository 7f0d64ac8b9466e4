#pragma once
// Kalibr-style IMU noise file (imu.yaml), as read by Kalibr and most visual-inertial estimators:
//   rostopic, update_rate [Hz], accelerometer_noise_density [m/s^2/sqrt(Hz)], accelerometer_random_walk
//   [m/s^3/sqrt(Hz)], gyroscope_noise_density [rad/s/sqrt(Hz)], gyroscope_random_walk [rad/s^2/sqrt(Hz)];
// and the VINS-Mono / imu_utils keys acc_n, acc_w, gyr_n, gyr_w (the same four densities).
// One value per sensor: the largest over its axes (the conservative choice for a filter). These are the fitted
// continuous-time densities N and K as measured; Kalibr's documentation suggests inflating them for real use,
// which is left to the user. The file is always complete: a density whose term the fit dropped is its one-sided
// 95 % upper bound from the curve (upper_bound.hpp), said in a comment; a log without gyro or accelerometer channels,
// or a channel whose units are neither, is refused (InputError) rather than written incomplete.
#include <filesystem>
#include <string>
#include <vector>

#include "imutk/noise/analysis.hpp"

namespace imutk::noise {

struct KalibrDensities {
  double accelerometer_noise_density = 0.0, accelerometer_random_walk = 0.0;
  double gyroscope_noise_density = 0.0, gyroscope_random_walk = 0.0;
  std::vector<std::string> notes;  // which values are upper bounds, and from which channel
};

struct KalibrOptions {
  std::string rostopic = "/imu0";
  double update_rate_hz = 0.0;  // the log's sample rate; written as the nominal rate (nominal_rate)
};

// Throws InputError naming the channel and its units when they are neither a gyro's nor an accelerometer's, and
// when the channels lack a gyro or an accelerometer, or a density cannot be found or bounded.
[[nodiscard]] KalibrDensities kalibr_densities(const std::vector<ChannelNoise>& channels);

// The rate a log was recorded at, as its configuration says: 99.999999997817 -> 100 (within 1e-6 relative of an
// integer or of a tenth), else the measured rate.
[[nodiscard]] double nominal_rate(double measured_hz);

// The imu.yaml text (through yaml-cpp). Throws UsageError for a non-positive update rate.
[[nodiscard]] std::string kalibr_yaml(const KalibrDensities& densities, const KalibrOptions& options);
// The VINS-Mono style text: %YAML:1.0, acc_n, acc_w, gyr_n, gyr_w (OpenCV FileStorage reads it).
[[nodiscard]] std::string vins_yaml(const KalibrDensities& densities);

// Write the texts above atomically; throw IoError when they cannot.
void write_kalibr_yaml(const std::filesystem::path& path, const KalibrDensities& densities,
                       const KalibrOptions& options);
void write_vins_yaml(const std::filesystem::path& path, const KalibrDensities& densities);

}  // namespace imutk::noise
