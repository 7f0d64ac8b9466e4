#pragma once
// Datasheet and Kalibr units for the model's terms. The kind of channel follows from its unit string:
// gyro "deg/s" (also "°/s", "dps"), "rad/s" (also "rad s^-1" as in EuRoC/Kalibr CSV headers); accelerometer "m/s^2"
// (also "m/s2", "m s^-2"), "g". Anything else is `unknown` and gets no conversions (native units only).
#include <string>
#include <string_view>
#include <vector>

#include "imutk/noise/model.hpp"

namespace imutk::noise {

enum class ChannelKind { gyro_deg, gyro_rad, accel_ms2, accel_g, unknown };

[[nodiscard]] ChannelKind detect_kind(std::string_view units);
[[nodiscard]] bool is_gyro(ChannelKind kind);
[[nodiscard]] bool is_accelerometer(ChannelKind kind);
[[nodiscard]] std::string_view to_string(ChannelKind kind);  // "gyro", "accelerometer", "unknown"

// Standard gravity used for g and micro-g (ug) conversions [m/s^2].
inline constexpr double standard_gravity = 9.80665;

// A native estimate (value, sigma in the units of model.hpp for a channel of this kind) expressed in the
// datasheet units of that term (its entry's gyro_units / accel_units, term_entries.hpp), in a fixed order:
//  gyro  Q: deg, rad | N: deg/sqrt(h), deg/s/sqrt(Hz), rad/s/sqrt(Hz) | B: deg/h, deg/s, rad/s |
//        K: deg/h/sqrt(h), deg/s^2/sqrt(Hz), rad/s^2/sqrt(Hz) | R: deg/h^2, deg/s^2, rad/s^2 | GM sigma: as B
//  accel Q: m/s | N (VRW): m/s/sqrt(h), m/s^2/sqrt(Hz), ug/sqrt(Hz) | B: ug, m/s^2, mg |
//        K: m/s/h/sqrt(h), m/s^3/sqrt(Hz), ug/sqrt(s) | R: m/s^3, ug/s | GM sigma: as B
// Empty for an unknown kind and for a term without datasheet units (LP).
[[nodiscard]] std::vector<Estimate> convert(Term term, const Estimate& native, ChannelKind kind);

// Kalibr's continuous-time density of a term with a Kalibr key (its entry's kalibr_key) from its native value:
// noise density = N in rad/s/sqrt(Hz) (gyro) or m/s^2/sqrt(Hz) (accelerometer); random walk = K in
// rad/s^2/sqrt(Hz) or m/s^3/sqrt(Hz): the native value in rad/s (gyro) or m/s^2 (accelerometer) per second's power.
// Throws UsageError for an unknown kind.
[[nodiscard]] double kalibr_density(double native, ChannelKind kind);

}  // namespace imutk::noise
