#pragma once
// Sample quantiles, shared by the placement statistics' bootstrap and the GMWM's parametric bootstrap.
#include <cmath>
#include <cstddef>
#include <vector>

namespace imutk {

// Type-7 quantile (linear between order statistics, R's default) of sorted, non-empty values; q in [0, 1].
inline double quantile_sorted(const std::vector<double>& sorted, double q) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = lo + 1 < sorted.size() ? lo + 1 : sorted.size() - 1;
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace imutk
