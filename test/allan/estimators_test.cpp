// The seven estimators against Stable32 1.60 on PHASE.DAT and against NIST SP 1065's 1000-point test set, and the
// fast kernels against direct transcriptions of the SP 1065 sums.
#include "imutk/allan/estimators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "imutk/allan/phase.hpp"
#include "reference_data.hpp"
#include "shared_data.hpp"

namespace imutk::allan {
namespace {

struct TableCase {
  const char* file;
  Deviation deviation;
};

constexpr TableCase tables[] = {
    {"phase_dat_adev_octave.txt", Deviation::adev},   {"phase_dat_oadev_octave.txt", Deviation::oadev},
    {"phase_dat_mdev_octave.txt", Deviation::mdev},   {"phase_dat_hdev_octave.txt", Deviation::hdev},
    {"phase_dat_ohdev_octave.txt", Deviation::ohdev}, {"phase_dat_tdev_octave.txt", Deviation::tdev},
    {"phase_dat_totdev_octave.txt", Deviation::totdev}, {"phase_dat_adev.txt", Deviation::adev},
    {"phase_dat_oadev.txt", Deviation::oadev},        {"phase_dat_mdev.txt", Deviation::mdev},
};

TEST(Estimators, MatchStable32OnPhaseDat) {
  IMUTK_REQUIRE_SHARED(folder, "reference/stable32/phasedat");
  const std::vector<double> x = test::read_phase_dat(folder / "PHASE.DAT");
  ASSERT_EQ(x.size(), 1001u);
  for (const auto& table : tables) {
    SCOPED_TRACE(table.file);
    const auto rows = test::read_stable32_table(folder / table.file);
    ASSERT_GE(rows.size(), 8u);
    double worst = 0.0;
    for (const auto& row : rows) {
      ASSERT_LE(row.m, max_averaging_factor(table.deviation, x.size()));
      const VarianceAtTau e = estimate(table.deviation, x, row.m, 1.0);
      EXPECT_EQ(e.n, row.n) << "m = " << row.m;
      const double relative = std::abs(std::sqrt(e.variance) / row.dev - 1.0);
      worst = std::max(worst, relative);
      EXPECT_LT(relative, 1e-4) << "m = " << row.m << ": " << std::sqrt(e.variance) << " vs " << row.dev;
    }
    RecordProperty(std::string(table.file) + "_worst_relative", test::scientific(worst));
  }
}

// NIST SP 1065, validation section: the 1000-point set as frequency data, AF 1, 10, 100.
TEST(Estimators, MatchNistSp1065ThousandPointSet) {
  const std::vector<double> y = test::nist_1000_point_data();
  ASSERT_DOUBLE_EQ(y[1] * 2147483647.0, 395529916.0);
  ASSERT_DOUBLE_EQ(y[3] * 2147483647.0, 633705974.0);
  const std::vector<double> x = rate_to_phase(y, 1.0);
  struct Published {
    Deviation deviation;
    double af1, af10, af100;
  };
  const Published published[] = {
      {Deviation::adev, 2.922319e-01, 9.965736e-02, 3.897804e-02},
      {Deviation::oadev, 2.922319e-01, 9.159953e-02, 3.241343e-02},
      {Deviation::mdev, 2.922319e-01, 6.172376e-02, 2.170921e-02},
      {Deviation::totdev, 2.922319e-01, 9.134743e-02, 3.406530e-02},
      {Deviation::hdev, 2.943883e-01, 1.052754e-01, 3.910860e-02},
      {Deviation::ohdev, 2.943883e-01, 9.581083e-02, 3.237638e-02},
      {Deviation::tdev, 1.687202e-01, 3.563623e-01, 1.253382e+00},
  };
  double worst = 0.0;
  for (const auto& p : published) {
    SCOPED_TRACE(to_string(p.deviation));
    const long factors[] = {1, 10, 100};
    const double expected[] = {p.af1, p.af10, p.af100};
    for (int i = 0; i < 3; ++i) {
      const double dev = std::sqrt(estimate(p.deviation, x, factors[i], 1.0).variance);
      // Published to 7 significant digits.
      EXPECT_NEAR(dev / expected[i], 1.0, 1e-6) << "AF " << factors[i] << ": " << dev;
      worst = std::max(worst, std::abs(dev / expected[i] - 1.0));
    }
  }
  RecordProperty("nist_worst_relative", test::scientific(worst));
}

std::vector<double> random_walk_phase(std::size_t n, unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(n);
  double sum = 0.0;
  for (auto& v : x) v = (sum += noise(engine));
  return x;
}

// MDEV by the SP 1065 double sum, O(N m): independent of the running-sum kernel.
TEST(Estimators, ModifiedKernelEqualsDirectDoubleSum) {
  const auto x = random_walk_phase(600, 7);
  for (const long m : {1L, 2L, 5L, 17L, 64L, 200L}) {
    const long n = static_cast<long>(x.size()) - 3 * m + 1;
    double sum = 0.0;
    for (long j = 0; j < n; ++j) {
      double inner = 0.0;
      for (long i = j; i < j + m; ++i) inner += x[i + 2 * m] - 2.0 * x[i + m] + x[i];
      sum += inner * inner;
    }
    const double expected = sum / (2.0 * m * m * static_cast<double>(m * m) * n);
    const VarianceAtTau e = mdev_kernel(x, m, 1.0);
    EXPECT_EQ(e.n, n);
    EXPECT_NEAR(e.variance / expected, 1.0, 1e-12) << "m = " << m;
  }
}

// TOTDEV on an explicitly built doubly reflected series (SP 1065): independent of the index arithmetic.
TEST(Estimators, TotalKernelEqualsExplicitReflection) {
  const auto x = random_walk_phase(301, 11);
  const long N = static_cast<long>(x.size());
  std::vector<double> extended;  // x*_{1-j} .. x*_{N+j}, 1-based j = N-2 .. 1, then x, then reflections
  for (long j = N - 2; j >= 1; --j) extended.push_back(2.0 * x[0] - x[j]);
  extended.insert(extended.end(), x.begin(), x.end());
  for (long j = 1; j <= N - 2; ++j) extended.push_back(2.0 * x[N - 1] - x[N - 1 - j]);
  const long offset = N - 2;  // index of x[0] in extended
  for (const long m : {1L, 3L, 50L, 149L, 150L}) {
    double sum = 0.0;
    for (long i = 1; i <= N - 2; ++i) {
      const double d = extended[offset + i - m] - 2.0 * extended[offset + i] + extended[offset + i + m];
      sum += d * d;
    }
    const double expected = sum / (2.0 * m * m * static_cast<double>(N - 2));
    const VarianceAtTau e = totdev_kernel(x, m, 1.0);
    EXPECT_EQ(e.n, N - 2);
    EXPECT_NEAR(e.variance / expected, 1.0, 1e-12) << "m = " << m;
  }
}

// The blocked all-taus-in-one-sweep OADEV equals the one-tau kernel (only the summation order differs).
TEST(Estimators, BlockedOverlappingSweepEqualsOneTauKernel) {
  const auto x = random_walk_phase(100003, 13);
  const std::vector<long> factors = {1, 2, 3, 64, 1000, 8192, 8193, 20000, 50001, 60000};
  const auto all = estimate(Deviation::oadev, x, factors, 0.01);
  ASSERT_EQ(all.size(), factors.size());
  for (std::size_t j = 0; j < factors.size(); ++j) {
    if (factors[j] > max_averaging_factor(Deviation::oadev, x.size())) {
      EXPECT_EQ(all[j].n, 0) << factors[j];
      continue;
    }
    const VarianceAtTau one = oadev_kernel(x, factors[j], 0.01);
    EXPECT_EQ(all[j].n, one.n);
    EXPECT_NEAR(all[j].variance / one.variance, 1.0, 1e-12) << "m = " << factors[j];
  }
}

TEST(Estimators, LargestFactorsLeaveAtLeastOneTerm) {
  for (const std::size_t n : {3u, 4u, 10u, 1001u}) {
    for (const Deviation d : {Deviation::adev, Deviation::oadev, Deviation::mdev, Deviation::tdev, Deviation::hdev,
                              Deviation::ohdev, Deviation::totdev}) {
      const long max_m = max_averaging_factor(d, n);
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(0.7 * static_cast<double>(i * i));
      if (max_m < 1) continue;
      EXPECT_GE(estimate(d, x, max_m, 1.0).n, 1) << to_string(d) << " N " << n;
      // One more would leave no term (TOTDEV is limited to tau <= T/2 by SP 1065, not by its terms).
      const long next = max_m + 1;
      const long size = static_cast<long>(n);
      if (d == Deviation::oadev) {
        EXPECT_LT(size - 2 * next, 1);
      } else if (d == Deviation::mdev) {
        EXPECT_LT(size - 3 * next + 1, 1);
      } else if (d == Deviation::ohdev) {
        EXPECT_LT(size - 3 * next, 1);
      }
    }
  }
  EXPECT_EQ(max_averaging_factor(Deviation::oadev, 2), 0);
  EXPECT_EQ(max_averaging_factor(Deviation::oadev, 1001), 500);
  EXPECT_EQ(max_averaging_factor(Deviation::hdev, 1001), 333);
}

}  // namespace
}  // namespace imutk::allan
