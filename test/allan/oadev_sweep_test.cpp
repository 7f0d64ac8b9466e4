// The one-sweep OADEV (allan/oadev_sweep): the same variances as the blocked kernel, and lag-1 sums from which the
// noise identification reads what its own two passes read, on white, flicker-like and random-walk rate noise.
#include "imutk/allan/oadev_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "imutk/allan/noise_id.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

// White rate noise plus `walk` times its running sum (a random walk), with an offset.
std::vector<double> rate_noise(std::size_t n, double walk, unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> v(n);
  double sum = 0.0;
  for (auto& x : v) {
    const double w = noise(engine);
    sum += w;
    x = 3.0 + w + walk * sum;
  }
  return v;
}

// Octave factors and a few odd ones, one of them beyond the sweep's block (8192), where no sums are gathered.
const std::vector<long> factors{1, 2, 3, 4, 8, 16, 33, 64, 100, 128, 256, 512, 1024, 2048, 9000};

// Gathering the lag-1 sums leaves the variances' sums bit for bit as they were; against one unblocked sum per factor
// they differ by rounding only.
TEST(OadevSweep, VariancesAreTheOneFactorKernels) {
  const auto x = rate_to_phase(rate_noise(300000, 0.01, 5), 100.0);
  const OadevSweep sweep = oadev_sweep(x, factors, 0.01, true, 30);
  const OadevSweep without = oadev_sweep(x, factors, 0.01, false);
  ASSERT_EQ(sweep.variances.size(), factors.size());
  EXPECT_TRUE(without.lag1.empty());
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const VarianceAtTau one = oadev_kernel(x, factors[j], 0.01);
    EXPECT_EQ(sweep.variances[j].variance, without.variances[j].variance) << factors[j];
    EXPECT_NEAR(sweep.variances[j].variance / one.variance, 1.0, 1e-12) << factors[j];
    EXPECT_EQ(sweep.variances[j].n, one.n) << factors[j];
  }
}

// A factor's variance is the same to the bit whether the sweep sums it alone or in a group of four with others
// (second_difference_energies: the same terms in the same lanes), and whatever the group's position in the grid.
TEST(OadevSweep, AFactorsVarianceDoesNotDependOnTheOtherFactors) {
  const auto x = rate_to_phase(rate_noise(200000, 0.01, 9), 100.0);
  const OadevSweep together = oadev_sweep(x, factors, 0.01, false);
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const std::vector<long> alone{factors[j]};
    EXPECT_EQ(oadev_sweep(x, alone, 0.01, false).variances[0].variance, together.variances[j].variance) << factors[j];
  }
}

TEST(OadevSweep, Lag1SumsGiveTheTwoPassIdentification) {
  int compared = 0;
  for (const double walk : {0.0, 0.003, 0.1}) {
    const auto x = rate_to_phase(rate_noise(300000, walk, 7), 100.0);
    const OadevSweep sweep = oadev_sweep(x, factors, 0.01, true, 30);
    for (std::size_t j = 0; j < factors.size(); ++j) {
      const long m = factors[j];
      SCOPED_TRACE("walk " + std::to_string(walk) + ", m = " + std::to_string(m));
      const std::size_t n = (x.size() - 1) / static_cast<std::size_t>(m);
      if (m >= 8192 || n < 30) {
        EXPECT_EQ(sweep.lag1[j].n, 0U);
        continue;
      }
      ASSERT_EQ(sweep.lag1[j].n, n);
      const NoiseIdentification two_pass = lag1_noise_id(x, m, DataType::rate, 2);
      const NoiseIdentification one_sweep = lag1_noise_id(sweep.lag1[j], x, m, 2);
      EXPECT_EQ(one_sweep.alpha, two_pass.alpha);
      EXPECT_NEAR(one_sweep.p, two_pass.p, 1e-9);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3 * 14);  // the 14 factors below the block, each with 30 or more intervals
  const auto x = rate_to_phase(rate_noise(1000, 0.0, 1), 100.0);
  const OadevSweep sweep = oadev_sweep(x, std::vector<long>{4}, 0.01, true, 30);
  EXPECT_THROW((void)lag1_noise_id(sweep.lag1[0], x, 8, 2), UsageError);  // sums of another factor's series
}

}  // namespace
}  // namespace imutk::allan
