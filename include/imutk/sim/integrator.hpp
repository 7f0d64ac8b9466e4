#pragma once
// CVODE (SUNDIALS 6.4) around a Plant: BDF with Newton iterations, dense direct linear solver, the plant's analytic
// Jacobian, and root finding for the lie-down angle and the driver's over-current threshold. Every SUNDIALS return
// flag is checked; a failure throws ComputationError naming the call and flag.
//
// The drive voltage is held between control instants (zero-order hold), so the winding equation
// L i' = v - R i - ke w has a jump in i' at every change of v, followed by a 0.28 ms transient that the wheel and
// body accelerations (linear in i) follow. Restarting CVODE at each change (CVodeReInit, order 1) and resolving
// that transient took ~5.6 steps per 1 ms control interval. Instead CVODE integrates y = x - d(t), where d is
// known in closed form (drive_response.hpp): s(t), the current an ideal R-L winding carries under the held
// voltages, on the current's row, and b T g(t), with g = s through a first-order lag T and b = d(x')/d(i), on
// the mechanical rows. Then
//   y' = f(y + d(t)) - d'(t):  u' = (-R u - ke w) / L has no v;  the accelerations see b (u + g) instead of b i,
// so the voltage jumps are absorbed exactly, and what is left of the transient in the right-hand side is smaller
// by L / (R T). The right-hand side stays continuous across a voltage change: CVODE is only stopped at control
// instants (stop time) and goes on with the new drive, about one step per interval. The change of variables is
// exact for any plant; the state handed in and out is always the physical one. A restart (CVodeReInit) is left
// for jumps of the state itself (the first start, the driver cutting the current) and for the bridge opening or
// closing, which changes the winding equation (its back-emf term) rather than the voltage.
#include <memory>
#include <string>

#include "imutk/sim/plant.hpp"

namespace imutk::sim {

struct SolverOptions {
  double relative_tolerance = 1e-6;
  // Absolute tolerances per state: angle (rad), rates (rad/s), current (A), gear gap (rad), all times this scale.
  double absolute_tolerance_scale = 1.0;
  double angle_tolerance = 1e-8;
  double rate_tolerance = 1e-6;
  double wheel_speed_tolerance = 1e-5;
  double current_tolerance = 1e-6;
  long max_steps = 100000;  // per advance() call
  int max_order = 5;  // highest BDF order (CVODE allows 1..5)
  // The lag T of the drive response subtracted from the mechanical states, in winding time constants L / R
  // (50: 14 ms for the thesis motor). Steps of a 10 s, 1 kHz LQR run with closed_loop_solver_options: 25.6 k at
  // 10, 15.4 k at 20, 10.0 k at 50 and above, one per control interval, the floor the stops set.
  double drive_lag_factor = 50.0;
  // First step after a restart as a fraction of the interval to the stop time; 0: CVODE estimates it.
  double initial_step_fraction = 0.0;
};

// Looser tolerances for Monte Carlo closed loops (still far below the sensor noise: 1e-6 rad of angle, 1e-5 rad/s
// of rate against a gyro noise of ~1e-2 rad/s per 1 kHz sample).
SolverOptions closed_loop_solver_options();

// Counters summed over every restart (CVODE resets its own at CVodeReInit).
struct SolverStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long linear_setups = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long error_test_failures = 0;
  long root_evaluations = 0;
  long restarts = 0;
  SolverStatistics& operator+=(const SolverStatistics& other);
};

enum class PlantEvent { none, lie_down, overcurrent };

struct AdvanceResult {
  double time = 0.0;
  PlantEvent event = PlantEvent::none;
};

class PlantIntegrator {
 public:
  explicit PlantIntegrator(const Plant& plant, SolverOptions options = {});
  ~PlantIntegrator();
  PlantIntegrator(const PlantIntegrator&) = delete;
  PlantIntegrator& operator=(const PlantIntegrator&) = delete;

  // (Re)starts at time t from state x with `input` held; CVODE will not step past t_stop.
  void restart(double t, const State& x, const DriveInput& input, double t_stop);
  // Holds `input` from the current time (a stop time just reached) on, until t_stop; no re-initialisation unless
  // input.enabled changes.
  void hold(const DriveInput& input, double t_stop);
  // Integrates to t_out (<= t_stop), or to an earlier lie-down / over-current event (located by root finding).
  AdvanceResult advance(double t_out);

  [[nodiscard]] const State& state() const;
  [[nodiscard]] double time() const;
  [[nodiscard]] SolverStatistics statistics() const;  // including the current restart's counters

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace imutk::sim
