#pragma once
// The reaction-wheel cube's equations of motion, without the small-angle shortcut (Block, Astrom & Spong 2007,
// with the motor's rotor and gear explicit). Lagrangian with generalised coordinates
//   theta    body angle from upright (rad, positive = the direction a positive wheel torque pushes back from),
//   phi_w    wheel angle relative to the body, and, only with gear backlash, phi_r the rotor angle relative to
//            the body (rigid gear: phi_r = ratio * phi_w).
//   T = 1/2 Ib' w^2 + 1/2 Iw (w + phi_w')^2 + 1/2 Jm (w + phi_r')^2,  V = m g l cos(theta),
// with Ib' = inertia_about_pivot - Iw - Jm, and the armature L di/dt = v - R i - ke phi_r'.
// Generalised forces: gravity on theta; eta_m eta_g ratio kt i minus bearing friction
// (viscous + Coulomb with tanh(speed / width) for the sign) on phi_w. With backlash the gear is a smoothed dead
// zone spring between phi_r and ratio*phi_w.
#include <array>
#include <Eigen/Dense>

#include "imutk/sim/plant_parameters.hpp"

namespace imutk::sim {

// State vector layout. The rigid model has 4 states; backlash adds the rotor speed and the gear gap.
enum StateIndex : int {
  kAngle = 0,         // theta, rad
  kRate = 1,          // theta', rad/s
  kWheelSpeed = 2,    // phi_w', rad/s, wheel relative to the body
  kCurrent = 3,       // A
  kRotorSpeed = 4,    // phi_r', rad/s (backlash only)
  kGearGap = 5,       // phi_r - ratio * phi_w, rad at the motor shaft (backlash only)
};
constexpr int kMaxStates = 6;
using State = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;

// What the driver does to the motor terminals during an interval.
struct DriveInput {
  double voltage = 0.0;   // applied terminal voltage, V (already saturated and quantised)
  bool enabled = true;    // false: bridge off; the winding current decays through R and L (no drive, no back-emf)
};

// Linear model at upright with zero wheel speed and current: x' = A x + B v (rigid 4-state layout).
struct Linearization {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};

class Plant {
 public:
  // Validates the parameters (InputError otherwise).
  explicit Plant(PlantParameters parameters);

  [[nodiscard]] const PlantParameters& parameters() const noexcept { return p_; }
  [[nodiscard]] int size() const noexcept { return backlash_ ? 6 : 4; }
  [[nodiscard]] bool has_backlash() const noexcept { return backlash_; }

  // A state with the given angle and rate, everything else at rest.
  [[nodiscard]] State initial_state(double angle, double rate = 0.0) const;

  void derivatives(const double* x, const DriveInput& input, double* dx) const;
  // Analytic d(dx)/dx, written into the column-major size() x size() array `jacobian` with leading dimension ld.
  void jacobian(const double* x, const DriveInput& input, double* jacobian, int ld) const;
  [[nodiscard]] Jacobian jacobian(const State& x, const DriveInput& input) const;

  // Kinetic + potential + magnetic (L i^2 / 2) + gear-spring energy, J. Conserved with the driver off and
  // friction set to zero.
  [[nodiscard]] double energy(const double* x) const;

  // Wheel angular acceleration relative to the body (rad/s^2) at state x (for vibration-coupled sensors).
  [[nodiscard]] double wheel_acceleration(const double* x, const DriveInput& input) const;

  // Linearisation at upright (rigid layout; with backlash the gear is taken as rigid for design purposes).
  [[nodiscard]] Linearization linearize() const;

  // Torque from gravity per radian at upright divided by the tilting inertia with the wheel free to spin:
  // the square of the open-loop unstable pole of the mechanical subsystem (motor open).
  [[nodiscard]] double free_wheel_unstable_pole() const;

 private:
  PlantParameters p_;
  bool backlash_;
  double body_inertia_;  // Ib', without the spinning parts
  Eigen::Matrix2d mass_inverse2_;
  Eigen::Matrix3d mass_inverse3_;
  double friction(double speed) const;
  double friction_slope(double speed) const;
};

}  // namespace imutk::sim
