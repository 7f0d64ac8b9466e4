// The Haar wavelet variance: its identity with the overlapping Allan variance, its bounds and its Gaussian
// covariance against the scatter of repeated white-noise and random-walk logs.
#include "imutk/allan/wavelet_variance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/core/error.hpp"
#include "imutk/synth/normal.hpp"

namespace imutk::allan {
namespace {

std::vector<double> white(std::size_t n, std::uint64_t seed, double walk = 0.0) {
  std::mt19937_64 random(seed);
  const synth::ZigguratNormal normal;
  std::vector<double> x(n);
  double w = 0.0;
  for (double& v : x) {
    w += walk * normal(random);
    v = normal(random) + w;
  }
  return x;
}

TEST(WaveletVariance, IsHalfTheOverlappingAllanVarianceAtEveryLevel) {
  const std::vector<double> x = white(5000, 3, 0.05);
  const WaveletVariance wv = haar_wavelet_variance(x, 100.0);
  ASSERT_GE(wv.levels.size(), 9u);
  std::vector<long> factors;
  for (const WaveletLevel& l : wv.levels) factors.push_back(l.width / 2);
  DeviationOptions options;
  options.bounds = false;
  const AllanCurve oadev = compute(x, 100.0, DataType::rate, Deviation::oadev, factors, options);
  ASSERT_EQ(oadev.points.size(), wv.levels.size());
  for (std::size_t j = 0; j < wv.levels.size(); ++j) {
    EXPECT_DOUBLE_EQ(wv.levels[j].tau, oadev.points[j].tau);
    EXPECT_NEAR(wv.levels[j].variance, 0.5 * oadev.points[j].dev * oadev.points[j].dev, 1e-11 * wv.levels[j].variance)
        << "level " << wv.levels[j].level;
    EXPECT_EQ(wv.levels[j].coefficients, 5000 - wv.levels[j].width + 1);
    EXPECT_LT(wv.levels[j].lo, wv.levels[j].variance);
    EXPECT_GT(wv.levels[j].hi, wv.levels[j].variance);
  }
  // The last level keeps at least two filter widths of coefficients, and the next would not.
  EXPECT_GE(wv.levels.back().coefficients, 2 * wv.levels.back().width);
  EXPECT_LT(5000 - 2 * wv.levels.back().width + 1, 4 * wv.levels.back().width);
}

TEST(WaveletVariance, SquaredGainIsTheHaarFiltersAndIntegratesWhiteNoise) {
  // White noise of unit variance: nu^2 = int |H_j|^2 df = 1 / 2^j.
  for (long m : {1L, 4L, 64L}) {
    double sum = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) sum += haar_squared_gain(m, (i + 0.5) / (2.0 * n)) / (2.0 * n);
    EXPECT_NEAR(2.0 * sum, 1.0 / (2.0 * m), 1e-6) << m;
  }
}

// The covariance against 400 repeated logs (relative standard error of a variance estimate from 400 draws: 7 %).
TEST(WaveletVariance, GaussianCovarianceMatchesTheScatterOfRepeatedLogs) {
  for (const double walk : {0.0, 0.02}) {
    const std::size_t n = 4096, repeats = 400;
    std::vector<std::vector<double>> estimates;
    WaveletVariance shape;
    for (std::size_t r = 0; r < repeats; ++r) {
      shape = haar_wavelet_variance(white(n, 100 + r, walk), 1.0);
      std::vector<double> row;
      for (const WaveletLevel& l : shape.levels) row.push_back(l.variance);
      estimates.push_back(row);
    }
    const std::vector<double> v = gaussian_covariance(shape, [&](double f) {
      const double s = 2.0 * std::sin(std::numbers::pi * f);
      return 1.0 + walk * walk / (s * s);
    });
    const std::size_t levels = shape.levels.size();
    const auto moment = [&](std::size_t j, std::size_t k) {
      double mj = 0.0, mk = 0.0, c = 0.0;
      for (const auto& e : estimates) mj += e[j], mk += e[k];
      mj /= repeats, mk /= repeats;
      for (const auto& e : estimates) c += (e[j] - mj) * (e[k] - mk);
      return c / (repeats - 1);
    };
    for (std::size_t j = 0; j + 3 < levels; ++j) {
      EXPECT_NEAR(moment(j, j) / v[j * levels + j], 1.0, 0.25) << "walk " << walk << " level " << j + 1;
      const double rho_sample = moment(j, j + 1) / std::sqrt(moment(j, j) * moment(j + 1, j + 1));
      const double rho = v[j * levels + j + 1] / std::sqrt(v[j * levels + j] * v[(j + 1) * levels + j + 1]);
      EXPECT_NEAR(rho_sample, rho, 0.12) << "walk " << walk << " levels " << j + 1 << "," << j + 2;
    }
  }
}

// The robust estimator's scatter over 400 repeated logs of white noise and of white noise plus a random walk, against
// two predictions (issue 20: is the efficiency scaling right for correlated coefficients?):
//  - the one used (wavelet_variance.hpp): the mean of squares' covariance / 0.3675;
//  - to second order in the coefficients' correlation rho_h: the mean's plus the median's larger lag-0 term,
//    2 nu^4 (1/0.3675 - 1) / M_j (the indicator 1{W^2 <= q} has the Hermite coefficient -2 sqrt(q) phi(sqrt(q)), so
//    each lag adds 2 rho_h^2 nu^4 as for the mean).
// Measured: the first overstates the variance by 1.26x at level 1 to 2.0x at level 7 (conservative bounds and
// sigmas); the second is right at levels 1-2 and understates it by 1.14-1.45x at levels 3-7 (the rho^4, rho^6 ...
// terms, 2 rho^2 (1 + 0.54 rho^2 + 0.32 rho^4 + ...), count for the strongly correlated neighbours of the long
// levels). The first is kept, documented as conservative.
TEST(WaveletVariance, RobustCovarianceBracketsTheScatterOfRepeatedLogs) {
  WaveletVarianceOptions robust;
  robust.robust = true;
  for (const double walk : {0.0, 0.02}) {
    const std::size_t n = 4096, repeats = 400;
    std::vector<std::vector<double>> estimates;
    WaveletVariance shape;
    for (std::size_t r = 0; r < repeats; ++r) {
      shape = haar_wavelet_variance(white(n, 700 + r, walk), 1.0, robust);
      std::vector<double> row;
      for (const WaveletLevel& l : shape.levels) row.push_back(l.variance);
      estimates.push_back(row);
    }
    const auto spectrum = [&](double f) {
      const double s = 2.0 * std::sin(std::numbers::pi * f);
      return 1.0 + walk * walk / (s * s);
    };
    const std::vector<double> used = gaussian_covariance(shape, spectrum);
    const std::size_t levels = shape.levels.size();
    int second_order_short = 0;
    for (std::size_t j = 0; j + 3 < levels; ++j) {
      double mj = 0.0, c = 0.0;
      for (const auto& e : estimates) mj += e[j];
      mj /= repeats;
      for (const auto& e : estimates) c += (e[j] - mj) * (e[j] - mj);
      c /= repeats - 1;
      const double mean_squares = used[j * levels + j] * robust_efficiency;
      const double second_order = mean_squares + 2.0 * mj * mj * (1.0 / robust_efficiency - 1.0) /
                                                     static_cast<double>(shape.levels[j].coefficients);
      std::printf("  robust, walk %.2f, level %zu: scatter / used %.3f, scatter / second order %.3f\n", walk, j + 1,
                  c / used[j * levels + j], c / second_order);
      // 7 % standard error of a variance from 400 draws: the used one is never below the scatter by more than that
      // much (2.5 standard errors), and never above it by more than 1/0.3675.
      EXPECT_LT(c / used[j * levels + j], 1.0 + 2.5 * 0.07) << "walk " << walk << " level " << j + 1;
      EXPECT_GT(c / used[j * levels + j], robust_efficiency * (1.0 - 2.5 * 0.07))
          << "walk " << walk << " level " << j + 1;
      second_order_short += c / second_order > 1.15;
    }
    EXPECT_GE(second_order_short, 3) << walk;
  }
}

// Across gaps a level pools the coefficients of each segment: the coefficient-weighted mean of the segments' own
// wavelet variances, untouched by an offset between the segments (which, taken as contiguous, would add a step).
TEST(WaveletVariance, PoolsTheSegmentsBetweenGaps) {
  std::vector<double> x = white(3000, 7);
  for (std::size_t i = 1000; i < x.size(); ++i) x[i] += 50.0;
  const std::vector<std::size_t> breaks = {1000};
  const WaveletVariance pooled = haar_wavelet_variance(x, 10.0, {}, breaks);
  const WaveletVariance first = haar_wavelet_variance(std::span(x).first(1000), 10.0);
  const WaveletVariance second = haar_wavelet_variance(std::span(x).subspan(1000), 10.0);
  const WaveletVariance contiguous = haar_wavelet_variance(x, 10.0);
  ASSERT_EQ(pooled.levels.size(), contiguous.levels.size());
  ASSERT_GE(first.levels.size(), 5u);
  for (std::size_t j = 0; j < first.levels.size(); ++j) {  // the levels both segments have
    const WaveletLevel& p = pooled.levels[j];
    const WaveletLevel &a = first.levels[j], &b = second.levels[j];
    EXPECT_EQ(p.coefficients, a.coefficients + b.coefficients);
    const double mean =
        (a.variance * static_cast<double>(a.coefficients) + b.variance * static_cast<double>(b.coefficients)) /
        static_cast<double>(p.coefficients);
    EXPECT_NEAR(p.variance, mean, 1e-9 * mean) << p.level;
  }
  for (std::size_t j = 0; j < pooled.levels.size(); ++j)  // the step shows without the gap
    EXPECT_GT(contiguous.levels[j].variance, pooled.levels[j].variance) << pooled.levels[j].level;
  EXPECT_THROW((void)haar_wavelet_variance(x, 10.0, {}, std::vector<std::size_t>{1000, 1000}), UsageError);
  EXPECT_THROW((void)haar_wavelet_variance(x, 10.0, {}, std::vector<std::size_t>{3000}), UsageError);
}

// The robust estimator on white noise with 0.5 % outliers of 30 sigma: the mean of squares follows the outliers
// (at the first levels, about 1 + 0.005 x 900 / 2 times the truth), the median-type one stays near the truth; without
// outliers both are unbiased (within 4 of their standard errors).
TEST(WaveletVariance, RobustVariantResistsOutliers) {
  std::vector<double> x = white(200'000, 9);
  WaveletVarianceOptions robust;
  robust.robust = true;
  const WaveletVariance clean = haar_wavelet_variance(x, 1.0, robust);
  EXPECT_TRUE(clean.robust);
  for (const WaveletLevel& l : clean.levels)
    if (l.edf > 100.0) {
      const double truth = 1.0 / (2.0 * l.tau);  // white noise of unit variance at tau0 = 1 s
      EXPECT_NEAR(l.variance / truth, 1.0, 4.0 * std::sqrt(2.0 / l.edf)) << l.tau;
    }
  for (std::size_t i = 100; i < x.size(); i += 200) x[i] += (i % 400 == 100 ? 30.0 : -30.0);
  const WaveletVariance plain = haar_wavelet_variance(x, 1.0);
  const WaveletVariance resistant = haar_wavelet_variance(x, 1.0, robust);
  for (std::size_t j = 0; j < 3; ++j) {
    const double truth = 1.0 / (2.0 * plain.levels[j].tau);
    EXPECT_GT(plain.levels[j].variance / truth, 2.0) << j;
    EXPECT_NEAR(resistant.levels[j].variance / truth, 1.0, 0.1) << j;
  }
  // The robust estimate's chi-square bounds are wider by its efficiency.
  EXPECT_NEAR(resistant.levels[0].edf / plain.levels[0].edf, robust_efficiency, 1e-9);
}

TEST(WaveletVariance, RefusesBadInput) {
  const std::vector<double> x = white(100, 1);
  EXPECT_THROW((void)haar_wavelet_variance(x, 0.0), UsageError);
  WaveletVarianceOptions bad;
  bad.confidence = 1.0;
  EXPECT_THROW((void)haar_wavelet_variance(x, 1.0, bad), UsageError);
  EXPECT_THROW((void)haar_wavelet_variance(std::vector<double>(5, 1.0), 1.0), InputError);
  std::vector<double> y = x;
  y[7] = std::nan("");
  EXPECT_THROW((void)haar_wavelet_variance(y, 1.0), InputError);
}

}  // namespace
}  // namespace imutk::allan
