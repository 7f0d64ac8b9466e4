#include "imutk/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "imutk/core/error.hpp"
#include "imutk/sim/integrator.hpp"

namespace imutk::sim {
namespace {

PlantParameters frictionless() {
  PlantParameters p;
  p.wheel.viscous_friction = 0.0;
  p.wheel.coulomb_friction = 0.0;
  return p;
}

// The upright state matrix written out by hand from the Lagrangian in plant.hpp:
// M = [[a, c], [c, d]], a = I_pivot, c = Iw + n Jm, d = Iw + n^2 Jm; Q = [m g l theta, G i - f' nu].
Eigen::Matrix4d hand_state_matrix(const PlantParameters& p) {
  const double n = p.gear.ratio;
  const double a = p.body.inertia_about_pivot;
  const double c = p.wheel.inertia + n * p.motor.rotor_inertia;
  const double d = p.wheel.inertia + n * n * p.motor.rotor_inertia;
  const double det = a * d - c * c;
  const double mgl = p.body.mass * p.body.gravity * p.body.com_distance;
  const double G = p.motor.efficiency * p.gear.efficiency * n * p.motor.torque_constant;
  const double f = p.wheel.viscous_friction + p.wheel.coulomb_friction / p.wheel.coulomb_smoothing_speed;
  const double L = p.motor.inductance;
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0,                                   //
      d * mgl / det, 0, c * f / det, -c * G / det,  //
      -c * mgl / det, 0, -a * f / det, a * G / det,  //
      0, 0, -p.motor.back_emf_constant * n / L, -p.motor.resistance / L;
  return A;
}

TEST(Plant, LinearisationMatchesHandDerivedStateMatrix) {
  const PlantParameters p;
  const Plant plant(p);
  const Linearization lin = plant.linearize();
  const Eigen::Matrix4d expected = hand_state_matrix(p);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(lin.A(r, c), expected(r, c), 1e-12 * (1.0 + std::abs(expected(r, c)))) << r << "," << c;
  EXPECT_DOUBLE_EQ(lin.B[3], 1.0 / p.motor.inductance);
  EXPECT_DOUBLE_EQ(lin.B[0] + lin.B[1] + lin.B[2], 0.0);
}

TEST(Plant, OpenLoopHasOneUnstablePoleAtTheFreeWheelValue) {
  // Motor open (no back-emf path) and no friction: the only unstable pole is sqrt(m g l d / det).
  PlantParameters p = frictionless();
  p.motor.back_emf_constant = 0.0;
  const Plant plant(p);
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(plant.linearize().A);
  int unstable = 0;
  double pole = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (eig.eigenvalues()[k].real() > 1e-9) {
      ++unstable;
      pole = eig.eigenvalues()[k].real();
      EXPECT_NEAR(eig.eigenvalues()[k].imag(), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(unstable, 1);
  const double n = p.gear.ratio;
  const double a = p.body.inertia_about_pivot, c = p.wheel.inertia + n * p.motor.rotor_inertia,
               d = p.wheel.inertia + n * n * p.motor.rotor_inertia;
  const double expected = std::sqrt(p.body.mass * p.body.gravity * p.body.com_distance * d / (a * d - c * c));
  EXPECT_NEAR(pole, expected, 1e-9 * expected);
  EXPECT_NEAR(plant.free_wheel_unstable_pole(), expected, 1e-12 * expected);
  // With the motor connected the thesis cube still has exactly one unstable pole, a little below that value
  // (the back-emf loads the wheel), and it is the largest real eigenvalue.
  const Plant driven{PlantParameters{}};
  const Eigen::EigenSolver<Eigen::Matrix4d> eig2(driven.linearize().A);
  int unstable2 = 0;
  for (int k = 0; k < 4; ++k) unstable2 += eig2.eigenvalues()[k].real() > 1e-9 ? 1 : 0;
  EXPECT_EQ(unstable2, 1);
}

void expect_jacobian_matches_finite_differences(const Plant& plant, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = plant.size();
  for (int trial = 0; trial < 20; ++trial) {
    State x(n);
    x[kAngle] = 0.5 * normal(rng);
    x[kRate] = normal(rng);
    x[kWheelSpeed] = 20.0 * normal(rng);
    x[kCurrent] = normal(rng);
    if (n > 4) {
      x[kRotorSpeed] = plant.parameters().gear.ratio * x[kWheelSpeed] + normal(rng);
      x[kGearGap] = plant.parameters().gear.backlash * normal(rng);
    }
    const DriveInput in{3.0 * normal(rng), trial % 3 != 0};
    const Jacobian J = plant.jacobian(x, in);
    for (int c = 0; c < n; ++c) {
      const double h = 1e-6 * (1.0 + std::abs(x[c]));
      State xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      State fp(n), fm(n);
      plant.derivatives(xp.data(), in, fp.data());
      plant.derivatives(xm.data(), in, fm.data());
      const State column = (fp - fm) / (2.0 * h);
      for (int r = 0; r < n; ++r) {
        EXPECT_NEAR(J(r, c), column[r], 1e-5 * (1.0 + std::abs(column[r]))) << "d f" << r << " / d x" << c;
      }
    }
  }
}

TEST(Plant, AnalyticJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(7);
  expect_jacobian_matches_finite_differences(Plant(PlantParameters{}), rng);
  PlantParameters backlash;
  backlash.gear.backlash = 0.02;
  expect_jacobian_matches_finite_differences(Plant(backlash), rng);
}

double relative_energy_drift(const PlantParameters& p, const State& x0) {
  const Plant plant(p);
  SolverOptions tight;
  tight.relative_tolerance = 1e-12;
  tight.absolute_tolerance_scale = 1e-6;
  PlantIntegrator integrator(plant, tight);
  integrator.restart(0.0, x0, DriveInput{0.0, false}, 10.0);
  const double e0 = plant.energy(x0.data());
  double worst = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const AdvanceResult r = integrator.advance(0.1 * k);
    EXPECT_EQ(r.event, PlantEvent::none);
    worst = std::max(worst, std::abs(plant.energy(integrator.state().data()) - e0) / std::abs(e0));
  }
  EXPECT_NEAR(integrator.time(), 10.0, 1e-12);
  return worst;
}

TEST(Plant, EnergyConservedWithMotorOpenAndNoFriction) {
  // No ground: the cube swings through the bottom and back over 10 s (large angles, spinning wheel).
  PlantParameters p = frictionless();
  p.ground_contact = false;
  State x0 = Plant(p).initial_state(0.3, 0.5);
  x0[kWheelSpeed] = 40.0;
  EXPECT_LT(relative_energy_drift(p, x0), 1e-8);
  // The same with gear backlash: rotor, wheel and the contact spring exchange energy.
  p.gear.backlash = 0.01;
  p.gear.contact_damping = 0.0;
  p.gear.efficiency = 1.0;  // an efficiency below 1 takes energy out at every contact
  p.motor.efficiency = 1.0;
  State x1 = Plant(p).initial_state(0.3, 0.5);
  x1[kWheelSpeed] = 40.0;
  x1[kRotorSpeed] = 40.0 * p.gear.ratio + 3.0;
  EXPECT_LT(relative_energy_drift(p, x1), 1e-8);
}

// Classical fourth-order Runge-Kutta at a fixed step, independent of CVODE.
State rk4(const Plant& plant, State x, const DriveInput& in, double duration, int steps) {
  const double h = duration / steps;
  const int n = plant.size();
  State k1(n), k2(n), k3(n), k4(n), tmp(n);
  for (int s = 0; s < steps; ++s) {
    plant.derivatives(x.data(), in, k1.data());
    tmp = x + 0.5 * h * k1;
    plant.derivatives(tmp.data(), in, k2.data());
    tmp = x + 0.5 * h * k2;
    plant.derivatives(tmp.data(), in, k3.data());
    tmp = x + h * k3;
    plant.derivatives(tmp.data(), in, k4.data());
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// CVODE through a sequence of held voltages, each interval either held on (the closed loop's path: stop, new
// drive, no re-initialisation) or restarted (CVodeReInit at each change), against fixed-step RK4.
struct HeldSequence {
  State x_cvode, x_rk4;
  SolverStatistics statistics;
};

HeldSequence integrate_held_sequence(const Plant& plant, const SolverOptions& options, State x0,
                                     const std::vector<DriveInput>& drives, double period, bool restart_each,
                                     int rk4_steps_per_interval) {
  PlantIntegrator integrator(plant, options);
  HeldSequence out{x0, x0, {}};
  for (std::size_t k = 0; k < drives.size(); ++k) {
    const DriveInput& in = drives[k];
    const double t0 = static_cast<double>(k) * period, t1 = static_cast<double>(k + 1) * period;
    if (k == 0 || restart_each) {
      integrator.restart(t0, out.x_cvode, in, t1);
    } else {
      integrator.hold(in, t1);
    }
    const AdvanceResult r = integrator.advance(t1);
    EXPECT_EQ(r.event, PlantEvent::none);
    EXPECT_NEAR(r.time, t1, 1e-12);
    out.x_cvode = integrator.state();
    out.x_rk4 = rk4(plant, out.x_rk4, in, period, rk4_steps_per_interval);
  }
  out.statistics = integrator.statistics();
  return out;
}

TEST(Plant, CvodeAgreesWithFineStepRungeKutta) {
  // A driven, frictional, zero-order-hold trajectory: 20 control intervals of 5 ms with changing voltage.
  const Plant plant{PlantParameters{}};
  SolverOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.absolute_tolerance_scale = 1e-4;
  std::vector<DriveInput> voltages;
  for (int k = 0; k < 20; ++k) voltages.push_back({3.0 * std::sin(0.7 * k), true});
  const double scale[4] = {1.0, 1.0, 100.0, 1.0};  // rad, rad/s, rad/s (wheel spins fast), A
  for (const bool restart_each : {false, true}) {
    SCOPED_TRACE(restart_each ? "restart at every interval" : "held on across intervals");
    const HeldSequence s =
        integrate_held_sequence(plant, tight, plant.initial_state(0.05, -0.1), voltages, 0.005, restart_each, 500);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s.x_cvode[i] / scale[i], s.x_rk4[i] / scale[i], 1e-6) << "state " << i;
    }
    EXPECT_GT(std::abs(s.x_cvode[kWheelSpeed]), 0.1);  // the motor did something
    EXPECT_EQ(s.statistics.restarts, restart_each ? 20 : 1);
    EXPECT_GT(s.statistics.jacobian_evaluations, 0);
  }
}

TEST(Plant, HeldPathThroughTheBridgeOpeningAndClosingMatchesRungeKutta) {
  // The driver cuts the bridge and re-enables it: the winding equation loses and regains its back-emf term, which
  // hold() handles by a restart. Rigid gear and with backlash (rotor and wheel apart), tight tolerances.
  PlantParameters rigid;
  rigid.driver.shutdown_current = 0.0;  // the cuts are scripted here, not tripped
  PlantParameters backlash = rigid;
  backlash.gear.backlash = 0.02;
  SolverOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.absolute_tolerance_scale = 1e-4;
  tight.max_steps = 1000000;
  std::vector<DriveInput> drives;
  for (int k = 0; k < 30; ++k) drives.push_back({4.0 * std::sin(0.9 * k), !(k >= 8 && k < 14) && k != 21});
  for (const PlantParameters& p : {rigid, backlash}) {
    const Plant plant(p);
    SCOPED_TRACE(plant.has_backlash() ? "backlash" : "rigid");
    State x0 = plant.initial_state(0.03, 0.1);
    x0[kWheelSpeed] = 20.0;
    if (plant.has_backlash()) x0[kRotorSpeed] = 20.0 * p.gear.ratio;
    const HeldSequence s = integrate_held_sequence(plant, tight, x0, drives, 0.002, false, 400);
    for (int i = 0; i < plant.size(); ++i) {
      EXPECT_NEAR(s.x_cvode[i], s.x_rk4[i], 1e-6 * (1.0 + std::abs(s.x_rk4[i]))) << "state " << i;
    }
    EXPECT_EQ(s.statistics.restarts, 5);  // the start and four changes of the bridge
  }
}

TEST(Plant, ClosedLoopOptionsTrackRungeKuttaWithFewerStepsThanRestarts) {
  // 100 intervals of 1 ms with PWM-quantised voltages jumping by up to +-2.4 V (harsher than the 1 kHz LQR's
  // drive, which mostly moves by one 0.24 V quantum).
  const Plant plant{PlantParameters{}};
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> quanta(-10, 10);
  std::vector<DriveInput> voltages;
  for (int k = 0; k < 100; ++k) voltages.push_back({0.24 * quanta(rng), true});
  const SolverOptions loose = closed_loop_solver_options();
  long steps[2] = {0, 0};
  for (const bool restart_each : {false, true}) {
    SCOPED_TRACE(restart_each ? "restart at every interval" : "held on across intervals");
    const HeldSequence s =
        integrate_held_sequence(plant, loose, plant.initial_state(0.02, 0.0), voltages, 0.001, restart_each, 200);
    // After 100 intervals of an open-loop unstable plant (e-folding in 97 ms), within 1e-3 relative plus ten
    // absolute tolerances of closed_loop_solver_options (angle 1e-6 rad, rates 1e-5 and 1e-3 rad/s), one for
    // the current (1e-2 A). Measured, held on / restarted: angle 1.0e-5 / 5.8e-6 rad, rate 1.2e-5 / 3.2e-5 rad/s,
    // wheel 1.2e-3 / 3.0e-4 rad/s, current 9.6e-4 / 4.1e-3 A.
    EXPECT_NEAR(s.x_cvode[kAngle], s.x_rk4[kAngle], 1e-3 * std::abs(s.x_rk4[kAngle]) + 1e-5);
    EXPECT_NEAR(s.x_cvode[kRate], s.x_rk4[kRate], 1e-3 * std::abs(s.x_rk4[kRate]) + 1e-4);
    EXPECT_NEAR(s.x_cvode[kWheelSpeed], s.x_rk4[kWheelSpeed], 1e-3 * std::abs(s.x_rk4[kWheelSpeed]) + 1e-2);
    EXPECT_NEAR(s.x_cvode[kCurrent], s.x_rk4[kCurrent], 1e-2);
    steps[restart_each ? 1 : 0] = s.statistics.steps;
  }
  // Holding on relative to the drive response leaves no transient to re-resolve after each jump.
  RecordProperty("steps held on / restarted", std::to_string(steps[0]) + " / " + std::to_string(steps[1]));
  EXPECT_LT(steps[0], steps[1] / 2);
}

TEST(Plant, HoldOnlyWhereCvodeStopped) {
  const Plant plant{PlantParameters{}};
  PlantIntegrator integrator(plant);
  EXPECT_THROW(integrator.hold(DriveInput{1.0, true}, 0.01), UsageError);
  integrator.restart(0.0, plant.initial_state(0.01), DriveInput{1.0, true}, 0.01);
  integrator.advance(0.004);  // an output short of the stop time: CVODE may already be past it
  EXPECT_THROW(integrator.hold(DriveInput{2.0, true}, 0.02), UsageError);
  integrator.advance(0.01);
  EXPECT_NO_THROW(integrator.hold(DriveInput{2.0, true}, 0.02));
}

TEST(Plant, RootFindingStopsAtTheLieDownAngle) {
  const Plant plant{PlantParameters{}};
  PlantIntegrator integrator(plant);
  integrator.restart(0.0, plant.initial_state(0.1), DriveInput{0.0, false}, 5.0);
  const AdvanceResult r = integrator.advance(5.0);
  ASSERT_EQ(r.event, PlantEvent::lie_down);
  EXPECT_NEAR(integrator.state()[kAngle], plant.parameters().body.lie_down_angle, 1e-6);
  EXPECT_GT(r.time, 0.2);
  EXPECT_LT(r.time, 2.0);
}

TEST(Plant, RootFindingStopsAtTheShutdownCurrent) {
  // From rest, 24 V: i(t) = V/R (1 - exp(-R t / L)) while the back-emf is still negligible.
  const PlantParameters p;
  const Plant plant(p);
  PlantIntegrator integrator(plant);
  integrator.restart(0.0, plant.initial_state(0.0), DriveInput{24.0, true}, 0.01);
  const AdvanceResult r = integrator.advance(0.01);
  ASSERT_EQ(r.event, PlantEvent::overcurrent);
  const double R = p.motor.resistance, L = p.motor.inductance;
  const double expected = -L / R * std::log(1.0 - p.driver.shutdown_current * R / 24.0);
  EXPECT_NEAR(r.time, expected, 1e-3 * expected);
  EXPECT_NEAR(integrator.state()[kCurrent], p.driver.shutdown_current, 1e-4);
}

TEST(Plant, RejectsNonPhysicalParameters) {
  PlantParameters p;
  p.motor.resistance = 0.0;
  EXPECT_THROW(Plant{p}, InputError);
  PlantParameters q;
  q.body.inertia_about_pivot = q.wheel.inertia;
  EXPECT_THROW(Plant{q}, InputError);
}

}  // namespace
}  // namespace imutk::sim

namespace imutk::sim {
namespace {

TEST(PlantFile, RoundTripsAndReadsThePreviousReleasesFiles) {
  // data/plants/*.json predate schema_version: they read as version 1.
  const PlantParameters thesis = load_plant("data/plants/thesis-text.json");
  const nlohmann::json written = to_json(thesis);
  EXPECT_EQ(written["schema_version"], plant_file_schema_version);
  const PlantParameters read = plant_from_json(written, "round-trip.json");
  EXPECT_EQ(to_json(read), written);
  EXPECT_DOUBLE_EQ(read.gear.backlash, thesis.gear.backlash);
  EXPECT_DOUBLE_EQ(read.body.lie_down_angle, thesis.body.lie_down_angle);
  nlohmann::json newer = written;
  newer["schema_version"] = plant_file_schema_version + 1;
  EXPECT_THROW((void)plant_from_json(newer, "newer.json"), InputError);
}

TEST(PlantFile, UnknownKeysAreRefusedAtEveryLevelNamingTheirPath) {
  // The issue's file: a misspelt nested key once ran the default 1.35 kg and exited 0.
  const auto message = [](const char* text) {
    try {
      (void)plant_from_json(nlohmann::json::parse(text), "p.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(R"({"body": {"mass_kgs": 100}})").find("unknown key 'body.mass_kgs' (accepted here: mass_kg,"),
            std::string::npos)
      << message(R"({"body": {"mass_kgs": 100}})");
  EXPECT_NE(message(R"({"gear": {"ratio": {"valeu": 5}}})")
                .find("unknown key 'gear.ratio.valeu' (accepted here: value, unit, source)"),
            std::string::npos);
  EXPECT_NE(message(R"({"driver": {"pwm_step": 5}})").find("driver.pwm_step"), std::string::npos);
  EXPECT_NE(message(R"({"ground_contact": {"value": true, "sorce": "x"}})").find("ground_contact.sorce"),
            std::string::npos);
  EXPECT_EQ(message(R"({"body": {"mass_kg": {"value": 2, "unit": "kg", "source": "scale"}}})"), "accepted");
}

TEST(PlantFile, CrossSectionIsReadCheckedAndWritten) {
  const PlantParameters thesis = load_plant("data/plants/thesis-text.json");
  ASSERT_TRUE(thesis.body.cross_section);
  const auto top = thesis.body.cross_section->at(1.0, 1.0);  // the corner opposite the pivot
  EXPECT_NEAR(top[0], 0.0, 1e-12);
  EXPECT_NEAR(top[1], 0.17 * std::sqrt(2.0), 1e-6);
  EXPECT_EQ(plant_from_json(to_json(thesis)).body.cross_section->first, thesis.body.cross_section->first);
  EXPECT_THROW((void)plant_from_json(nlohmann::json::parse(R"({"body": {"cross_section_m": [[0, 0], [1, 1], [2, 2]]}})")),
               InputError);
  EXPECT_THROW((void)plant_from_json(nlohmann::json::parse(R"({"body": {"cross_section_m": [[0, 0], [1, 1]]}})")),
               InputError);
}

}  // namespace
}  // namespace imutk::sim
