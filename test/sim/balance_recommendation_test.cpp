// The recommendation on the predicted balance: the ranking rule (runs up, then RMS tilt while up, or time to fall
// when none stayed up), the paired bootstrap's probability of being best, and which placements it cannot separate.
#include <gtest/gtest.h>

#include <random>

#include "imutk/core/error.hpp"
#include "imutk/sim/balance_recommendation.hpp"

namespace {

using imutk::sim::BalancePrediction;
using imutk::sim::GroupPrediction;
using imutk::sim::RunOutcome;

// A placement whose runs fall after time_to_fall (+- jitter) or stay up with RMS tilt rms (+- jitter).
GroupPrediction placement(const std::string& name, int runs, double up_share, double time_to_fall, double rms,
                          double jitter, std::uint64_t seed) {
  GroupPrediction g;
  g.scenario.group = {name, "", {}};
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int r = 0; r < runs; ++r) {
    const bool up = r < static_cast<int>(up_share * runs + 0.5);
    g.outcomes.push_back({up, up ? 10.0 : time_to_fall + u(engine), rms + u(engine)});
  }
  g.runs = runs;
  return g;
}

imutk::stats::PlacementStats study(const std::vector<std::string>& names) {
  imutk::stats::PlacementStats stats;
  stats.confidence = 0.95;
  imutk::stats::AcrossPlacements across;
  across.groups = names;
  stats.across.push_back(across);
  return stats;
}

double probability(const imutk::stats::Recommendation& r, const std::string& group) {
  for (const auto& c : r.candidates)
    if (c.group == group) return c.probability_best;
  ADD_FAILURE() << group;
  return -1.0;
}

TEST(BalanceRecommendation, WhenEveryPlacementFallsTheTimeToFallRanksAndTheNoisyOneIsRecommendedAgainst) {
  BalancePrediction p;
  p.options.runs = 40;
  p.groups = {placement("quiet", 40, 0.0, 2.0, 0.5, 0.3, 1), placement("also-quiet", 40, 0.0, 1.98, 0.5, 0.3, 2),
              placement("noisy", 40, 0.0, 0.6, 0.5, 0.3, 3)};
  const auto r = imutk::sim::recommend_balance(p, study({"quiet", "also-quiet", "noisy"}));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].candidates.size(), 3u);
  EXPECT_EQ(r[0].criterion_key, "balance");
  EXPECT_EQ(r[0].candidates.back().group, "noisy");
  EXPECT_EQ(probability(r[0], "noisy"), 0.0);
  EXPECT_NEAR(probability(r[0], "quiet") + probability(r[0], "also-quiet"), 1.0, 1e-12);
  // The two quiet ones overlap: not told apart; the noisy one is.
  const std::string other = r[0].candidates.front().group == "quiet" ? "also-quiet" : "quiet";
  EXPECT_EQ(r[0].indistinguishable, std::vector<std::string>{other});
  EXPECT_NE(r[0].candidates.back().summary.find("fell in all 40 runs"), std::string::npos);
  EXPECT_EQ(r[0].candidates.back().value, 0.0);
}

TEST(BalanceRecommendation, RunsUpComeFirstThenRmsTiltOfTheRunsThatStayedUp) {
  BalancePrediction p;
  p.options.runs = 50;
  // Steady tilts a little larger but every run up beats smooth tilts with a fifth of the runs falling.
  p.groups = {placement("smooth-but-falls", 50, 0.8, 3.0, 0.2, 0.01, 1), placement("steady", 50, 1.0, 0.0, 0.4, 0.01, 2),
              placement("steady-smoother", 50, 1.0, 0.0, 0.3, 0.01, 3)};
  const auto r = imutk::sim::recommend_balance(p, study({"smooth-but-falls", "steady", "steady-smoother"}));
  ASSERT_EQ(r[0].candidates.size(), 3u);
  EXPECT_EQ(r[0].candidates[0].group, "steady-smoother");
  EXPECT_EQ(r[0].candidates[1].group, "steady");
  EXPECT_EQ(r[0].candidates[2].group, "smooth-but-falls");
  EXPECT_GT(r[0].candidates[0].probability_best, 0.99);
  EXPECT_TRUE(r[0].indistinguishable.empty());
  EXPECT_DOUBLE_EQ(r[0].candidates[2].value, 0.8);
}

TEST(BalanceRecommendation, APlacementThatWasNotSimulatedIsAUsageError) {
  BalancePrediction p;
  p.groups = {placement("a", 10, 0.0, 1.0, 0.5, 0.1, 1)};
  EXPECT_THROW(imutk::sim::recommend_balance(p, study({"a", "b"})), imutk::UsageError);
}

}  // namespace
