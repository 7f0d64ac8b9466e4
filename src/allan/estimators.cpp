#include "imutk/allan/estimators.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "imutk/allan/oadev_sweep.hpp"
#include "second_difference.hpp"

namespace imutk::allan {

// The unit-step case is the hot loop of OADEV: written as a plain reduction so that the compiler vectorises it
// (the module is built with -fopenmp-simd, which allows reordering this sum and nothing else).
IMUTK_WIDE_KERNEL double second_difference_energy(const double* x, std::ptrdiff_t s, std::ptrdiff_t count) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double d = x[i + 2 * s] - 2.0 * x[i + s] + x[i];
    sum += d * d;
  }
  return sum;
}

// Four sums of the loop above in one loop: each sum gets the same terms in the same lanes, so the same bits, and the
// four chains of additions are independent, where the one-factor loop waits on its adder (measured in cache: 0.10-0.16
// against 0.25 ns per term and factor).
IMUTK_WIDE_KERNEL void second_difference_energies(const double* x, const long s[4], std::ptrdiff_t count,
                                                  double out[4]) {
  const std::ptrdiff_t s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
#pragma omp simd reduction(+ : a, b, c, d)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double here = x[i];
    const double d0 = x[i + 2 * s0] - 2.0 * x[i + s0] + here;
    const double d1 = x[i + 2 * s1] - 2.0 * x[i + s1] + here;
    const double d2 = x[i + 2 * s2] - 2.0 * x[i + s2] + here;
    const double d3 = x[i + 2 * s3] - 2.0 * x[i + s3] + here;
    a += d0 * d0;
    b += d1 * d1;
    c += d2 * d2;
    d += d3 * d3;
  }
  out[0] = a;
  out[1] = b;
  out[2] = c;
  out[3] = d;
}

namespace {

using Index = std::ptrdiff_t;

IMUTK_WIDE_KERNEL double third_difference_energy(const double* x, Index s, Index count) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (Index i = 0; i < count; ++i) {
    const double d = x[i + 3 * s] - 3.0 * x[i + 2 * s] + 3.0 * x[i + s] - x[i];
    sum += d * d;
  }
  return sum;
}

// Sum over j of (sum_{i=j}^{j+m-1} x[i+2m] - 2x[i+m] + x[i])^2, j = 0 .. count-1. The window sum is carried
// from j to j+1 by adding the entering and dropping the leaving second difference; since the window sum is itself
// a sum of second differences it stays of their size, so rounding does not accumulate with the record length.
// The range of j is cut into four lanes, each starting from its own directly summed window, and the lanes advance
// together so that the four carried sums are independent dependency chains.
double modified_energy(const double* x, Index m, Index count) {
  auto second = [x, m](Index i) { return x[i + 2 * m] - 2.0 * x[i + m] + x[i]; };
  // Carries the window from j = begin (given) over j < end; returns the sum of squared windows over (begin, end).
  auto carry = [&](double& window, Index begin, Index end) {
    double sum = 0.0;
    for (Index j = begin + 1; j < end; ++j) {
      window += second(j + m - 1) - second(j - 1);
      sum += window * window;
    }
    return sum;
  };
  constexpr int lanes = 4;
  const Index length = count / lanes;
  if (length < 2) {
    double window = 0.0;
    for (Index i = 0; i < m; ++i) window += second(i);
    return window * window + carry(window, 0, count);
  }
  double window[lanes];
  double sum[lanes];
  for (int lane = 0; lane < lanes; ++lane) {
    window[lane] = 0.0;
    for (Index i = lane * length; i < lane * length + m; ++i) window[lane] += second(i);
    sum[lane] = window[lane] * window[lane];
  }
  for (Index step = 1; step < length; ++step)
    for (int lane = 0; lane < lanes; ++lane) {
      const Index j = lane * length + step;
      window[lane] += second(j + m - 1) - second(j - 1);
      sum[lane] += window[lane] * window[lane];
    }
  // The last lane goes on over the remainder j = lanes * length .. count - 1.
  const double tail = carry(window[lanes - 1], lanes * length - 1, count);
  return (sum[0] + sum[1]) + (sum[2] + sum[3]) + tail;
}

}  // namespace

long max_averaging_factor(Deviation deviation, std::size_t phase_samples) noexcept {
  const long n = static_cast<long>(phase_samples);
  if (n < 3) return 0;
  switch (deviation) {
    case Deviation::adev:
    case Deviation::oadev:
    case Deviation::totdev:
      return (n - 1) / 2;
    case Deviation::mdev:
    case Deviation::tdev:
      return n / 3;
    case Deviation::hdev:
    case Deviation::ohdev:
      return (n - 1) / 3;
  }
  return 0;
}

// SP 1065 eq. (7) on phase decimated by m: sigma^2 = sum (x_{i+2} - 2x_{i+1} + x_i)^2 / (2 tau^2 n).
VarianceAtTau adev_kernel(std::span<const double> x, long m, double tau0) {
  const Index points = (static_cast<Index>(x.size()) - 1) / m + 1;
  const Index n = points - 2;
  double sum = 0.0;
  for (Index k = 0; k < n; ++k) {
    const double d = x[(k + 2) * m] - 2.0 * x[(k + 1) * m] + x[k * m];
    sum += d * d;
  }
  const double tau = static_cast<double>(m) * tau0;
  return {sum / (2.0 * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
}

// SP 1065 eq. (11): sigma^2 = sum_{i=0}^{N-2m-1} (x_{i+2m} - 2x_{i+m} + x_i)^2 / (2 tau^2 (N - 2m)).
VarianceAtTau oadev_kernel(std::span<const double> x, long m, double tau0) {
  const Index n = static_cast<Index>(x.size()) - 2 * m;
  const double sum = second_difference_energy(x.data(), m, n);
  const double tau = static_cast<double>(m) * tau0;
  return {sum / (2.0 * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
}

// SP 1065 eq. (14): Mod sigma^2 = sum_j (sum_{i=j}^{j+m-1} x_{i+2m} - 2x_{i+m} + x_i)^2 / (2 m^2 tau^2 (N-3m+1)).
VarianceAtTau mdev_kernel(std::span<const double> x, long m, double tau0) {
  const Index n = static_cast<Index>(x.size()) - 3 * m + 1;
  const double sum = modified_energy(x.data(), m, n);
  const double md = static_cast<double>(m);
  const double tau = md * tau0;
  return {sum / (2.0 * md * md * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
}

// SP 1065 eq. (17): sigma_x^2 = tau^2 / 3 * Mod sigma_y^2.
VarianceAtTau tdev_kernel(std::span<const double> x, long m, double tau0) {
  const VarianceAtTau modified = mdev_kernel(x, m, tau0);
  const double tau = static_cast<double>(m) * tau0;
  return {modified.variance * tau * tau / 3.0, modified.n};
}

// SP 1065 eq. (18) on phase decimated by m: H sigma^2 = sum (x_{i+3} - 3x_{i+2} + 3x_{i+1} - x_i)^2 / (6 tau^2 n).
VarianceAtTau hdev_kernel(std::span<const double> x, long m, double tau0) {
  const Index points = (static_cast<Index>(x.size()) - 1) / m + 1;
  const Index n = points - 3;
  double sum = 0.0;
  for (Index k = 0; k < n; ++k) {
    const double d = x[(k + 3) * m] - 3.0 * x[(k + 2) * m] + 3.0 * x[(k + 1) * m] - x[k * m];
    sum += d * d;
  }
  const double tau = static_cast<double>(m) * tau0;
  return {sum / (6.0 * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
}

// SP 1065 eq. (20): H sigma^2 = sum_{i=0}^{N-3m-1} (x_{i+3m} - 3x_{i+2m} + 3x_{i+m} - x_i)^2 / (6 tau^2 (N-3m)).
VarianceAtTau ohdev_kernel(std::span<const double> x, long m, double tau0) {
  const Index n = static_cast<Index>(x.size()) - 3 * m;
  const double sum = third_difference_energy(x.data(), m, n);
  const double tau = static_cast<double>(m) * tau0;
  return {sum / (6.0 * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
}

// SP 1065 eq. (25): Tot var = sum_{i=2}^{N-1} (x*_{i-m} - 2x*_i + x*_{i+m})^2 / (2 tau^2 (N-2)) (1-based), with the
// phase reflected at both ends: x*_{1-j} = 2x_1 - x_{1+j}, x*_{N+j} = 2x_N - x_{N-j}.
VarianceAtTau totdev_kernel(std::span<const double> x, long m, double tau0) {
  const Index size = static_cast<Index>(x.size());
  const Index last = size - 1;
  auto extended = [&](Index k) {
    if (k < 0) return 2.0 * x[0] - x[-k];
    if (k > last) return 2.0 * x[last] - x[2 * last - k];
    return x[k];
  };
  auto term = [&](Index i) {
    const double d = extended(i - m) - 2.0 * x[i] + extended(i + m);
    return d * d;
  };
  // 0-based i runs over 1 .. N-2; the middle part [m, N-1-m] needs no reflection.
  const Index middle_begin = m;
  const Index middle_end = size - m;  // exclusive
  double sum = 0.0;
  for (Index i = 1; i < middle_begin && i <= size - 2; ++i) sum += term(i);
  if (middle_end > middle_begin) sum += second_difference_energy(x.data() + middle_begin - m, m, middle_end - middle_begin);
  for (Index i = middle_end > middle_begin ? middle_end : middle_begin; i <= size - 2; ++i) sum += term(i);
  const Index n = size - 2;
  const double tau = static_cast<double>(m) * tau0;
  return {sum / (2.0 * tau * tau * static_cast<double>(n)), static_cast<long>(n)};
}

std::vector<VarianceAtTau> oadev_kernel(std::span<const double> x, std::span<const long> factors, double tau0) {
  return oadev_sweep(x, factors, tau0, false).variances;
}

std::vector<VarianceAtTau> estimate(Deviation deviation, std::span<const double> phase, std::span<const long> factors,
                               double tau0) {
  if (deviation == Deviation::oadev && std::is_sorted(factors.begin(), factors.end()))
    return oadev_kernel(phase, factors, tau0);
  std::vector<VarianceAtTau> result(factors.size());
  const long max_m = max_averaging_factor(deviation, phase.size());
  for (std::size_t j = 0; j < factors.size(); ++j)
    if (factors[j] >= 1 && factors[j] <= max_m) result[j] = estimate(deviation, phase, factors[j], tau0);
  return result;
}

VarianceAtTau estimate(Deviation deviation, std::span<const double> phase, long m, double tau0) {
  switch (deviation) {
    case Deviation::adev:
      return adev_kernel(phase, m, tau0);
    case Deviation::oadev:
      return oadev_kernel(phase, m, tau0);
    case Deviation::mdev:
      return mdev_kernel(phase, m, tau0);
    case Deviation::tdev:
      return tdev_kernel(phase, m, tau0);
    case Deviation::hdev:
      return hdev_kernel(phase, m, tau0);
    case Deviation::ohdev:
      return ohdev_kernel(phase, m, tau0);
    case Deviation::totdev:
      return totdev_kernel(phase, m, tau0);
  }
  return {};
}

}  // namespace imutk::allan
