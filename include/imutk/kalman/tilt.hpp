#pragma once
// The firmware's tilt from two accelerometer axes, theta = atan2(a_first, a_second) in degrees, and the variance
// of that angle for given per-sample axis noise (first-order propagation, Taylor & Kuyatt, NIST TN 1297):
// with |a| = 1 g, d(theta)/d(a_first) = cos(theta), d(theta)/d(a_second) = -sin(theta) [rad per g], so
//   var(theta) = (cos^2(theta) s_first^2 + sin^2(theta) s_second^2) (180/pi)^2   [deg^2 for s in g].
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace imutk::kalman {

[[nodiscard]] double accel_tilt_deg(double a_first, double a_second);

// Per-sample tilt series for two axis series of equal length (any common unit), unwrapped: consecutive samples never
// differ by more than 180 deg, so a tilt through +-180 deg stays continuous (the gyro integral it is fused with is).
[[nodiscard]] std::vector<double> accel_tilt_deg(const std::vector<double>& first, const std::vector<double>& second);

// The tilt of a static log from its channels' means (a noise fit file's input.channels and channel_means):
// atan2(mean first, mean second) [deg]; nullopt when either channel or its mean is missing.
[[nodiscard]] std::optional<double> mean_tilt_deg(const std::vector<std::string>& channels,
                                                  const std::vector<double>& means, const std::string& first,
                                                  const std::string& second);

[[nodiscard]] double tilt_variance_deg2(double std_first_g, double std_second_g, double tilt_deg);

}  // namespace imutk::kalman
