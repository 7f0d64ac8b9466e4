#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imutk/core/error.hpp"
#include "imutk/sim/controller.hpp"
#include "imutk/sim/loop_analysis.hpp"
#include "imutk/sim/lqr.hpp"
#include "imutk/sim/sensors.hpp"

namespace imutk::sim {
namespace {

TEST(Discretize, ScalarFirstOrderLagIsExact) {
  // x' = -2 x + 3 u: Ad = e^{-2T}, Bd = 3 (1 - e^{-2T}) / 2.
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, -2.0), B = Eigen::MatrixXd::Constant(1, 1, 3.0);
  const DiscreteModel d = discretize(A, B, 0.1);
  EXPECT_NEAR(d.A(0, 0), std::exp(-0.2), 1e-14);
  EXPECT_NEAR(d.B(0, 0), 1.5 * (1.0 - std::exp(-0.2)), 1e-14);
}

TEST(Discretize, DelayAugmentationShiftsTheInput) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, 0.5), B = Eigen::MatrixXd::Constant(1, 1, 2.0);
  const DiscreteModel d = with_input_delay(DiscreteModel{A, B, 0.01}, 2);
  ASSERT_EQ(d.A.rows(), 3);
  Eigen::Vector3d z(1.0, 0.0, 0.0);
  z = d.A * z + d.B * 1.0;  // u enters the newest slot; plant untouched
  EXPECT_DOUBLE_EQ(z[0], 0.5);
  z = d.A * z;  // moves to the oldest slot
  EXPECT_DOUBLE_EQ(z[0], 0.25);
  z = d.A * z;  // now it drives the plant: two samples later
  EXPECT_DOUBLE_EQ(z[0], 0.125 + 2.0);
}

TEST(Dare, ScalarSolutionMatchesTheQuadraticFormula) {
  // X = a^2 X - a^2 b^2 X^2 / (r + b^2 X) + q  <=>  b^2 X^2 + (r - a^2 r - q b^2) X - q r = 0.
  const double a = 1.2, b = 0.5, q = 2.0, r = 0.3;
  const RiccatiSolution s = solve_dare(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                                       Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
  const double B2 = b * b, C = r - a * a * r - q * b * b;
  const double expected = (-C + std::sqrt(C * C + 4.0 * B2 * q * r)) / (2.0 * B2);
  EXPECT_NEAR(s.X(0, 0), expected, 1e-12 * expected);
  EXPECT_LT(s.residual, 1e-12);
}

TEST(Lqr, DesignForTheCubeIsStableWithSmallResidual) {
  const Plant plant{PlantParameters{}};
  const Linearization lin = plant.linearize();
  const DiscreteModel model = with_input_delay(discretize(lin.A, lin.B, 1e-3), 1);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(5, 5);
  Q(4, 4) = 0.0;
  const LqrDesign design = design_lqr(model, Q, Eigen::MatrixXd::Identity(1, 1));
  EXPECT_LT(design.riccati.residual, 1e-9);
  EXPECT_LT(design.closed_loop_spectral_radius, 1.0);
  // The open loop is unstable: the design had something to do.
  EXPECT_GT(model.A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(LoopAnalysis, ThesisLoopIsUnstableAtAnyProportionalGain) {
  const Plant plant{PlantParameters{}};
  const LoopAnalysis a = analyse_loop(plant, thesis_controller(), {});
  EXPECT_FALSE(a.stable);
  EXPECT_GT(a.spectral_radius, 1.0);
  EXPECT_TRUE(a.stable_gain_intervals.empty());
  EXPECT_GT(a.error_doubling_time, 0.0);
  EXPECT_NEAR(a.effective_delay, 0.03, 1e-12);
  EXPECT_NEAR(a.saturation_angle_deg, 24.0 / 2.8, 1e-12);
  EXPECT_NEAR(a.shutdown_voltage, 5.0 * 1.16, 1e-12);
  EXPECT_NEAR(a.open_loop_unstable_pole, plant.linearize().A.eigenvalues().real().maxCoeff(), 1e-12);
}

TEST(LoopAnalysis, LqrAtOneKilohertzHasGainMarginOnBothSides) {
  const Plant plant{PlantParameters{}};
  const ControllerSpec lqr = lqr_controller(plant, 1000.0);
  const LoopAnalysis a = analyse_loop(plant, lqr, {});
  EXPECT_TRUE(a.stable);
  ASSERT_TRUE(a.gain_margin_up.has_value());
  EXPECT_GT(*a.gain_margin_up, 1.5);
  EXPECT_LT(*a.gain_margin_down, 1.0);
  // The margins are where the spectral radius crosses 1.
  auto radius = [&](double g) {
    return closed_loop_matrix(plant, lqr, {}, g).eigenvalues().cwiseAbs().maxCoeff();
  };
  EXPECT_LT(radius(*a.gain_margin_up * 0.99), 1.0);
  EXPECT_GT(radius(*a.gain_margin_up * 1.01), 1.0);
}

TEST(Controller, OneSampleDelayAppliesThePreviousCommand) {
  Controller c(thesis_controller());
  EXPECT_DOUBLE_EQ(c.step({1.0, 0.0, 0.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(c.last_command(), 2.8);
  EXPECT_DOUBLE_EQ(c.step({20.0, 0.0, 0.0, 0.0}), 2.8);
  EXPECT_DOUBLE_EQ(c.last_command(), 24.0);  // clamped
  EXPECT_DOUBLE_EQ(c.step({0.0, 0.0, 0.0, 0.0}), 24.0);
  EXPECT_THROW(controller_kind("bang-bang"), UsageError);
}

TEST(Sensors, GaussMarkovStandInMatchesTheBiasInstabilityFloor) {
  // Peak Allan deviation of a unit Gauss-Markov process: 0.61736 at tau = 1.8926 T (dense grid of IEEE 952's
  // formula); the flicker floor is sqrt(2 ln 2 / pi) B.
  EXPECT_NEAR(gauss_markov_sigma_for_bias_instability(1.0), std::sqrt(2.0 * std::log(2.0) / std::numbers::pi) / 0.6173643,
              1e-6);
}

TEST(Sensors, WhiteGyroNoiseAndQuantisation) {
  SensorNoise n;
  n.gyro = GyroNoise{0.01, 0.0, 0.0, 0.0, 0.0, 1.0 / 131.0};
  n.rate_hz = 1000.0;
  ImuSimulator imu(n, 42);
  double sum = 0.0, sum2 = 0.0;
  const int count = 200000;
  for (int k = 0; k < count; ++k) {
    const ImuSample s = imu.sample(0.0, 0.0, 0.0);
    const double counts = s.gyro_rate_dps * 131.0;
    ASSERT_NEAR(counts, std::round(counts), 1e-9);
    sum += s.gyro_rate_dps;
    sum2 += s.gyro_rate_dps * s.gyro_rate_dps;
  }
  const double std = std::sqrt(sum2 / count - (sum / count) * (sum / count));
  // N sqrt(fs) = 0.316 deg/s per sample, plus the quantisation's LSB^2 / 12.
  const double expected = std::sqrt(0.01 * 0.01 * 1000.0 + std::pow(1.0 / 131.0, 2) / 12.0);
  EXPECT_NEAR(std, expected, 0.01 * expected);
}

TEST(Sensors, FitInRadiansIsConvertedToDegrees) {
  noise::NoiseModel fit;
  fit.channel = "gx";
  fit.units = "rad/s";
  fit.set(noise::Term::N, {noise::Estimate{1e-4, 0.0, ""}});
  fit.set(noise::Term::K, {noise::Estimate{2e-5, 0.0, ""}});
  const GyroNoise g = gyro_noise_from_fit(fit);
  EXPECT_NEAR(g.white_density, 1e-4 * 180.0 / std::numbers::pi, 1e-15);
  EXPECT_NEAR(g.rate_random_walk, 2e-5 * 180.0 / std::numbers::pi, 1e-15);
  EXPECT_EQ(g.bias_instability, 0.0);
  fit.erase(noise::Term::N);
  EXPECT_THROW(gyro_noise_from_fit(fit), InputError);
}

}  // namespace
}  // namespace imutk::sim
