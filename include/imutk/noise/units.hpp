#pragma once
// Datasheet and Kalibr units for the model's terms. The kind of channel follows from its Unit (core/unit.hpp, the
// one table of unit names): a gyro's angular rate or an accelerometer's acceleration; anything else (counts, no
// unit) gets no conversions (native units only).
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/unit.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

[[nodiscard]] bool is_gyro(const Unit& units);
[[nodiscard]] bool is_accelerometer(const Unit& units);
[[nodiscard]] std::string_view kind_name(const Unit& units);  // "gyro", "accelerometer", "unknown"

// A native estimate (value, sigma in the units of model.hpp for a channel in `units`) expressed in the
// datasheet units of that term (its entry's gyro_units / accel_units, term_entries.hpp), in a fixed order:
//  gyro  Q: deg, rad | N: deg/sqrt(h), deg/s/sqrt(Hz), rad/s/sqrt(Hz) | B: deg/h, deg/s, rad/s |
//        K: deg/h/sqrt(h), deg/s^2/sqrt(Hz), rad/s^2/sqrt(Hz) | R: deg/h^2, deg/s^2, rad/s^2 | GM sigma: as B
//  accel Q: m/s | N (VRW): m/s/sqrt(h), m/s^2/sqrt(Hz), ug/sqrt(Hz) | B: ug, m/s^2, mg |
//        K: m/s/h/sqrt(h), m/s^3/sqrt(Hz), ug/sqrt(s) | R: m/s^3, ug/s | GM sigma: as B
// Empty for a channel that is neither and for a term without datasheet units (LP).
[[nodiscard]] std::vector<Estimate> convert(Term term, const Estimate& native, const Unit& units);

// Kalibr's continuous-time density of a term with a Kalibr key (its entry's kalibr_key) from its native value:
// noise density = N in rad/s/sqrt(Hz) (gyro) or m/s^2/sqrt(Hz) (accelerometer); random walk = K in
// rad/s^2/sqrt(Hz) or m/s^3/sqrt(Hz): the native value in rad/s (gyro) or m/s^2 (accelerometer) per second's power.
// Throws UsageError for a channel that is neither.
[[nodiscard]] double kalibr_density(double native, const Unit& units);

}  // namespace imutk::noise
