#include "imutk/kalman/replay_figure.hpp"

#include <gtest/gtest.h>

#include "imutk/core/error.hpp"

namespace imutk::kalman {
namespace {

ReplayResult ramp_replay(std::size_t n) {
  ReplayResult r;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    r.filtered.push_back(t + 0.5);
    r.accel_only.push_back(t + 1.0);
    r.gyro_only.push_back(t - 1.0);
    r.bias.push_back(0.01 * t);
  }
  return r;
}

std::vector<double> times(std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = 0.02 * static_cast<double>(i);
  return t;
}

TEST(ReplayFigure, LongReplaysAreThinnedAndTheErrorIsAgainstTheTruth) {
  const std::size_t n = 10001;
  const ReplayResult run = ramp_replay(n);
  std::vector<double> truth(n);
  for (std::size_t i = 0; i < n; ++i) truth[i] = static_cast<double>(i);
  const figure::Figure f = replay_figure(times(n), run, &truth);
  ASSERT_EQ(f.panels.size(), 2u);
  ASSERT_EQ(f.panels[0].series.size(), 4u);  // accelerometer, gyro, Kalman, truth
  const figure::Series& kalman = f.panels[0].series[2];
  EXPECT_LE(kalman.x.size(), 4000u);
  EXPECT_GT(kalman.x.size(), 3000u);
  EXPECT_DOUBLE_EQ(kalman.x[1], 0.02 * 3);  // every third sample of 10001
  const figure::Series& error = f.panels[1].series.at(0);
  for (double e : error.y) EXPECT_DOUBLE_EQ(e, 0.5);
}

TEST(ReplayFigure, WithoutTruthTheLowerPanelIsTheBias) {
  const std::size_t n = 100;
  const figure::Figure f = replay_figure(times(n), ramp_replay(n), nullptr);
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].series.size(), 3u);
  EXPECT_EQ(f.panels[1].series.at(0).y.size(), n);  // short replays keep every sample
  EXPECT_DOUBLE_EQ(f.panels[1].series[0].y[50], 0.5);
}

TEST(ReplayFigure, RejectsSeriesOfDifferentLengths) {
  const ReplayResult run = ramp_replay(10);
  EXPECT_THROW((void)replay_figure(times(9), run, nullptr), UsageError);
  const std::vector<double> short_truth(5, 0.0);
  EXPECT_THROW((void)replay_figure(times(10), run, &short_truth), UsageError);
  EXPECT_THROW((void)replay_figure({}, ReplayResult{}, nullptr), UsageError);
}

}  // namespace
}  // namespace imutk::kalman
