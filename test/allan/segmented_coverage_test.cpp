// Issue 21: across gaps the edf is Satterthwaite's combination of the segments' own edfs (segmented.hpp), which
// takes the segments as independent. Flicker FM is correlated over any span, so this edf can be too large and the
// bounds too narrow. The study measures by how much: flicker FM (B = 1, 1 Hz) in 2^16 kept samples, cut into 5
// segments by 4 dropouts of 64 samples, against the same process recorded without gaps; OADEV at m = 512, 1024,
// 2048 (25, 12, 6 averages per segment); truth: the mean Allan variance of continuous logs. Per factor: the
// coverage of the 68.3 % bounds, the mean edf reported and the edf the spread of the estimates shows
// (2 mean^2 / variance of the Allan variance, as for a chi-squared variable). The figures go into the README.
// 200 seeds and 200 truth logs in the Release build (about 10 s); 24 and 24 under the sanitizers, where the
// assertions only check that the study runs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/segmented.hpp"
#include "imutk/synth/flicker.hpp"

#include "sanitized_build.hpp"

namespace imutk::allan {
namespace {

constexpr int seeds = test::sanitized_build ? 24 : 200, truth_logs = seeds;

constexpr std::size_t kept = std::size_t{1} << 16, dropout = 64, gaps = 4;
constexpr std::array<long, 3> factors = {512, 1024, 2048};
constexpr double nominal = 0.683;

std::vector<double> flicker(std::size_t samples, std::uint64_t seed) {
  std::vector<double> y(samples, 0.0);
  synth::add_flicker(y, 1.0, 1.0, seed, synth::default_flicker_band(1.0, kept + gaps * dropout));
  return y;
}

// The log with 4 dropouts: 5 equal segments of the recording, 64 samples lost after each of the first four.
struct Gapped {
  std::vector<double> samples;
  std::vector<std::size_t> breaks;
};

Gapped with_dropouts(const std::vector<double>& recorded) {
  Gapped log;
  const std::size_t segment = kept / (gaps + 1);
  std::size_t at = 0;
  for (std::size_t s = 0; s <= gaps; ++s) {
    const std::size_t length = s < gaps ? segment : kept - gaps * segment;
    if (s > 0) log.breaks.push_back(log.samples.size());
    log.samples.insert(log.samples.end(), recorded.begin() + static_cast<std::ptrdiff_t>(at),
                       recorded.begin() + static_cast<std::ptrdiff_t>(at + length));
    at += length + dropout;
  }
  return log;
}

struct Tally {
  int covered = 0;
  int flicker_read = 0;  // points whose noise was identified as flicker FM (alpha = -1)
  double edf = 0.0, variance = 0.0, variance_squared = 0.0;
  void add(const AllanPoint& p, double truth) {
    covered += p.lo <= truth && truth <= p.hi;
    flicker_read += p.alpha == -1;
    edf += p.edf / seeds;
    const double v = p.dev * p.dev;
    variance += v / seeds;
    variance_squared += v * v / seeds;
  }
  [[nodiscard]] double coverage() const { return static_cast<double>(covered) / seeds; }
  [[nodiscard]] double observed_edf() const { return 2.0 * variance * variance / (variance_squared - variance * variance); }
};

TEST(SegmentedCoverage, FlickerFmAcrossFiveSegments) {
  const DeviationOptions options{nominal, true, NoiseIdRule::monotone};
  std::array<double, 3> truth{};
  for (int s = 0; s < truth_logs; ++s) {
    const AllanCurve c = compute(flicker(kept, 700000 + static_cast<std::uint64_t>(s)), 1.0, DataType::rate,
                                 Deviation::oadev, factors, {nominal, false, NoiseIdRule::monotone});
    ASSERT_EQ(c.points.size(), factors.size());
    for (std::size_t i = 0; i < factors.size(); ++i) truth[i] += c.points[i].dev * c.points[i].dev / truth_logs;
  }
  std::array<Tally, 3> gapped{}, continuous{};
  for (int s = 0; s < seeds; ++s) {
    const std::vector<double> recorded = flicker(kept + gaps * dropout, 800000 + static_cast<std::uint64_t>(s));
    const Gapped log = with_dropouts(recorded);
    ASSERT_EQ(log.samples.size(), kept);
    const AllanCurve across =
        compute_segmented(log.samples, log.breaks, 1.0, DataType::rate, Deviation::oadev, factors, options);
    const AllanCurve whole = compute(std::span<const double>(recorded.data(), kept), 1.0, DataType::rate,
                                     Deviation::oadev, factors, options);
    ASSERT_EQ(across.points.size(), factors.size());
    ASSERT_EQ(whole.points.size(), factors.size());
    for (std::size_t i = 0; i < factors.size(); ++i) {
      gapped[i].add(across.points[i], std::sqrt(truth[i]));
      continuous[i].add(whole.points[i], std::sqrt(truth[i]));
    }
  }
  for (std::size_t i = 0; i < factors.size(); ++i) {
    std::printf("m=%ld: across 4 gaps coverage %.3f, edf reported %.1f, observed %.1f, read as flicker %d; without "
                "gaps coverage %.3f, edf reported %.1f, observed %.1f, read as flicker %d (%d seeds)\n",
                factors[i], gapped[i].coverage(), gapped[i].edf, gapped[i].observed_edf(), gapped[i].flicker_read,
                continuous[i].coverage(), continuous[i].edf, continuous[i].observed_edf(), continuous[i].flicker_read,
                seeds);
    RecordProperty("m=" + std::to_string(factors[i]) + " coverage across gaps / without",
                   std::to_string(gapped[i].coverage()) + " / " + std::to_string(continuous[i].coverage()));
  }
  if (!test::sanitized_build) {
    // What the README states. The pooled variance is unbiased across the gaps (its mean is the truth within three
    // standard errors of the two means, from the spread observed), and the 68.3 % bounds keep their coverage
    // within three binomial standard errors (9.9 %), although the edf reported exceeds the observed one at the
    // longest factors (the segments of flicker FM are correlated, the combination takes them as independent).
    const double band = 3.0 * std::sqrt(nominal * (1.0 - nominal) / seeds);
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const double standard_error = std::sqrt(2.0 / (gapped[i].observed_edf() * seeds) +
                                              2.0 / (continuous[i].observed_edf() * truth_logs));
      EXPECT_NEAR(gapped[i].variance / truth[i], 1.0, 3.0 * standard_error) << "m = " << factors[i];
      EXPECT_GE(gapped[i].coverage(), nominal - band) << "m = " << factors[i];
    }
  }
}

}  // namespace
}  // namespace imutk::allan
