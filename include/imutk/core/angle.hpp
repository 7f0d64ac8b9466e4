#pragma once
// The one degree/radian conversion: the library computes in radians (plant, controller) and reports in degrees (as
// the firmware and the thesis do).
#include <numbers>

namespace imutk {

inline constexpr double deg_per_rad = 180.0 / std::numbers::pi;
inline constexpr double rad_per_deg = std::numbers::pi / 180.0;

// x * pi / 180, multiplied in that order. It can differ from x * rad_per_deg in the last bit, and the Monte Carlo's
// initial tilts (hence every simulated run of a seed) and the tuning's tilt depend on that bit: they use this.
[[nodiscard]] constexpr double deg_to_rad(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace imutk
