// The placement analysis on constructed recordings whose statistics are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imutk/stats/placement.hpp"

namespace imutk::stats {
namespace {

constexpr double kRate = 300.0;
constexpr std::size_t kSamples = 1200;  // 40 periods of a 10 Hz sinusoid

// mean + amplitude * sin(...) over whole periods: mean exact, population std amplitude / sqrt(2).
Recording sinusoid(double mean, double amplitude, double phase) {
  Recording r;
  r.rate_hz = kRate;
  r.source = "constructed";
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = static_cast<double>(i) / kRate;
    r.time_s.push_back(t);
    r.values.push_back(mean + amplitude * std::sin(2.0 * std::numbers::pi * 10.0 * t + phase));
  }
  return r;
}

double sample_std_of_sinusoid(double amplitude) {
  const auto n = static_cast<double>(kSamples);
  return amplitude / std::sqrt(2.0) * std::sqrt(n / (n - 1.0));
}

Group group(const std::string& position, const std::string& motor, double amplitude, double mean) {
  Group g;
  g.placement = position;
  g.conditions = {{"motor", motor}};
  g.name = position + (motor == "on" ? "" : " (motor " + motor + ")");
  // Six recordings with amplitudes scattered by +-10 % and means by +-0.2.
  const double scatter[6] = {-0.10, -0.06, -0.02, 0.02, 0.06, 0.10};
  for (int k = 0; k < 6; ++k)
    g.recordings.push_back(sinusoid(mean + 2.0 * scatter[k], amplitude * (1.0 + scatter[k]), 0.3 * k));
  return g;
}

PlacementSet constructed_set() {
  PlacementSet set;
  set.manifest.name = "constructed";
  set.manifest.signal_name = "angle";
  set.manifest.signal_units = "deg";
  set.manifest.factors = {{"motor", {"on", "off"}}};
  set.manifest.paired = {"motor"};
  set.groups = {group("A", "on", 1.3, 44.2), group("B", "on", 1.25, 44.4), group("E", "on", 0.6, 44.1),
                group("E", "off", 0.15, 44.4)};
  set.groups[0].published = Published{PublishedFigure{0.93, 2}, PublishedFigure{44.20, 2}};
  set.groups[1].published = Published{PublishedFigure{0.88, 2}, PublishedFigure{44.45, 2}};
  return set;
}

TEST(Analysis, GroupFiguresAreTheRecordingsAveraged) {
  const PlacementStats stats = analyse(constructed_set());
  ASSERT_EQ(stats.groups.size(), 4u);
  const GroupStats& a = stats.groups[0];
  EXPECT_EQ(a.name, "A");
  EXPECT_EQ(stats.groups[3].name, "E (motor off)");
  // Scatter is symmetric, so the mean of the stds is the nominal amplitude's and the mean of means is nominal.
  EXPECT_NEAR(a.mean_of_stds, sample_std_of_sinusoid(1.3), 1e-9);
  EXPECT_NEAR(a.mean_of_means, 44.2, 1e-9);
  double squares = 0.0;
  for (const auto& r : a.recordings) squares += r.std * r.std;
  EXPECT_NEAR(a.pooled.value, std::sqrt(squares / 6.0), 1e-12);  // equal counts: RMS of the stds
  EXPECT_EQ(a.pooled.dof, 6.0 * (kSamples - 1));
  EXPECT_LT(a.pooled.ci.lo, a.pooled.value);
  EXPECT_GT(a.pooled.ci.hi, a.pooled.value);
  // The bootstrap over six recordings is much wider than the chi-squared interval on 7194 dof.
  EXPECT_GT(a.pooled_std_bootstrap.hi - a.pooled_std_bootstrap.lo, 3.0 * (a.pooled.ci.hi - a.pooled.ci.lo));
  EXPECT_NEAR(a.recordings[0].rms_about_mean, 1.3 * 0.9 / std::sqrt(2.0), 1e-9);
  EXPECT_LT(std::abs(a.recordings[0].drift_slope), 0.02);  // a sinusoid over whole periods
  EXPECT_FALSE(a.oadev.empty());
}

TEST(Analysis, PublishedFiguresFlaggedOnlyWhenTheDataDisagree) {
  const PlacementStats stats = analyse(constructed_set());
  const GroupStats& a = stats.groups[0];
  // A: std 0.9196 vs 0.93 (off by 0.0104 > 0.005), mean 44.2000 vs 44.20.
  EXPECT_EQ(a.mismatches(), std::vector<std::string>{"std"});
  EXPECT_TRUE(a.published_mean->supported);
  EXPECT_NEAR(a.published_std->difference, sample_std_of_sinusoid(1.3) - 0.93, 1e-9);
  // B: std 0.8843 vs 0.88 (within 0.005), mean 44.40 vs 44.45 (off by 0.05).
  const GroupStats& b = stats.groups[1];
  EXPECT_EQ(b.mismatches(), std::vector<std::string>{"mean"});
  EXPECT_TRUE(b.published_std->supported);
  EXPECT_FALSE(stats.groups[2].published_std);
  EXPECT_TRUE(stats.groups[2].mismatches().empty());
}

TEST(Analysis, TestsRankingAndMotorEffect) {
  const PlacementStats stats = analyse(constructed_set());
  // One main comparison (motor on: A, B, E); E at motor off has no other placement to be compared with.
  ASSERT_EQ(stats.across.size(), 1u);
  const AcrossPlacements& across = stats.across[0];
  EXPECT_EQ(across.at, (std::vector<Condition>{{"motor", "on"}}));
  EXPECT_EQ(across.groups, (std::vector<std::string>{"A", "B", "E"}));
  EXPECT_LT(across.log_std_anova.p, 1e-6);
  EXPECT_EQ(across.log_std_anova.df1, 2.0);
  EXPECT_EQ(across.log_std_anova.df2, 15.0);
  const auto& pairwise = across.pairwise;
  const auto& ranking = across.ranking;
  ASSERT_EQ(pairwise.size(), 3u);
  // A vs B (4 % apart, 10 % scatter): not significant; both vs E: significant.
  EXPECT_FALSE(pairwise[0].significant);
  EXPECT_TRUE(pairwise[1].significant);
  EXPECT_TRUE(pairwise[2].significant);
  EXPECT_NEAR(pairwise[1].ratio, 1.3 / 0.6, 0.01 * 1.3 / 0.6);
  for (const auto& c : pairwise) EXPECT_GE(c.p_holm, c.welch.p);
  ASSERT_EQ(ranking.size(), 3u);
  EXPECT_EQ(ranking[0].group, "E");
  EXPECT_EQ(ranking[0].significantly_quieter_than, (std::vector<std::string>{"B", "A"}));
  EXPECT_EQ(ranking[1].group, "B");
  EXPECT_EQ(ranking[1].not_distinguishable_from, (std::vector<std::string>{"A"}));
  ASSERT_EQ(stats.paired.size(), 1u);
  const PairedComparison& motor = stats.paired[0];
  EXPECT_EQ(motor.placement, "E");
  EXPECT_EQ(motor.factor, "motor");
  EXPECT_EQ(motor.level_a, "on");
  EXPECT_EQ(motor.level_b, "off");
  EXPECT_TRUE(motor.std_effect.significant);
  EXPECT_NEAR(motor.std_effect.ratio, 0.6 / 0.15, 0.01 * 4.0);
  EXPECT_NEAR(motor.mean_shift.difference, -0.3, 1e-9);
}

}  // namespace
}  // namespace imutk::stats
