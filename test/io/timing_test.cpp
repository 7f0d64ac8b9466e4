#include "imutk/io/timing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace imutk::io {
namespace {

std::vector<double> uniform(std::size_t n, double step) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * step;
  return t;
}

TEST(Timing, UniformStepsHaveNoJitterOrGaps) {
  const auto report = analyse_timing(uniform(101, 0.005));
  EXPECT_TRUE(report.has_time);
  EXPECT_NEAR(report.median_step_s, 0.005, 1e-15);
  EXPECT_NEAR(report.min_step_s, 0.005, 1e-15);
  EXPECT_NEAR(report.max_step_s, 0.005, 1e-15);
  EXPECT_LT(report.jitter_rms_s, 1e-15);
  EXPECT_EQ(report.gaps, 0u);
  EXPECT_EQ(report.non_increasing, 0u);
  EXPECT_EQ(report.segment_first_sample, 0u);
  EXPECT_EQ(report.segment_samples, 101u);
}

TEST(Timing, JitterIsRmsOfRegularStepsAroundMedian) {
  // Steps alternate 0.9 and 1.1 with one 1.0: median 1.0, every other deviation 0.1.
  std::vector<double> t{0.0};
  for (int i = 0; i < 10; ++i) t.push_back(t.back() + (i % 2 == 0 ? 0.9 : 1.1));
  t.push_back(t.back() + 1.0);
  const auto report = analyse_timing(t);
  EXPECT_NEAR(report.median_step_s, 1.0, 1e-12);
  EXPECT_NEAR(report.jitter_rms_s, 0.1 * std::sqrt(10.0 / 11.0), 1e-12);
  EXPECT_NEAR(report.min_step_s, 0.9, 1e-12);
  EXPECT_NEAR(report.max_step_s, 1.1, 1e-12);
}

TEST(Timing, CountsGapsAndLongestInSamplesAndSeconds) {
  auto t = uniform(100, 0.01);
  for (std::size_t i = 30; i < t.size(); ++i) t[i] += 0.02;  // 2 samples missing before index 30
  for (std::size_t i = 70; i < t.size(); ++i) t[i] += 0.05;  // 5 missing before index 70
  const auto report = analyse_timing(t);
  EXPECT_EQ(report.gaps, 2u);
  EXPECT_EQ(report.longest_gap_samples, 5u);
  EXPECT_NEAR(report.longest_gap_s, 0.05, 1e-12);
  EXPECT_EQ(report.non_increasing, 0u);
  EXPECT_EQ(report.segment_first_sample, 30u);  // [30, 70) is the longest run: 40 samples
  EXPECT_EQ(report.segment_samples, 40u);
  EXPECT_EQ(first_break(t, report.median_step_s), 29u);
}

TEST(Timing, StepJustUnderThresholdIsNotAGap) {
  auto t = uniform(20, 1.0);
  for (std::size_t i = 10; i < t.size(); ++i) t[i] += 0.49;
  EXPECT_EQ(analyse_timing(t).gaps, 0u);
  for (std::size_t i = 10; i < t.size(); ++i) t[i] += 0.02;
  EXPECT_EQ(analyse_timing(t).gaps, 1u);
}

TEST(Timing, CountsDuplicateAndBackwardSteps) {
  auto t = uniform(50, 1.0);
  for (std::size_t i = 10; i < t.size(); ++i) t[i] -= 1.0;  // t[10] repeats t[9]
  for (std::size_t i = 20; i < t.size(); ++i) t[i] -= 1.5;  // t[20] is 0.5 s before t[19]
  const auto report = analyse_timing(t);
  EXPECT_EQ(report.non_increasing, 2u);
  EXPECT_EQ(report.gaps, 0u);
  EXPECT_EQ(first_break(t, report.median_step_s), 9u);
  EXPECT_EQ(report.segment_first_sample, 20u);
  EXPECT_EQ(report.segment_samples, 30u);
  EXPECT_LT(report.min_step_s, 0.0);
}

TEST(Timing, MedianIsExactOrderStatistic) {
  // Random steps with negatives, duplicates and outliers; the median must equal the sorted middle exactly, whether
  // the steps take few values (counted) or many (radix selection: more than 256 distinct).
  std::mt19937_64 rng(11);
  for (const std::uint64_t spread : {std::uint64_t{7}, std::uint64_t{100000}})
    for (const std::size_t n : {2u, 3u, 4u, 5u, 101u, 1000u, 1001u, 4000u}) {
      std::vector<double> t{0.0};
      std::vector<double> steps;
      for (std::size_t i = 1; i < n; ++i) {
        const auto kind = rng() % 10;
        const double step = kind == 0   ? -0.25
                            : kind == 1 ? 0.0
                            : kind == 2 ? 100.0
                                        : 0.01 + 1e-9 * static_cast<double>(rng() % spread);
        t.push_back(t.back() + step);
      }
      for (std::size_t i = 0; i + 1 < n; ++i) steps.push_back(t[i + 1] - t[i]);
      std::sort(steps.begin(), steps.end());
      const std::size_t m = steps.size();
      const double expected = m % 2 == 1 ? steps[m / 2] : steps[m / 2 - 1] + (steps[m / 2] - steps[m / 2 - 1]) / 2;
      EXPECT_EQ(analyse_timing(t).median_step_s, expected) << n << " " << spread;
    }
}

TEST(Timing, ShortInputs) {
  EXPECT_EQ(analyse_timing(std::vector<double>{}).segment_samples, 0u);
  const auto one = analyse_timing(std::vector<double>{3.0});
  EXPECT_EQ(one.segment_samples, 1u);
  EXPECT_EQ(one.median_step_s, 0.0);
  EXPECT_NEAR(analyse_timing(std::vector<double>{0.0, 0.5}).median_step_s, 0.5, 1e-15);
  EXPECT_NEAR(analyse_timing(std::vector<double>{0.0, 1.0, 3.0}).median_step_s, 1.5, 1e-15);  // even count: mean
}

}  // namespace
}  // namespace imutk::io
