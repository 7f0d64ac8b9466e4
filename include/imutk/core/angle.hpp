#pragma once
// The one degree/radian conversion: the library computes in radians (plant, controller) and reports in degrees (as
// the firmware and the thesis do).
#include <numbers>

namespace imutk {

inline constexpr double deg_per_rad = 180.0 / std::numbers::pi;
inline constexpr double rad_per_deg = std::numbers::pi / 180.0;

}  // namespace imutk
