#include "imutk/sim/drive_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "imutk/core/error.hpp"

namespace imutk::sim {
namespace {

// The thesis motor: R = 1.16 ohm, L = 0.329 mH; lag 50 L / R.
constexpr double kWindingRate = 1.16 / 0.329e-3;
constexpr double kLag = 50.0 / kWindingRate;

TEST(DriveResponse, ValuesSatisfyTheWindingAndLagEquations) {
  DriveResponse d(kWindingRate, kLag);
  d.restart(0.0, 0.3, 2.0);
  for (double t : {1e-5, 2e-4, 7e-4, 3e-3}) {
    const DriveResponse::Value v = d.at(t);
    EXPECT_NEAR(v.current_rate, kWindingRate * (2.0 - v.current), 1e-9 * std::abs(v.current_rate));
    const double h = 1e-7;
    const DriveResponse::Value up = d.at(t + h), down = d.at(t - h);
    EXPECT_NEAR((up.current - down.current) / (2 * h), v.current_rate, 1e-5 * std::abs(v.current_rate) + 1e-6);
    EXPECT_NEAR((up.lagged - down.lagged) / (2 * h), v.lagged_rate, 1e-5 * std::abs(v.lagged_rate) + 1e-6);
  }
  EXPECT_NEAR(d.at(0.0).current, 0.3, 1e-15);
  EXPECT_NEAR(d.at(0.0).lagged, 0.3, 1e-15);
  EXPECT_NEAR(d.at(1.0).current, 2.0, 1e-12);  // settled at v / R
  EXPECT_NEAR(d.at(1.0).lagged, 2.0, 1e-12);
}

TEST(DriveResponse, HoldIsContinuousAndMatchesStepwiseIntegration) {
  // Ten 1 ms segments with jumping targets against RK4 of s' = (target - s) R/L, g' = (s - g) / T.
  DriveResponse d(kWindingRate, kLag);
  d.restart(0.0, 0.0, 0.0);
  double s = 0.0, g = 0.0;
  const double period = 1e-3;
  for (int k = 0; k < 10; ++k) {
    const double t = k * period, target = 0.2 * ((k * 7) % 5 - 2);
    const DriveResponse::Value before = d.at(t);
    d.hold(t, target);
    const DriveResponse::Value after = d.at(t);
    EXPECT_NEAR(after.current, before.current, 1e-15);
    EXPECT_NEAR(after.lagged, before.lagged, 1e-15);
    const int steps = 1000;
    const double h = period / steps;
    auto rate = [&](double si, double gi, double& ds, double& dg) {
      ds = kWindingRate * (target - si);
      dg = (si - gi) / kLag;
    };
    for (int i = 0; i < steps; ++i) {
      double s1, g1, s2, g2, s3, g3, s4, g4;
      rate(s, g, s1, g1);
      rate(s + 0.5 * h * s1, g + 0.5 * h * g1, s2, g2);
      rate(s + 0.5 * h * s2, g + 0.5 * h * g2, s3, g3);
      rate(s + h * s3, g + h * g3, s4, g4);
      s += h / 6 * (s1 + 2 * s2 + 2 * s3 + s4);
      g += h / 6 * (g1 + 2 * g2 + 2 * g3 + g4);
    }
    EXPECT_NEAR(d.at(t + period).current, s, 1e-10) << "segment " << k;
    EXPECT_NEAR(d.at(t + period).lagged, g, 1e-10) << "segment " << k;
  }
}

TEST(DriveResponse, RejectsALagEqualToTheWindingTimeConstant) {
  EXPECT_THROW(DriveResponse(kWindingRate, 1.0 / kWindingRate), UsageError);
  EXPECT_THROW(DriveResponse(0.0, kLag), UsageError);
  EXPECT_THROW(DriveResponse(kWindingRate, 0.0), UsageError);
}

}  // namespace
}  // namespace imutk::sim
