#include "imutk/allan/noise_id.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "imutk/allan/confidence.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/core/error.hpp"
#include "trend_term.hpp"

namespace imutk::allan {

namespace {

// The series the lag-1 method looks at, z_k at factor m: every m-th phase sample (angle data) or the m-sample
// phase differences, i.e. m-averages of the rate times tau (rate data).
#define IMUTK_WIDE_KERNEL __attribute__((target_clones("avx512f", "avx2", "default")))

// Pass 1 of the lag-1 method: sums of u^q (q = 0..4) and z u^q (q = 0..2), u = k * scale - 1, for the least-squares
// trend. z_k is x[k s] (angle) or x[(k+1) s] - x[k s] (rate). The index runs in 32-bit chunks so that its conversion
// to double vectorises; the unit stride has its own loop so that it uses plain vector loads.
IMUTK_WIDE_KERNEL void trend_sums(const double* x, std::size_t s, std::size_t count, double scale, bool angle,
                                  double out[8]) {
  double u0 = 0, u1 = 0, u2 = 0, u3 = 0, u4 = 0, z0 = 0, z1 = 0, z2 = 0;
  const double* next = angle ? x : x + s;
  const double weight = angle ? 0.0 : 1.0;
  constexpr std::size_t chunk = std::size_t{1} << 24;
  for (std::size_t base = 0; base < count; base += chunk) {
    const int n = static_cast<int>(std::min(chunk, count - base));
    const double start = static_cast<double>(base) * scale - 1.0;
    const double* a = next + base * s;
    const double* b = x + base * s;
    const std::size_t stride = s;
    if (stride == 1) {
#pragma omp simd reduction(+ : u0, u1, u2, u3, u4, z0, z1, z2)
      for (int k = 0; k < n; ++k)
        TrendTerm{u0, u1, u2, u3, u4, z0, z1, z2}.add(start + static_cast<double>(k) * scale, a[k] - weight * b[k]);
    } else {
#pragma omp simd reduction(+ : u0, u1, u2, u3, u4, z0, z1, z2)
      for (int k = 0; k < n; ++k) {
        const std::size_t i = static_cast<std::size_t>(k) * stride;
        TrendTerm{u0, u1, u2, u3, u4, z0, z1, z2}.add(start + static_cast<double>(k) * scale, a[i] - weight * b[i]);
      }
    }
  }
  const double values[8] = {u0, u1, u2, u3, u4, z0, z1, z2};
  for (int i = 0; i < 8; ++i) out[i] = values[i];
}

// Pass 2 at d = 0 (the usual stop for white noise): sum r, sum r^2 and sum r_{k-1} r_k over k = 1..count-1 of the
// residual r_k = z_k - (c0 + c1 u + c2 u^2), recomputing r_{k-1} so that the loop vectorises.
IMUTK_WIDE_KERNEL void residual_moments(const double* x, std::size_t s, std::size_t count, double scale, bool angle,
                                        double c0, double c1, double c2, double out[3]) {
  const double* next = angle ? x : x + s;
  const double weight = angle ? 0.0 : 1.0;
  double sum = 0.0, squares = 0.0, lag1 = 0.0;
  constexpr std::size_t chunk = std::size_t{1} << 24;
  for (std::size_t base = 1; base < count; base += chunk) {
    const int n = static_cast<int>(std::min(chunk, count - base));
    const double start = static_cast<double>(base) * scale - 1.0;
    const double* a = next + base * s;
    const double* b = x + base * s;
    const std::size_t stride = s;
#define IMUTK_MOMENT_BODY(INDEX, BEFORE)                                     \
  const double u = start + static_cast<double>(k) * scale;                   \
  const double w = u - scale;                                                \
  const double r = a[INDEX] - weight * b[INDEX] - (c0 + u * (c1 + u * c2));  \
  const double q = a[BEFORE] - weight * b[BEFORE] - (c0 + w * (c1 + w * c2)); \
  sum += r;                                                                  \
  squares += r * r;                                                          \
  lag1 += q * r;
    if (stride == 1) {
#pragma omp simd reduction(+ : sum, squares, lag1)
      for (int k = 0; k < n; ++k) {
        IMUTK_MOMENT_BODY(k, k - 1)
      }
    } else {
#pragma omp simd reduction(+ : sum, squares, lag1)
      for (int k = 0; k < n; ++k) {
        const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(k) * static_cast<std::ptrdiff_t>(stride);
        IMUTK_MOMENT_BODY(i, i - static_cast<std::ptrdiff_t>(stride))
      }
    }
#undef IMUTK_MOMENT_BODY
  }
  out[0] = sum;
  out[1] = squares;
  out[2] = lag1;
}

template <bool Angle>
struct Series {
  const double* x;
  std::size_t stride;
  [[nodiscard]] double operator()(std::size_t k) const {
    if constexpr (Angle) return x[k * stride];
    else return x[(k + 1) * stride] - x[k * stride];
  }
};

// Moments of one differenced residual series w_k (k = d .. count-1).
struct Moments {
  double sum = 0.0;
  double squares = 0.0;
  double lag1 = 0.0;  // sum of w_{k-1} w_k
  double first = 0.0;
  double last = 0.0;
  double n = 0.0;
};

// delta = r1 / (1 + r1) with r1 the lag-1 autocorrelation about the mean.
double delta_of(const Moments& mo) {
  const double mean = mo.sum / mo.n;
  const double denominator = mo.squares - mo.n * mean * mean;
  const double numerator = mo.lag1 - mean * (2.0 * mo.sum - mo.first - mo.last) + (mo.n - 1.0) * mean * mean;
  const double r1 = denominator > 0.0 ? numerator / denominator : 0.0;
  return r1 / (1.0 + r1);
}

// The D-th difference at k from r(k) and before[i] = r(k - 1 - i).
template <int D>
double combine(double now, const double before[3]) {
  if constexpr (D == 0)
    return now;
  else if constexpr (D == 1)
    return now - before[0];
  else if constexpr (D == 2)
    return now - 2.0 * before[0] + before[1];
  else
    return now - 3.0 * before[0] + 3.0 * before[1] - before[2];
}

// D-th difference of the residual series ending at k.
template <int D, typename Residual>
double difference(const Residual& r, std::size_t k) {
  double before[3] = {};
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) before[i] = r(k - 1 - i);
  return combine<D>(r(k), before);
}

template <int D, typename Residual>
Moments difference_moments(const Residual& r, std::size_t count) {
  constexpr std::size_t begin = D;
  Moments mo;
  mo.first = difference<D>(r, begin);
  mo.last = difference<D>(r, count - 1);
  mo.n = static_cast<double>(count - begin);
  double sum = mo.first, squares = mo.first * mo.first, lag1 = 0.0;
  double previous = mo.first;
  // The last D residuals are carried, so each is computed once (the same values, hence the same differences); the
  // previous difference too; the three sums are independent chains.
  double before[3] = {};
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) before[i] = r(begin - i);
  for (std::size_t k = begin + 1; k < count; ++k) {
    const double now = r(k);
    const double w = combine<D>(now, before);
    before[2] = before[1];
    before[1] = before[0];
    before[0] = now;
    sum += w;
    squares += w * w;
    lag1 += w * previous;
    previous = w;
  }
  mo.sum = sum;
  mo.squares = squares;
  mo.lag1 = lag1;
  return mo;
}

// The order-0 moments of the residual r_k = z_k - (c0 + c1 u_k) of rate data from the sweep's sums of z alone
// (sum r^2 = sum z^2 - 2 sum z f + sum f^2, and likewise the lag products, f_{k-1} = f(u_k - scale)), which saves the
// second pass. Refused (false) where the trend carries more than 99.9 % of sum z^2: there the subtraction would
// cost more than three of the sixteen digits, and the second pass is made instead.
bool expanded_moments(const Lag1Sums& s, double c0, double c1, double scale, Moments& mo) {
  const double u_last = static_cast<double>(s.n - 1) * scale - 1.0;
  const double fz = c0 * s.z[0] + c1 * s.z[1];
  const double ff = c0 * c0 * s.u[0] + 2.0 * c0 * c1 * s.u[1] + c1 * c1 * s.u[2];
  const double squares = s.squares - 2.0 * fz + ff;
  if (!(squares > 1e-3 * s.squares)) return false;
  const double before = c0 - c1 * scale;  // f(u - scale) = before + c1 u
  const double z_f_next = (c0 + c1 * scale) * (s.z[0] - s.last) + c1 * (s.z[1] - u_last * s.last);
  const double f_z_next = before * (s.z[0] - s.first) + c1 * (s.z[1] + s.first);  // u_0 = -1
  const double f_f_next = before * c0 * (s.u[0] - 1.0) + (before + c0) * c1 * (s.u[1] + 1.0) + c1 * c1 * (s.u[2] - 1.0);
  mo.n = static_cast<double>(s.n);
  mo.first = s.first - (c0 - c1);
  mo.last = s.last - (c0 + c1 * u_last);
  mo.sum = s.z[0] - (c0 * s.u[0] + c1 * s.u[1]);
  mo.squares = squares;
  mo.lag1 = s.lag1 - z_f_next - f_z_next + f_f_next;
  return true;
}

// The least-squares coefficients of 1, u, u^2 (the first `size`) from t = {sum u^0..u^4, sum z u^0..u^2}: the
// normal equations by Gaussian elimination.
void solve_trend(const double t[8], int size, double fit[3]) {
  const double u0 = t[0], u1 = t[1], u2 = t[2], u3 = t[3], u4 = t[4], z0 = t[5], z1 = t[6], z2 = t[7];
  double normal[3][4] = {{u0, u1, u2, z0}, {u1, u2, u3, z1}, {u2, u3, u4, z2}};
  for (int p = 0; p < size; ++p)
    for (int r = p + 1; r < size; ++r) {
      const double f = normal[r][p] / normal[p][p];
      for (int c = p; c < size; ++c) normal[r][c] -= f * normal[p][c];
      normal[r][3] -= f * normal[p][3];
    }
  for (int r = size - 1; r >= 0; --r) {
    double sum = normal[r][3];
    for (int c = r + 1; c < size; ++c) sum -= normal[r][c] * fit[c];
    fit[r] = sum / normal[r][r];
  }
}

// `sums`: the sweep's sums of the series (rate data only), or null to accumulate them here.
template <bool Angle>
NoiseIdentification lag1_series(const Series<Angle> z, std::size_t count, int d_max, const Lag1Sums* sums) {
  // Pass 1: least-squares fit of degree 2 (phase) or 1 (rate) in u = k * scale - 1, u in [-1, 1]; the basis
  // moments sum u^q are accumulated alongside (vectorised reductions).
  constexpr int degree = Angle ? 2 : 1;
  constexpr int size = degree + 1;
  const double scale = 2.0 / static_cast<double>(count - 1);
  double t[8];
  if (sums != nullptr) {
    for (int q = 0; q < 5; ++q) t[q] = sums->u[q];
    for (int q = 0; q < 3; ++q) t[5 + q] = sums->z[q];
  } else {
    trend_sums(z.x, z.stride, count, scale, Angle, t);
  }
  double fit[3] = {};
  solve_trend(t, size, fit);
  const double c0 = fit[0], c1 = fit[1], c2 = fit[2];
  auto residual = [&](std::size_t k) {
    const double u = static_cast<double>(k) * scale - 1.0;
    return z(k) - (c0 + u * (c1 + u * c2));
  };
  // Pass 2, one order at a time, an order only when the previous one says "difference again": order 0 (where white
  // noise stops) in a vectorised kernel; the d-th difference of the residual for d >= 1 carried term to term.
  for (int d = 0;; ++d) {
    Moments mo;
    switch (d) {
      case 0: {
        if (sums != nullptr && expanded_moments(*sums, c0, c1, scale, mo)) break;
        mo.first = residual(0);
        mo.last = residual(count - 1);
        mo.n = static_cast<double>(count);
        double m3[3];
        residual_moments(z.x, z.stride, count, scale, Angle, c0, c1, c2, m3);
        mo.sum = m3[0] + mo.first;
        mo.squares = m3[1] + mo.first * mo.first;
        mo.lag1 = m3[2];
        break;
      }
      case 1: mo = difference_moments<1>(residual, count); break;
      case 2: mo = difference_moments<2>(residual, count); break;
      default: mo = difference_moments<3>(residual, count); break;
    }
    const double delta = delta_of(mo);
    if (delta < 0.25 || d >= d_max) {
      const double shift = Angle ? 2.0 : 0.0;
      const double p = -2.0 * (delta + d) + shift;
      const int alpha = -static_cast<int>(std::lround(2.0 * delta)) - 2 * d + static_cast<int>(shift);
      return {alpha, NoiseMethod::lag1_autocorrelation, p};
    }
  }
}

}  // namespace

NoiseIdentification lag1_noise_id(std::span<const double> phase, long m, DataType type, int d_max) {
  if (d_max < 0 || d_max > 3) throw UsageError("lag-1 noise identification: d_max must be 0 .. 3");
  const std::size_t stride = static_cast<std::size_t>(m);
  const std::size_t intervals = (phase.size() - 1) / stride;
  const bool angle = type == DataType::angle;
  const std::size_t count = angle ? intervals + 1 : intervals;
  if (count < static_cast<std::size_t>(d_max) + 3)
    throw InputError("lag-1 noise identification needs at least " + std::to_string(d_max + 3) + " points");
  if (angle) return lag1_series(Series<true>{phase.data(), stride}, count, d_max, nullptr);
  return lag1_series(Series<false>{phase.data(), stride}, count, d_max, nullptr);
}

NoiseIdentification lag1_noise_id(const Lag1Sums& sums, std::span<const double> phase, long m, int d_max) {
  if (d_max < 0 || d_max > 3) throw UsageError("lag-1 noise identification: d_max must be 0 .. 3");
  const std::size_t stride = static_cast<std::size_t>(m);
  if (sums.n != (phase.size() - 1) / stride)
    throw UsageError("lag-1 noise identification: the sums are of another series");
  if (sums.n < static_cast<std::size_t>(d_max) + 3)
    throw InputError("lag-1 noise identification needs at least " + std::to_string(d_max + 3) + " points");
  return lag1_series(Series<false>{phase.data(), stride}, sums.n, d_max, &sums);
}

NoiseIdentification b1_noise_id(std::span<const double> phase, long m, long n, int min_alpha) {
  const std::size_t stride = static_cast<std::size_t>(m);
  const std::size_t count = (phase.size() - 1) / stride;
  if (count < 2 || n < 2) throw InputError("B1 noise identification needs at least two averages");
  // Both variances are of the phase differences over m samples; the common 1/tau^2 cancels in the ratio.
  double mean = 0.0;
  for (std::size_t k = 0; k < count; ++k) mean += phase[(k + 1) * stride] - phase[k * stride];
  mean /= static_cast<double>(count);
  double squares = 0.0;
  double allan = 0.0;
  double before = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double y = phase[(k + 1) * stride] - phase[k * stride];
    squares += (y - mean) * (y - mean);
    if (k > 0) allan += (y - before) * (y - before);
    before = y;
  }
  const double c = static_cast<double>(count);
  const double b1 = (squares / (c - 1.0)) / (allan / (2.0 * (c - 1.0)));

  // Expected B1(n, mu) = n (1 - n^mu) / (2 (n - 1) (1 - 2^mu)) for the Allan-variance tau exponent mu (Barnes).
  const double nd = static_cast<double>(n);
  auto expected = [nd](int mu) {
    switch (mu) {
      case -1: return 1.0;
      case 0: return nd * std::log(nd) / (2.0 * (nd - 1.0) * std::log(2.0));
      case 1: return nd / 2.0;
      case 2: return nd * (nd + 1.0) / 6.0;
      default: break;
    }
    return nd * (1.0 - std::pow(nd, mu)) / (2.0 * (nd - 1.0) * (1.0 - std::pow(2.0, mu)));
  };
  // mu by alpha: +2, +1 -> -2; 0 -> -1; -1 -> 0; -2 -> 1; -3 -> 2; -4 -> 3. Nearest expectation, boundaries at the
  // geometric mean of neighbours.
  auto mu_of = [](int alpha) { return alpha >= 1 ? -2 : -alpha - 1; };
  int best = 1;  // stands for the phase-noise pair, mu = -2
  for (int alpha = 0; alpha >= min_alpha; --alpha) {
    if (b1 > std::sqrt(expected(mu_of(alpha)) * expected(mu_of(alpha + 1)))) best = alpha;
    else break;
  }
  if (best == 1) {
    // R(n) = Mod var / Allan var: expected 1/m for white PM and, with f_h = 1/(2 tau0), for flicker PM
    // [3 ln(256/27) / (8 pi^2)] / [(1.038 + 3 ln(pi m)) / (4 pi^2)] (SP 1065, section 5.2.4).
    const double md = static_cast<double>(m);
    const double pi2 = std::numbers::pi * std::numbers::pi;
    const double white = 1.0 / md;
    const double flicker = (3.0 * std::log(256.0 / 27.0) / (8.0 * pi2)) / ((1.038 + 3.0 * std::log(std::numbers::pi * md)) / (4.0 * pi2));
    const double tau0 = 1.0;  // cancels in the ratio
    const double modified =
        3 * m <= static_cast<long>(phase.size()) ? mdev_kernel(phase, m, tau0).variance : 0.0;
    const double ratio = modified / oadev_kernel(phase, m, tau0).variance;
    best = ratio < std::sqrt(white * flicker) ? 2 : 1;
  }
  return {best, NoiseMethod::b1_ratio, static_cast<double>(best)};
}

NoiseIdentification identify_noise(std::span<const double> phase, DataType type, Deviation deviation, long m,
                                   long terms, std::optional<int> previous_alpha, NoiseIdRule rule,
                                   std::optional<int> reliable_alpha, const Lag1Sums* sums) {
  const EstimatorShape shape = estimator_shape(deviation);
  const long averages = non_overlapping_averages(phase.size(), m);
  const long b1_minimum = shape.overlapping ? b1_min_averages : b1_min_averages_non_overlapping;
  const int min_alpha = 2 - 2 * shape.d;
  NoiseIdentification id;
  if (averages >= lag1_min_averages)
    id = sums != nullptr && sums->n > 0 && type == DataType::rate ? lag1_noise_id(*sums, phase, m, shape.d)
                                                                  : lag1_noise_id(phase, m, type, shape.d);
  else if (averages >= b1_minimum)
    id = b1_noise_id(phase, m, rule == NoiseIdRule::stable32 ? terms : averages, min_alpha);
  else if (previous_alpha)
    id = {*previous_alpha, NoiseMethod::carried, static_cast<double>(*previous_alpha)};
  if (rule == NoiseIdRule::monotone && averages < monotone_below_averages && reliable_alpha &&
      id.alpha > *reliable_alpha)
    id = {*reliable_alpha, NoiseMethod::carried, static_cast<double>(*reliable_alpha)};
  // The edf exists for alpha + 2d > 1 only; the lag-1 estimate can overshoot at the ends of the range.
  id.alpha = std::clamp(id.alpha, min_alpha, 2);
  return id;
}

}  // namespace imutk::allan
