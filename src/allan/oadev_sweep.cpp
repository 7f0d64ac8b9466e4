#include "imutk/allan/oadev_sweep.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "second_difference.hpp"
#include "trend_term.hpp"

namespace imutk::allan {
namespace {

using Index = std::ptrdiff_t;

// Adds to acc the Lag1Sums terms of z_k = x[(k+1)m] - x[km] for k = k_lo .. k_lo+count-1, every one of which has
// a successor z_{k+1} in the series (acc: u^0..u^4, z u^0..u^2, z^2, z_k z_{k+1}). The index runs as an int so that
// its conversion to double vectorises; the unit step has its own loop so that it uses plain vector loads.
IMUTK_WIDE_KERNEL void add_lag1_terms(const double* x, std::size_t m, std::size_t k_lo, int count, double h,
                                      double acc[10]) {
  double u0 = 0, u1 = 0, u2 = 0, u3 = 0, u4 = 0, z0 = 0, z1 = 0, z2 = 0, zz = 0, zl = 0;
  const double start = static_cast<double>(k_lo) * h - 1.0;
  const double* p = x + k_lo * m;
  if (m == 1) {
#pragma omp simd reduction(+ : u0, u1, u2, u3, u4, z0, z1, z2, zz, zl)
    for (int j = 0; j < count; ++j) {
      const double z = p[j + 1] - p[j];
      TrendTerm{u0, u1, u2, u3, u4, z0, z1, z2}.add(start + static_cast<double>(j) * h, z);
      zz += z * z;
      zl += z * (p[j + 2] - p[j + 1]);
    }
  } else {
#pragma omp simd reduction(+ : u0, u1, u2, u3, u4, z0, z1, z2, zz, zl)
    for (int j = 0; j < count; ++j) {
      const std::size_t i = static_cast<std::size_t>(j) * m;
      const double z = p[i + m] - p[i];
      TrendTerm{u0, u1, u2, u3, u4, z0, z1, z2}.add(start + static_cast<double>(j) * h, z);
      zz += z * z;
      zl += z * (p[i + 2 * m] - p[i + m]);
    }
  }
  const double local[10] = {u0, u1, u2, u3, u4, z0, z1, z2, zz, zl};
  for (int i = 0; i < 10; ++i) acc[i] += local[i];
}

}  // namespace

// Kept whole: one sweep, blocks outside and factors inside, is the point of the function.
OadevSweep oadev_sweep(std::span<const double> x, std::span<const long> factors, double tau0, bool with_lag1,
                       long min_intervals) {
  // Every factor per cache-sized block, ascending: the block at offset 0 stays in cache for all factors, and on
  // octave grids the block at x + 2m is the one the next factor reads at x + m', so each part of the array comes
  // from memory about once per offset instead of three times per tau. The lag-1 series at m reads x[km] over the
  // same block, so its sums cost no memory traffic of their own.
  constexpr Index block = 8192;
  const Index size = static_cast<Index>(x.size());
  const std::size_t count = factors.size();
  std::vector<double> sums(count, 0.0);
  OadevSweep out;
  std::vector<std::size_t> intervals(count, 0);  // n of the lag-1 series where gathered, else 0
  std::vector<double> acc(with_lag1 ? 10 * count : 0, 0.0);
  if (with_lag1) {
    out.lag1.resize(count);
    for (std::size_t j = 0; j < count; ++j) {
      const Index m = factors[j];
      if (m < 1 || m >= block || size < 2) continue;
      const Index n = (size - 1) / m;
      if (n >= std::max<Index>(min_intervals, 3)) intervals[j] = static_cast<std::size_t>(n);
    }
  }
  for (Index begin = 0; begin < size; begin += block) {
    // Four factors at a time while the largest of them has the whole block (factors ascend), the rest one by one.
    std::size_t j = 0;
    for (; j + 4 <= count && factors[j] >= 1 && begin + block <= size - 2 * factors[j + 3]; j += 4) {
      double four[4];
      second_difference_energies(x.data() + begin, &factors[j], block, four);
      for (std::size_t k = 0; k < 4; ++k) sums[j + k] += four[k];
    }
    for (; j < count; ++j) {
      const Index m = factors[j];
      const Index end = std::min(begin + block, size - 2 * m);
      if (m >= 1 && end > begin) sums[j] += second_difference_energy(x.data() + begin, m, end - begin);
    }
    for (j = 0; j < count; ++j) {
      if (intervals[j] == 0) continue;
      // The k with k m in this block, up to the last but one of the series (its successor is read too).
      const auto step = static_cast<std::size_t>(factors[j]);
      const std::size_t k_lo = (static_cast<std::size_t>(begin) + step - 1) / step;
      const std::size_t k_hi = std::min((static_cast<std::size_t>(begin + block) + step - 1) / step, intervals[j] - 1);
      if (k_hi > k_lo)
        add_lag1_terms(x.data(), step, k_lo, static_cast<int>(k_hi - k_lo), 2.0 / static_cast<double>(intervals[j] - 1),
                       &acc[10 * j]);
    }
  }
  out.variances.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    const Index n = size - 2 * factors[j];
    if (factors[j] < 1 || n < 1) continue;
    const double tau = static_cast<double>(factors[j]) * tau0;
    out.variances[j] = {sums[j] / (2.0 * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
  }
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t n = intervals[j];
    if (n == 0) continue;
    const auto m = static_cast<std::size_t>(factors[j]);
    const double* a = &acc[10 * j];
    Lag1Sums& s = out.lag1[j];
    s.n = n;
    s.first = x[m] - x[0];
    s.last = x[n * m] - x[(n - 1) * m];
    // The last term of the series, which has no successor; u_{n-1} = 1.
    const double u = static_cast<double>(n - 1) * (2.0 / static_cast<double>(n - 1)) - 1.0;
    const double z = s.last;
    const double terms[10] = {1.0, u, u * u, u * u * u, u * u * u * u, z, u * z, u * u * z, z * z, 0.0};
    for (int q = 0; q < 5; ++q) s.u[q] = a[q] + terms[q];
    for (int q = 0; q < 3; ++q) s.z[q] = a[5 + q] + terms[5 + q];
    s.squares = a[8] + terms[8];
    s.lag1 = a[9];
  }
  return out;
}

}  // namespace imutk::allan
