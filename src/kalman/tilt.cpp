#include "imutk/kalman/tilt.hpp"

#include <cmath>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"

namespace imutk::kalman {

double accel_tilt_deg(double a_first, double a_second) { return std::atan2(a_first, a_second) * deg_per_rad; }

std::vector<double> accel_tilt_deg(const std::vector<double>& first, const std::vector<double>& second) {
  if (first.size() != second.size()) throw UsageError("accelerometer axes differ in length");
  std::vector<double> tilt(first.size());
  // Unwrapped: a tilt through 180 deg continues to 181 instead of jumping to -179, as the integrated gyro does.
  double turns = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const double wrapped = accel_tilt_deg(first[i], second[i]);
    if (i > 0) turns += std::round((tilt[i - 1] - (wrapped + turns)) / 360.0) * 360.0;
    tilt[i] = wrapped + turns;
  }
  return tilt;
}

std::optional<double> mean_tilt_deg(const std::vector<std::string>& channels, const std::vector<double>& means,
                                    const std::string& first, const std::string& second) {
  const auto mean = [&](const std::string& name) -> std::optional<double> {
    for (std::size_t i = 0; i < channels.size() && i < means.size(); ++i)
      if (channels[i] == name) return means[i];
    return std::nullopt;
  };
  const auto a = mean(first), b = mean(second);
  if (!a || !b) return std::nullopt;
  return accel_tilt_deg(*a, *b);
}

double tilt_variance_deg2(double std_first_g, double std_second_g, double tilt_deg) {
  const double c = std::cos(tilt_deg / deg_per_rad);
  const double s = std::sin(tilt_deg / deg_per_rad);
  return (c * c * std_first_g * std_first_g + s * s * std_second_g * std_second_g) * deg_per_rad *
         deg_per_rad;
}

}  // namespace imutk::kalman
