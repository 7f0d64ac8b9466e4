// The Allan family across gaps (issue 21): one segment is today's curve bit for bit; several are pooled by their
// terms with no difference across a gap; Satterthwaite's edf; and the bounds cover the truth as often as they say.
#include "imutk/allan/segmented.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <random>
#include <vector>

#include "imutk/allan/batch.hpp"
#include "imutk/allan/confidence.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

std::vector<double> white(std::size_t n, double offset, std::mt19937_64& engine) {
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> v(n);
  for (auto& x : v) x = offset + noise(engine);
  return v;
}

// Rate samples of several segments, one after the other, with the breaks between them.
struct Gapped {
  std::vector<double> samples;
  std::vector<std::size_t> breaks;
  std::vector<std::vector<double>> phases;  // each segment integrated alone
};

Gapped gapped(const std::vector<std::size_t>& lengths, const std::vector<double>& offsets, std::mt19937_64& engine) {
  Gapped g;
  for (std::size_t s = 0; s < lengths.size(); ++s) {
    if (s > 0) g.breaks.push_back(g.samples.size());
    const auto part = white(lengths[s], offsets[s], engine);
    g.samples.insert(g.samples.end(), part.begin(), part.end());
    g.phases.push_back(rate_to_phase(part, 100.0));
  }
  return g;
}

std::vector<AllanCurve> batch(const Gapped& g, Deviation deviation, bool with_breaks) {
  ChannelInput channel{"gx", "deg/s", g.samples, 100.0, DataType::rate};
  if (with_breaks) channel.breaks = g.breaks;
  BatchOptions options;
  options.deviations = {deviation};
  options.threads = 1;
  return compute_all({channel}, options);
}

TEST(Segmented, ALogWithoutGapsGivesTodaysCurveBitForBit) {
  std::mt19937_64 engine(7);
  const auto rate = white(5000, 2.0, engine);
  const auto phase = rate_to_phase(rate, 100.0);
  const std::vector<long> factors = {1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048};
  for (const Deviation d : {Deviation::adev, Deviation::oadev, Deviation::mdev, Deviation::hdev, Deviation::totdev}) {
    const std::span<const double> one[] = {phase};
    const AllanCurve segmented = compute_segmented(one, 100.0, DataType::rate, d, factors);
    const AllanCurve today = compute_from_phase(phase, 100.0, DataType::rate, d, factors);
    ASSERT_EQ(segmented.points.size(), today.points.size());
    for (std::size_t j = 0; j < today.points.size(); ++j) {
      EXPECT_EQ(segmented.points[j].dev, today.points[j].dev);
      EXPECT_EQ(segmented.points[j].lo, today.points[j].lo);
      EXPECT_EQ(segmented.points[j].edf, today.points[j].edf);
    }
  }
}

// The differences across a gap are skipped: a rate offset that changes across the gap (a bias step while the
// logger was down) does not reach the curve, whereas the same samples read as one run show it at every tau.
TEST(Segmented, NoDifferenceStraddlesAGap) {
  std::mt19937_64 engine(11);
  const Gapped g = gapped({4000, 3000, 5000}, {0.0, 50.0, -20.0}, engine);
  for (const Deviation d : {Deviation::adev, Deviation::oadev, Deviation::mdev, Deviation::ohdev, Deviation::totdev}) {
    const AllanCurve across = batch(g, d, true).front();
    const AllanCurve naive = batch(g, d, false).front();
    ASSERT_FALSE(across.points.empty());
    for (const AllanPoint& p : across.points) {
      if (p.m > 64) break;
      // White noise of unit variance: sigma^2(tau) = 1/m (MDEV: 1/(2m) from m = 2 on); well inside 30 %.
      const double truth = d == Deviation::mdev && p.m > 1 ? std::sqrt(0.5 / static_cast<double>(p.m))
                                                           : std::sqrt(1.0 / static_cast<double>(p.m));
      EXPECT_NEAR(p.dev / truth, 1.0, 0.3) << to_string(d) << " m = " << p.m;
    }
    EXPECT_GT(naive.points.back().dev, 5.0 * across.points.back().dev) << to_string(d);
  }
}

// The pooled variance and term count are the segments' own, summed; the edf is Satterthwaite's.
TEST(Segmented, PoolsTheSegmentsSumsAndCountsOnlyTermsUsed) {
  std::mt19937_64 engine(5);
  const Gapped g = gapped({2000, 2000, 40}, {0.0, 1.0, 2.0}, engine);
  const std::vector<long> factors = {1, 4, 16, 32};
  std::vector<std::span<const double>> parts(g.phases.begin(), g.phases.end());
  const AllanCurve curve = compute_segmented(parts, 100.0, DataType::rate, Deviation::oadev, factors);
  ASSERT_EQ(curve.points.size(), factors.size());
  for (const AllanPoint& p : curve.points) {
    double weighted = 0.0;
    long n = 0;
    for (const auto& phase : g.phases) {
      if (p.m > max_averaging_factor(Deviation::oadev, phase.size())) continue;  // the 40-sample one above m = 20
      const VarianceAtTau v = oadev_kernel(phase, p.m, 0.01);
      weighted += v.variance * static_cast<double>(v.n);
      n += v.n;
    }
    EXPECT_EQ(p.n, n) << "m = " << p.m;
    EXPECT_NEAR(p.dev, std::sqrt(weighted / static_cast<double>(n)), 1e-12 * p.dev);
    // Two equal segments (and a short one at small m): nu = 1 / sum (w_s^2 / nu_s).
    double inverse = 0.0;
    for (const auto& phase : g.phases) {
      if (p.m > max_averaging_factor(Deviation::oadev, phase.size())) continue;
      const double w = static_cast<double>(oadev_kernel(phase, p.m, 0.01).n) / static_cast<double>(n);
      inverse += w * w / equivalent_dof(Deviation::oadev, p.alpha, p.m, phase.size());
    }
    EXPECT_NEAR(p.edf, 1.0 / inverse, 1e-9 * p.edf) << "m = " << p.m;
    if (p.m == 32) {  // only the two long segments: twice the edf of one, since they weigh alike
      EXPECT_NEAR(p.edf, 2.0 * equivalent_dof(Deviation::oadev, p.alpha, 32, 2001), 1e-9 * p.edf);
    }
  }
  EXPECT_EQ(curve.points[2].n, 2 * (2001 - 2 * 16) + (41 - 2 * 16));  // the 40-sample segment adds 9 at m = 16
  EXPECT_EQ(curve.points[3].n, 2 * (2001 - 2 * 32));                   // and none at m = 32
}

// The edf is honest: over 1000 logs of white FM with four gaps, the 68.3 % OADEV bounds hold the true deviation
// 1/sqrt(m) about 68 % of the time. The band is 0.07: 4.7 binomial standard errors (1.5 %), less the few per cent
// by which the one-segment bounds themselves over-cover here (0.66-0.71 at these factors on one 5490-sample log).
TEST(Segmented, BoundsCoverTheTruthAsOftenAsTheyClaim) {
  std::mt19937_64 engine(2024);
  const std::vector<long> factors = {1, 4, 16, 32};
  std::vector<int> covered(factors.size(), 0);
  constexpr int logs = 1000;
  for (int run = 0; run < logs; ++run) {
    const Gapped g = gapped({1500, 300, 2500, 90, 1100}, {0.0, 3.0, -1.0, 4.0, 0.5}, engine);
    std::vector<std::span<const double>> parts(g.phases.begin(), g.phases.end());
    const AllanCurve curve = compute_segmented(parts, 100.0, DataType::rate, Deviation::oadev, factors);
    for (std::size_t j = 0; j < factors.size(); ++j) {
      const AllanPoint& p = curve.points[j];
      const double truth = std::sqrt(1.0 / static_cast<double>(p.m));
      covered[j] += p.lo <= truth && truth <= p.hi ? 1 : 0;
    }
  }
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const double share = covered[j] / static_cast<double>(logs);
    RecordProperty("coverage_m" + std::to_string(factors[j]), std::to_string(share));
    std::printf("coverage at m = %ld: %.3f\n", factors[j], share);
    EXPECT_NEAR(share, 0.683, 0.07) << "m = " << factors[j];
  }
}

TEST(Segmented, TheLongestSegmentBoundsTheFactorsAndMustBeLongEnough) {
  std::mt19937_64 engine(3);
  const Gapped g = gapped({100, 1000, 50}, {0.0, 0.0, 0.0}, engine);
  const AllanCurve curve = batch(g, Deviation::oadev, true).front();
  EXPECT_EQ(curve.points.back().m, 256);  // octave factors up to (1001 - 1) / 2 = 500
  const std::vector<double> tiny = {0.0, 1.0};
  const std::span<const double> parts[] = {tiny, tiny};
  const std::vector<long> one = {1};
  EXPECT_THROW((void)compute_segmented(parts, 100.0, DataType::rate, Deviation::oadev, one), InputError);
}

}  // namespace
}  // namespace imutk::allan
