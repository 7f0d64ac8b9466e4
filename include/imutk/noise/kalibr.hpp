#pragma once
// Kalibr-style IMU noise file (imu.yaml), as read by Kalibr and most visual-inertial estimators:
//   rostopic, update_rate [Hz], accelerometer_noise_density [m/s^2/sqrt(Hz)], accelerometer_random_walk
//   [m/s^3/sqrt(Hz)], gyroscope_noise_density [rad/s/sqrt(Hz)], gyroscope_random_walk [rad/s^2/sqrt(Hz)];
// and the VINS-Mono / imu_utils keys acc_n, acc_w, gyr_n, gyr_w (the same four densities).
// One value per sensor: the largest over its axes (the conservative choice for a filter). These are the fitted
// continuous-time densities N and K as measured (the terms whose entries carry a Kalibr key, term_entries.hpp);
// Kalibr's documentation suggests inflating them for real use, which is left to the user. The file is always
// complete: a density whose term the fit dropped is its one-sided 95 % upper bound from the curve
// (upper_bound.hpp). Every value carries, in a comment beside it, where it came from (the fit or the bound), the
// axis, and that axis's fit quality (issue 19). A value from a sensor with a poor fit on any axis is refused
// (InputError) unless the caller accepts poor fits, and then the comment says so. A log without gyro or
// accelerometer channels, or a channel whose units are neither, is refused rather than written incomplete.
// Channel names reach the files only inside comments, with every character a YAML reader takes as a line break or
// refuses replaced (file_comment_text).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/noise/analysis.hpp"

namespace imutk::noise {

enum class DensitySource { fit, bound };

struct Density {
  std::string key;       // Kalibr's: "gyroscope_noise_density"
  std::string vins_key;  // VINS-Mono's: "gyr_n"
  std::string units;     // "rad/s/sqrt(Hz)"
  double value = 0.0;
  std::string channel;   // the axis it is the largest of
  DensitySource source = DensitySource::fit;
  bool poor_fit = false;  // the sensor has an axis with a poor fit (written only when accepted)
  std::string evidence;   // the comment beside the value (source, axis, fit quality)
};

struct KalibrDensities {
  std::vector<Density> values;     // accelerometer then gyroscope, each in the table's term order
  std::vector<std::string> notes;  // which values are upper bounds, and from which channel
  [[nodiscard]] const Density& at(std::string_view key) const;  // throws UsageError for an unknown key
};

struct KalibrOptions {
  std::string rostopic = "/imu0";
  double update_rate_hz = 0.0;  // the log's sample rate; written as the nominal rate (nominal_rate)
};

// Throws InputError naming the channel and its units when they are neither a gyro's nor an accelerometer's, when
// the channels lack a gyro or an accelerometer, when a density cannot be found or bounded, and (unless
// accept_poor_fit) when a sensor's densities would come from axes one of which has a poor fit.
[[nodiscard]] KalibrDensities kalibr_densities(const std::vector<ChannelNoise>& channels, bool accept_poor_fit = false);

// The rate a log was recorded at, as its configuration says: 99.999999997817 -> 100 (within 1e-6 relative of an
// integer or of a tenth), else the measured rate.
[[nodiscard]] double nominal_rate(double measured_hz);

// A ROS graph resource name ("/imu0", "~imu", "cam0/imu"): letters, digits, '_', '/', '~'. Throws UsageError for
// anything else, which Kalibr would not resolve and which could carry a line break into the file.
void check_rostopic(const std::string& topic);

// User text for a comment of a generated file: every character a YAML or C reader treats as a line break or
// refuses (C0 and C1 controls, DEL, NUL, U+2028, U+2029, U+FEFF, invalid UTF-8) replaced with '_'.
[[nodiscard]] std::string file_comment_text(std::string_view text);

// The imu.yaml text (through yaml-cpp). Throws UsageError for a non-positive update rate or an invalid rostopic.
[[nodiscard]] std::string kalibr_yaml(const KalibrDensities& densities, const KalibrOptions& options);
// The VINS-Mono style text: %YAML:1.0, acc_n, acc_w, gyr_n, gyr_w (OpenCV FileStorage reads it).
[[nodiscard]] std::string vins_yaml(const KalibrDensities& densities);

// Write the texts above atomically; throw IoError when they cannot.
void write_kalibr_yaml(const std::filesystem::path& path, const KalibrDensities& densities,
                       const KalibrOptions& options);
void write_vins_yaml(const std::filesystem::path& path, const KalibrDensities& densities);

}  // namespace imutk::noise
