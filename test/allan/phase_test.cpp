#include "imutk/allan/phase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"
#include "reference_data.hpp"

namespace imutk::allan {
namespace {

TEST(RateToPhase, IntegratesTheMeanRemovedRate) {
  const std::vector<double> rate = {1.0, 3.0, 2.0, 6.0};  // mean 3
  const std::vector<double> phase = rate_to_phase(rate, 2.0);
  ASSERT_EQ(phase.size(), 5u);
  const std::vector<double> expected = {0.0, -1.0, -1.0, -1.5, 0.0};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(phase[i], expected[i], 1e-15) << i;
}

TEST(RateToPhase, RejectsBadRates) {
  const std::vector<double> rate = {1.0, 2.0};
  EXPECT_THROW((void)rate_to_phase(rate, 0.0), UsageError);
  EXPECT_THROW((void)rate_to_phase(rate, -5.0), UsageError);
  EXPECT_THROW((void)rate_to_phase(rate, std::nan("")), UsageError);
}

// The consuming form (issue 25): the same bits as the copy, in the samples' own memory where it has room for the one
// more value, after one copy where it has not; a refused rate leaves the samples as they were.
TEST(RateToPhase, InPlaceGivesTheSameBitsInTheSamplesOwnMemory) {
  std::mt19937_64 engine(5);
  std::normal_distribution<double> noise(9.81, 0.02);
  std::vector<double> rate(100003);
  for (double& v : rate) v = noise(engine);
  const std::vector<double> copy = rate_to_phase(rate, 200.0);

  std::vector<double> roomy;
  roomy.reserve(rate.size() + 10);
  roomy.assign(rate.begin(), rate.end());
  const double* memory = roomy.data();
  rate_to_phase_in_place(roomy, 200.0);
  EXPECT_EQ(roomy.data(), memory);
  std::vector<double> tight(rate);
  tight.shrink_to_fit();
  rate_to_phase_in_place(tight, 200.0);
  for (const std::vector<double>* phase : {&roomy, &tight}) {
    ASSERT_EQ(phase->size(), copy.size());
    std::size_t differing = 0;
    for (std::size_t k = 0; k < copy.size(); ++k) differing += (*phase)[k] != copy[k] ? 1 : 0;
    EXPECT_EQ(differing, 0u);
  }

  std::vector<double> kept(rate);
  EXPECT_THROW(rate_to_phase_in_place(kept, 0.0), UsageError);
  EXPECT_EQ(kept, rate);
}

TEST(RateToPhase, CompensatedMeanIsExactWhereNaiveSummationIsNot) {
  // 1e8 followed by many small values: a plain running sum drops them.
  std::vector<double> values(1'000'001, 0.1);
  values[0] = 1e8;
  const double exact = (1e8 + 0.1 * 1'000'000) / 1'000'001.0;
  EXPECT_NEAR(compensated_mean(values), exact, 1e-15 * exact);
}

// The numerical requirement: an accelerometer axis at 9.81 m/s^2 with 1e-3 noise over 8.6 million samples
// gives the same OADEV as the same data with the mean removed, to 1e-9 relative.
TEST(RateToPhase, LargeOffsetCostsNoPrecisionOnLongLogs) {
  constexpr std::size_t samples = 8'640'000;
  constexpr double rate_hz = 200.0;
  std::mt19937_64 engine(20150612);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::vector<double> offset(samples);
  for (auto& v : offset) v = 9.81 + noise(engine);
  // The mean-removed copy: a - mean(a) is exact in double (Sterbenz), so both hold the same data.
  const double mean = compensated_mean(offset);
  std::vector<double> centred(samples);
  for (std::size_t i = 0; i < samples; ++i) centred[i] = offset[i] - mean;

  const auto factors = averaging_factors("octave", rate_hz, max_averaging_factor(Deviation::oadev, samples + 1),
                                         samples);
  DeviationOptions no_bounds;
  no_bounds.bounds = false;
  const AllanCurve a = compute(offset, rate_hz, DataType::rate, Deviation::oadev, factors, no_bounds);
  const AllanCurve b = compute(centred, rate_hz, DataType::rate, Deviation::oadev, factors, no_bounds);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_GE(a.points.size(), 21u);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    worst = std::max(worst, std::abs(a.points[i].dev / b.points[i].dev - 1.0));
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_relative_difference", test::scientific(worst));

  // The test has teeth: integrating the raw offset data (no mean removal, plain sums) misses the bound.
  std::vector<double> naive(samples + 1, 0.0);
  for (std::size_t i = 0; i < samples; ++i) naive[i + 1] = naive[i] + offset[i] / rate_hz;
  double naive_worst = 0.0;
  for (const auto& point : b.points) {
    const double dev = std::sqrt(oadev_kernel(naive, point.m, 1.0 / rate_hz).variance);
    naive_worst = std::max(naive_worst, std::abs(dev / point.dev - 1.0));
  }
  EXPECT_GT(naive_worst, 1e-9);
  RecordProperty("naive_worst_relative_difference", test::scientific(naive_worst));
}

}  // namespace
}  // namespace imutk::allan
