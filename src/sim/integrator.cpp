#include "imutk/sim/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "imutk/core/error.hpp"
#include "imutk/sim/drive_response.hpp"

namespace imutk::sim {
namespace {

// The SUNDIALS discipline of its own examples: every call's flag checked, named in the error.
void check(int flag, const char* call, const std::string& detail = "") {
  if (flag >= 0) return;
  char* name = CVodeGetReturnFlagName(flag);
  std::string message = std::string(call) + " failed with " + (name ? name : std::to_string(flag));
  std::free(name);
  if (!detail.empty()) message += ": " + detail;
  throw ComputationError(message);
}

template <typename T>
T* check_pointer(T* pointer, const char* call) {
  if (pointer == nullptr) throw ComputationError(std::string(call) + " returned NULL (out of memory?)");
  return pointer;
}

}  // namespace

SolverOptions closed_loop_solver_options() {
  SolverOptions o;
  // 1e-4 costs no more steps than 1e-3 here (one per control interval either way) and takes the bias of a run's
  // RMS current against a 1e-9 run from +0.23 % to +0.10 % (16 seeds, 1 kHz LQR).
  o.relative_tolerance = 1e-4;
  o.angle_tolerance = 1e-6;
  o.rate_tolerance = 1e-5;
  o.wheel_speed_tolerance = 1e-3;
  o.current_tolerance = 1e-2;
  o.initial_step_fraction = 0.05;
  return o;
}

SolverStatistics& SolverStatistics::operator+=(const SolverStatistics& o) {
  steps += o.steps;
  rhs_evaluations += o.rhs_evaluations;
  jacobian_evaluations += o.jacobian_evaluations;
  linear_setups += o.linear_setups;
  nonlinear_iterations += o.nonlinear_iterations;
  nonlinear_convergence_failures += o.nonlinear_convergence_failures;
  error_test_failures += o.error_test_failures;
  root_evaluations += o.root_evaluations;
  restarts += o.restarts;
  return *this;
}

struct PlantIntegrator::Impl {
  const Plant& plant;
  SolverOptions options;
  DriveInput input;
  SUNContext context = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  State x;
  double t = 0.0;
  bool initialised = false;
  double t_stop = 0.0;
  bool at_stop = false;  // the last advance ended at the stop time (or nothing was integrated since a restart)
  DriveResponse response;
  // d(state')/d(current) off the current's own row: how the current drives the mechanical states (constant: the
  // motor torque is linear in the current).
  double current_coupling[kMaxStates] = {};
  SolverStatistics finished;  // counters of restarts already closed
  std::string last_error;     // CVODE's own message for the exception text

  Impl(const Plant& p, SolverOptions o)
      : plant(p),
        options(o),
        response(p.parameters().motor.resistance / p.parameters().motor.inductance,
                 o.drive_lag_factor * p.parameters().motor.inductance / p.parameters().motor.resistance) {
    const Jacobian j = plant.jacobian(plant.initial_state(0.0), DriveInput{});
    for (int r = 0; r < plant.size(); ++r) current_coupling[r] = r == kCurrent ? 0.0 : j(r, kCurrent);
  }

  // The bridge open applies no voltage (Plant::derivatives: the current decays through R and L alone).
  double target_current(const DriveInput& drive) const {
    return drive.enabled ? drive.voltage / plant.parameters().motor.resistance : 0.0;
  }

  // x = y + d(t): the current gets s, each mechanical state b T g.
  void physical(const DriveResponse::Value& d, const double* solver_state, double* out) const {
    for (int r = 0; r < plant.size(); ++r) out[r] = solver_state[r] + current_coupling[r] * response.lag() * d.lagged;
    out[kCurrent] += d.current;
  }

  void physical(double time, const double* solver_state, double* out) const {
    physical(response.at(time), solver_state, out);
  }

  ~Impl() {
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (abstol) N_VDestroy(abstol);
    if (y) N_VDestroy(y);
    if (cvode) CVodeFree(&cvode);
    if (context) SUNContext_Free(&context);
  }

  // y' = f(y + d(t)) - d'(t).
  static int rhs(sunrealtype time, N_Vector yv, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    const DriveResponse::Value d = self->response.at(time);
    double x_now[kMaxStates];
    self->physical(d, N_VGetArrayPointer(yv), x_now);
    double* dx = N_VGetArrayPointer(ydot);
    self->plant.derivatives(x_now, self->input, dx);
    const double lag_rate = self->response.lag() * d.lagged_rate;
    for (int r = 0; r < self->plant.size(); ++r) dx[r] -= self->current_coupling[r] * lag_rate;
    dx[kCurrent] -= d.current_rate;
    return 0;
  }

  // d(t) does not depend on the state, so dy'/dy is the plant's Jacobian at the physical state.
  static int jacobian(sunrealtype time, N_Vector yv, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector,
                      N_Vector) {
    auto* self = static_cast<Impl*>(user);
    double x_now[kMaxStates];
    self->physical(time, N_VGetArrayPointer(yv), x_now);
    self->plant.jacobian(x_now, self->input, SUNDenseMatrix_Data(J),
                         static_cast<int>(SUNDenseMatrix_LData(J) / SUNDenseMatrix_Columns(J)));
    return 0;
  }

  // g0: reaching +lie-down angle, g1: reaching -lie-down angle, g2: |i| reaching the shutdown current.
  static int roots(sunrealtype time, N_Vector yv, sunrealtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    double s[kMaxStates];
    self->physical(time, N_VGetArrayPointer(yv), s);
    const PlantParameters& p = self->plant.parameters();
    const double lie = p.body.lie_down_angle;
    g[0] = p.ground_contact ? s[kAngle] - lie : -1.0;
    g[1] = p.ground_contact ? s[kAngle] + lie : 1.0;
    const double trip = p.driver.shutdown_current;
    g[2] = (trip > 0.0 && self->input.enabled) ? s[kCurrent] * s[kCurrent] - trip * trip : -1.0;
    return 0;
  }

  static void error_handler(int, const char* module, const char* function, char* message, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->last_error = std::string(module ? module : "") + "/" + (function ? function : "") + ": " +
                       (message ? message : "");
  }

  // CVODE's state y = x - d(t) for the physical state x at time t.
  void load(double time, const State& x0) {
    const DriveResponse::Value d = response.at(time);
    double* out = N_VGetArrayPointer(y);
    for (int r = 0; r < plant.size(); ++r) out[r] = x0[r] - current_coupling[r] * response.lag() * d.lagged;
    out[kCurrent] -= d.current;
  }

  void create(const State& x0, double t0) {
    const int n = plant.size();
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    y = check_pointer(N_VNew_Serial(n, context), "N_VNew_Serial");
    abstol = check_pointer(N_VNew_Serial(n, context), "N_VNew_Serial");
    load(t0, x0);
    double* tol = N_VGetArrayPointer(abstol);
    const double s = options.absolute_tolerance_scale;
    tol[kAngle] = s * options.angle_tolerance;
    tol[kRate] = s * options.rate_tolerance;
    tol[kWheelSpeed] = s * options.wheel_speed_tolerance;
    tol[kCurrent] = s * options.current_tolerance;
    if (n > 4) {
      tol[kRotorSpeed] = s * options.wheel_speed_tolerance;
      tol[kGearGap] = s * options.angle_tolerance;
    }
    cvode = check_pointer(CVodeCreate(CV_BDF, context), "CVodeCreate");
    check(CVodeSetErrHandlerFn(cvode, &Impl::error_handler, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(cvode, &Impl::rhs, t0, y), "CVodeInit");
    check(CVodeSetUserData(cvode, this), "CVodeSetUserData");
    check(CVodeSVtolerances(cvode, options.relative_tolerance, abstol), "CVodeSVtolerances");
    matrix = check_pointer(SUNDenseMatrix(n, n, context), "SUNDenseMatrix");
    solver = check_pointer(SUNLinSol_Dense(y, matrix, context), "SUNLinSol_Dense");
    check(CVodeSetLinearSolver(cvode, solver, matrix), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(cvode, &Impl::jacobian), "CVodeSetJacFn");
    check(CVodeSetMaxNumSteps(cvode, options.max_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetMaxOrd(cvode, options.max_order), "CVodeSetMaxOrd", last_error);
    check(CVodeRootInit(cvode, 3, &Impl::roots), "CVodeRootInit");
    const int directions[3] = {+1, -1, +1};
    check(CVodeSetRootDirection(cvode, const_cast<int*>(directions)), "CVodeSetRootDirection");
    check(CVodeSetNoInactiveRootWarn(cvode), "CVodeSetNoInactiveRootWarn");
    initialised = true;
  }

  SolverStatistics current() const {
    SolverStatistics s;
    if (!initialised) return s;
    long v = 0;
    check(CVodeGetNumSteps(cvode, &v), "CVodeGetNumSteps");
    s.steps = v;
    check(CVodeGetNumRhsEvals(cvode, &v), "CVodeGetNumRhsEvals");
    s.rhs_evaluations = v;
    check(CVodeGetNumJacEvals(cvode, &v), "CVodeGetNumJacEvals");
    s.jacobian_evaluations = v;
    check(CVodeGetNumLinSolvSetups(cvode, &v), "CVodeGetNumLinSolvSetups");
    s.linear_setups = v;
    check(CVodeGetNumNonlinSolvIters(cvode, &v), "CVodeGetNumNonlinSolvIters");
    s.nonlinear_iterations = v;
    check(CVodeGetNumNonlinSolvConvFails(cvode, &v), "CVodeGetNumNonlinSolvConvFails");
    s.nonlinear_convergence_failures = v;
    check(CVodeGetNumErrTestFails(cvode, &v), "CVodeGetNumErrTestFails");
    s.error_test_failures = v;
    check(CVodeGetNumGEvals(cvode, &v), "CVodeGetNumGEvals");
    s.root_evaluations = v;
    return s;
  }
};

PlantIntegrator::PlantIntegrator(const Plant& plant, SolverOptions options)
    : impl_(std::make_unique<Impl>(plant, options)) {
  impl_->x = plant.initial_state(0.0);
}

PlantIntegrator::~PlantIntegrator() = default;

void PlantIntegrator::restart(double t, const State& x, const DriveInput& input, double t_stop) {
  Impl& m = *impl_;
  if (x.size() != m.plant.size()) throw UsageError("PlantIntegrator::restart: state has the wrong size");
  m.x = x;
  m.t = t;
  m.input = input;
  m.response.restart(t, x[kCurrent], m.target_current(input));  // the response carries the whole current
  if (!m.initialised) {
    m.create(x, t);
  } else {
    m.finished += m.current();
    m.load(t, x);
    check(CVodeReInit(m.cvode, t, m.y), "CVodeReInit", m.last_error);
  }
  ++m.finished.restarts;
  m.at_stop = true;
  m.t_stop = t_stop;
  if (m.options.initial_step_fraction > 0.0 && t_stop > t) {
    check(CVodeSetInitStep(m.cvode, m.options.initial_step_fraction * (t_stop - t)), "CVodeSetInitStep");
  }
  check(CVodeSetStopTime(m.cvode, t_stop), "CVodeSetStopTime", m.last_error);
}

void PlantIntegrator::hold(const DriveInput& input, double t_stop) {
  Impl& m = *impl_;
  if (!m.initialised) throw UsageError("PlantIntegrator::hold before restart");
  // CVODE may have stepped past an output time short of the stop time; a new drive from there would rewrite
  // what it already integrated.
  if (!m.at_stop) throw UsageError("PlantIntegrator::hold away from the stop time");
  // Opening or closing the bridge changes the winding equation itself (the back-emf term), which the drive
  // response does not absorb: a jump in u' that needs a restart.
  if (input.enabled != m.input.enabled) {
    restart(m.t, m.x, input, t_stop);
    return;
  }
  m.input = input;
  m.response.hold(m.t, m.target_current(input));  // d(t) continuous, so CVODE's y is untouched
  m.t_stop = t_stop;
  check(CVodeSetStopTime(m.cvode, t_stop), "CVodeSetStopTime", m.last_error);
}

AdvanceResult PlantIntegrator::advance(double t_out) {
  Impl& m = *impl_;
  if (!m.initialised) throw UsageError("PlantIntegrator::advance before restart");
  AdvanceResult result;
  if (t_out <= m.t) {
    result.time = m.t;
    return result;
  }
  double reached = m.t;
  const int flag = CVode(m.cvode, t_out, m.y, &reached, CV_NORMAL);
  check(flag, "CVode", m.last_error);
  m.t = reached;
  m.at_stop = flag == CV_TSTOP_RETURN || reached >= m.t_stop;
  m.physical(reached, N_VGetArrayPointer(m.y), m.x.data());
  result.time = reached;
  if (flag == CV_ROOT_RETURN) {
    int found[3] = {0, 0, 0};
    check(CVodeGetRootInfo(m.cvode, found), "CVodeGetRootInfo");
    if (found[0] != 0 || found[1] != 0) {
      result.event = PlantEvent::lie_down;
    } else if (found[2] != 0) {
      result.event = PlantEvent::overcurrent;
    }
  }
  return result;
}

const State& PlantIntegrator::state() const { return impl_->x; }
double PlantIntegrator::time() const { return impl_->t; }

SolverStatistics PlantIntegrator::statistics() const {
  SolverStatistics s = impl_->finished;
  s += impl_->current();
  return s;
}

}  // namespace imutk::sim
