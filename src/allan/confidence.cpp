#include "imutk/allan/confidence.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string_view>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// --- Greenhall and Riley (2003), section 3: the generalised autocovariance kernels. ---

// sw(t, alpha): the structure function kernel of the phase for S_y ~ f^alpha.
double sw(double t, int alpha) {
  const double a = std::abs(t);
  auto t_log = [a](int power) { return a == 0.0 ? 0.0 : std::pow(a, power) * std::log(a); };
  switch (alpha) {
    case 2: return -a;
    case 1: return t_log(2);
    case 0: return a * a * a;
    case -1: return t_log(4);
    case -2: return std::pow(a, 5);
    case -3: return t_log(6);
    case -4: return std::pow(a, 7);
    default: break;
  }
  throw UsageError("noise exponent alpha = " + std::to_string(alpha) + " is outside +2 .. -4");
}

// sx(t, F, alpha) = F^2 (2 sw(t) - sw(t - 1/F) - sw(t + 1/F)); F = infinity gives sw(t, alpha + 2).
double sx(double t, double F, int alpha) {
  if (std::isinf(F)) return sw(t, alpha + 2);
  return F * F * (2.0 * sw(t, alpha) - sw(t - 1.0 / F, alpha) - sw(t + 1.0 / F, alpha));
}

double binomial(int n, int k) {
  double value = 1.0;
  for (int i = 1; i <= k; ++i) value = value * (n - k + i) / i;
  return value;
}

// sz(t, F, alpha, d) = sum_{k=-d}^{d} (-1)^k C(2d, d+k) sx(t + k, F, alpha).
double sz(double t, double F, int alpha, int d) {
  double sum = 0.0;
  for (int k = -d; k <= d; ++k) {
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    sum += sign * binomial(2 * d, d + k) * sx(t + k, F, alpha);
  }
  return sum;
}

// BasicSum(J, M, S, F, alpha, d) = sz(0)^2 + (1 - J/M) sz(J/S)^2 + 2 sum_{j=1}^{J-1} (1 - j/M) sz(j/S)^2.
double basic_sum(double J, double M, double S, double F, int alpha, int d) {
  const double z0 = sz(0.0, F, alpha, d);
  const double zJ = sz(J / S, F, alpha, d);
  double sum = z0 * z0 + (1.0 - J / M) * zJ * zJ;
  for (long j = 1; j < static_cast<long>(J); ++j) {
    const double z = sz(static_cast<double>(j) / S, F, alpha, d);
    sum += 2.0 * (1.0 - static_cast<double>(j) / M) * z * z;
  }
  return sum;
}

struct Coefficients {
  double a0 = 0.0;
  double a1 = 0.0;
};

// Table 1 (modified variances), by d = 1, 2, 3 and alpha = +2 .. -4; NaN where the variance does not converge.
Coefficients table1(int alpha, int d) {
  constexpr double no = std::numeric_limits<double>::quiet_NaN();
  static const Coefficients table[7][3] = {
      {{2.0 / 3, 1.0 / 3}, {7.0 / 9, 0.5}, {22.0 / 25, 2.0 / 3}},  // +2
      {{0.840, 0.345}, {0.997, 0.616}, {1.141, 0.843}},            // +1
      {{1.079, 0.368}, {1.033, 0.607}, {1.184, 0.848}},            // 0
      {{no, no}, {1.048, 0.534}, {1.180, 0.816}},                  // -1
      {{no, no}, {1.302, 0.535}, {1.175, 0.777}},                  // -2
      {{no, no}, {no, no}, {1.194, 0.703}},                        // -3
      {{no, no}, {no, no}, {1.489, 0.702}},                        // -4
  };
  return table[2 - alpha][d - 1];
}

// Table 2 (unmodified variances).
Coefficients table2(int alpha, int d) {
  constexpr double no = std::numeric_limits<double>::quiet_NaN();
  static const Coefficients table[7][3] = {
      {{1.5, 0.5}, {35.0 / 18, 1.0}, {231.0 / 100, 1.5}},  // +2
      {{78.6, 25.2}, {790, 410}, {9950, 6520}},            // +1
      {{2.0 / 3, 1.0 / 6}, {2.0 / 3, 1.0 / 3}, {7.0 / 9, 0.5}},  // 0
      {{no, no}, {0.852, 0.375}, {0.997, 0.617}},          // -1
      {{no, no}, {1.079, 0.368}, {1.033, 0.607}},          // -2
      {{no, no}, {no, no}, {1.053, 0.553}},                // -3
      {{no, no}, {no, no}, {1.302, 0.535}},                // -4
  };
  return table[2 - alpha][d - 1];
}

// Table 3 (unmodified, alpha = +1): (b0, b1).
Coefficients table3(int d) {
  static const Coefficients table[3] = {{6.0, 4.0}, {15.23, 12.0}, {47.8, 40.0}};
  return table[d - 1];
}

}  // namespace

EstimatorShape estimator_shape(Deviation deviation) noexcept {
  switch (deviation) {
    case Deviation::adev: return {2, false, false};
    case Deviation::oadev: return {2, false, true};
    case Deviation::mdev:
    case Deviation::tdev: return {2, true, true};
    case Deviation::hdev: return {3, false, false};
    case Deviation::ohdev: return {3, false, true};
    case Deviation::totdev: return {2, false, true};
  }
  return {};
}

// One function: Greenhall and Riley's (2003) edf algorithm step by step, with the paper's names.
double greenhall_edf(int alpha, int d, long m, std::size_t phase_samples, bool modified, bool overlapping) {
  if (d < 1 || d > 3) throw UsageError("difference order d must be 1, 2 or 3");
  if (alpha > 2 || alpha < -4 || alpha + 2 * d <= 1)
    throw UsageError("edf needs alpha + 2d > 1 with alpha in +2 .. -4 (alpha " + std::to_string(alpha) + ", d " +
                     std::to_string(d) + ")");
  constexpr double j_max = 100.0;
  const double md = static_cast<double>(m);
  const double N = static_cast<double>(phase_samples);
  const double F = modified ? 1.0 : md;
  const double S = overlapping ? md : 1.0;
  const double L = md / F + md * d;
  const double M = 1.0 + std::floor(S * (N - L) / md);
  if (M < 1.0) throw UsageError("too few samples for an edf at averaging factor " + std::to_string(m));
  const double J = std::min(M, (d + 1) * S);
  const double r = M / S;
  double inverse = 0.0;
  if (modified) {
    if (J <= j_max) {
      const double z0 = sz(0.0, 1.0, alpha, d);
      inverse = basic_sum(J, M, S, 1.0, alpha, d) / (M * z0 * z0);
    } else if (r > d + 1) {
      const auto [a0, a1] = table1(alpha, d);
      inverse = (a0 - a1 / r) / r;
    } else {
      const double m_prime = j_max / r;
      const double z0 = sz(0.0, 1.0, alpha, d);
      inverse = basic_sum(j_max, j_max, m_prime, 1.0, alpha, d) / (j_max * z0 * z0);
    }
  } else if (alpha <= 0) {
    if (J <= j_max) {
      const double m_prime = md * (d + 1) <= j_max ? md : infinity;
      const double z0 = sz(0.0, m_prime, alpha, d);
      inverse = basic_sum(J, M, S, m_prime, alpha, d) / (M * z0 * z0);
    } else if (r > d + 1) {
      const auto [a0, a1] = table2(alpha, d);
      inverse = (a0 - a1 / r) / r;
    } else {
      const double m_prime = j_max / r;
      const double z0 = sz(0.0, infinity, alpha, d);
      inverse = basic_sum(j_max, j_max, m_prime, infinity, alpha, d) / (j_max * z0 * z0);
    }
  } else if (alpha == 1) {
    const auto [b0, b1] = table3(d);
    const double norm = b0 + b1 * std::log(md);
    if (J <= j_max) {
      const double z0 = sz(0.0, md, 1, d);
      inverse = basic_sum(J, M, S, md, 1, d) / (M * z0 * z0);
    } else if (r > d + 1) {
      const auto [a0, a1] = table2(1, d);
      inverse = (a0 - a1 / r) / (norm * norm * r);
    } else {
      const double m_prime = j_max / r;
      inverse = basic_sum(j_max, j_max, m_prime, m_prime, 1, d) / (j_max * norm * norm);
    }
  } else {  // alpha = 2, unmodified
    const double K = std::ceil(r);
    if (K > d) {
      const double a0 = binomial(4 * d, 2 * d) / std::pow(binomial(2 * d, d), 2);
      const double a1 = 0.5 * d;
      inverse = (a0 - a1 / r) / M;
    } else {
      // Few terms: the exact sum (the general case of the paper, with F = m), valid for any J here (J <= d+1 S).
      const double z0 = sz(0.0, md, 2, d);
      inverse = basic_sum(J, M, S, md, 2, d) / (M * z0 * z0);
    }
  }
  if (!(inverse > 0.0) || !std::isfinite(inverse))
    throw ComputationError("edf computation failed at averaging factor " + std::to_string(m));
  return 1.0 / inverse;
}

double totdev_edf(int alpha, long m, std::size_t phase_samples) {
  double b = 1.50;
  double c = 0.0;
  if (alpha == -1) {
    b = 1.17;
    c = 0.22;
  } else if (alpha <= -2) {
    b = 0.93;
    c = 0.36;
  }
  const double record_over_tau = static_cast<double>(phase_samples - 1) / static_cast<double>(m);
  return std::max(b * record_over_tau - c, 1.0);
}

namespace {

// The last results of a pure function, per thread, in a small direct-mapped table: the channels of a wide log share
// their length and mostly their noise type, so each (edf, confidence) and each (alpha, m, N) recurs across them,
// and Boost's chi-squared quantile and the edf sums cost microseconds each (100 000 columns x 20 taus: seconds).
template <class Key, class Value>
class RecentResults {
 public:
  template <class Compute>
  Value get(const Key& key, Compute compute) {
    Entry& entry = entries_[std::hash<std::string_view>{}(
                                std::string_view(reinterpret_cast<const char*>(&key), sizeof(Key))) %
                            entries_.size()];
    if (!entry.filled || std::memcmp(&entry.key, &key, sizeof(Key)) != 0) {
      entry.value = compute();
      entry.key = key;
      entry.filled = true;
    }
    return entry.value;
  }

 private:
  struct Entry {
    Key key{};
    Value value{};
    bool filled = false;
  };
  std::array<Entry, 256> entries_{};
};

// Keys compared as bytes: no padding inside.
struct EdfKey {
  std::int64_t m = 0;
  std::uint64_t phase_samples = 0;
  std::int32_t alpha = 0;
  std::int32_t deviation = 0;
};
struct QuantileKey {
  double edf = 0.0;
  double confidence = 0.0;
};
struct Quantiles {
  double upper = 0.0;  // chi2(1 - p; edf)
  double lower = 0.0;  // chi2(p; edf)
};

}  // namespace

double equivalent_dof(Deviation deviation, int alpha, long m, std::size_t phase_samples) {
  thread_local RecentResults<EdfKey, double> recent;
  const EdfKey key{m, phase_samples, alpha, static_cast<std::int32_t>(deviation)};
  return recent.get(key, [&] {
    if (deviation == Deviation::totdev) return totdev_edf(alpha, m, phase_samples);
    const EstimatorShape shape = estimator_shape(deviation);
    return greenhall_edf(alpha, shape.d, m, phase_samples, shape.modified, shape.overlapping);
  });
}

Interval chi_squared_bounds(double deviation, double edf, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw UsageError("confidence level must be between 0 and 1, got " + std::to_string(confidence));
  if (!(edf > 0.0) || !std::isfinite(edf)) throw ComputationError("edf must be positive, got " + std::to_string(edf));
  thread_local RecentResults<QuantileKey, Quantiles> recent;
  const Quantiles q = recent.get(QuantileKey{edf, confidence}, [&] {
    const boost::math::chi_squared_distribution<double> chi2(edf);
    const double p = 0.5 * (1.0 - confidence);
    return Quantiles{boost::math::quantile(chi2, 1.0 - p), boost::math::quantile(chi2, p)};
  });
  return {deviation * std::sqrt(edf / q.upper), deviation * std::sqrt(edf / q.lower)};
}

}  // namespace imutk::allan
