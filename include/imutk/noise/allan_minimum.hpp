#pragma once
// The minimum of an Allan deviation curve: what datasheets print as "in-run bias stability". It is not the IEEE 952
// coefficient B (for pure flicker FM the curve's floor is 0.664 B, so B = minimum / 0.664); both are reported,
// labelled apart.
//
// Rule for points with enough averages: only taus holding at least `min_averages` non-overlapping averages
// (total samples / m >= 10 by default) take part, so a minimum is never read off the last, noisiest points, where
// the curve often dips by chance. lo/hi are that point's confidence bounds.
#include <optional>
#include <string>

#include "imutk/allan/deviation.hpp"

namespace imutk::noise {

struct AllanMinimum {
  double value = 0.0, tau = 0.0, lo = 0.0, hi = 0.0;
  double averages = 0.0;  // non-overlapping averages at that tau
  std::string units;
  std::string rule;       // which points were eligible, in words
};

inline constexpr double flicker_floor_factor = 0.664;  // sqrt(2 ln 2 / pi): ADEV floor of flicker FM over B

// The smallest deviation among points with at least min_averages non-overlapping averages; nullopt when none.
[[nodiscard]] std::optional<AllanMinimum> allan_minimum(const allan::AllanCurve& curve, double min_averages = 10.0);

}  // namespace imutk::noise
