#pragma once
// Physical parameters of the one-degree-of-freedom reaction-wheel cube (Block, Astrom & Spong, "The Reaction
// Wheel Pendulum", 2007; the thesis' appendix B). SI units throughout; every value's source is documented
// in the plant JSON files under data/plants/ and in docs/balance-prediction.md.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace imutk::sim {

// The body's cross-section in the plane of the model (lever_arm.hpp's body frame, metres) as a parallelogram: a
// corner and its two neighbours, so a box section (the cube's square standing on its edge) is three points. Where
// the placement map (placement_map.hpp) looks for IMU positions.
struct CrossSection {
  std::array<double, 2> corner{}, first{}, second{};
  // The point at fractions (u, v) of the two edges from the corner.
  [[nodiscard]] std::array<double, 2> at(double u, double v) const {
    return {corner[0] + u * (first[0] - corner[0]) + v * (second[0] - corner[0]),
            corner[1] + u * (first[1] - corner[1]) + v * (second[1] - corner[1])};
  }
};

struct BodyParameters {
  double mass = 1.35;                   // kg, everything that tilts (wheel included)
  double com_distance = 0.17 / 1.4142135623730951;  // m, pivot (cube edge) to centre of mass, l/sqrt(2)
  double inertia_about_pivot = 0.015;   // kg m^2, whole cube about the pivot with the wheel locked to it
  double gravity = 9.82;                // m/s^2
  double lie_down_angle = 0.7853981633974483;  // rad from upright where a face touches the ground (45 deg)
  std::optional<CrossSection> cross_section;   // absent: the plant cannot be mapped
};

struct MotorParameters {
  double torque_constant = 0.0603;     // N m / A
  double back_emf_constant = 0.0604;   // V s / rad
  double resistance = 1.16;            // ohm, terminal
  double inductance = 0.329e-3;        // H, terminal
  double rotor_inertia = 138e-7;       // kg m^2 (138 g cm^2)
  double efficiency = 0.9;             // torque factor (losses besides the winding resistance)
};

struct GearParameters {
  double ratio = 10.0;         // motor speed / wheel speed
  double efficiency = 0.8;     // torque factor
  double backlash = 0.0;       // rad of play at the motor shaft; 0: rigid gear (no extra states)
  double contact_stiffness = 50.0;    // N m / rad at the motor shaft, once the play is taken up
  double contact_damping = 0.005;     // N m s / rad at the motor shaft, in contact only
  double contact_smoothing = 1e-3;    // rad (0.06 deg): width over which the dead zone's corners are rounded
};

struct WheelParameters {
  double inertia = 0.2 * 0.075 * 0.075 / 2.0;  // kg m^2, disc of 0.2 kg and 0.075 m radius
  double viscous_friction = 1e-5;              // N m s / rad, bearing, relative to the body
  double coulomb_friction = 2e-3;              // N m, bearing
  double coulomb_smoothing_speed = 0.5;        // rad/s: the sign becomes tanh(speed / this)
};

struct DriverParameters {
  double supply_voltage = 24.0;       // V, the largest magnitude the bridge can apply
  int pwm_steps = 100;                // duty resolution (TOP = 100: 1 % steps); 0: continuous
  double continuous_current = 3.0;    // A, rating (reported against the RMS current, not enforced)
  double shutdown_current = 5.0;      // A, |i| at which the driver turns the motor off; <= 0: never
  double shutdown_recovery = -1.0;    // s after a shutdown until it drives again; < 0: latched for the run
};

struct PlantParameters {
  std::string name = "thesis-text";
  std::string description;
  BodyParameters body;
  MotorParameters motor;
  GearParameters gear;
  WheelParameters wheel;
  DriverParameters driver;
  bool ground_contact = true;  // stop at the lie-down angle (false: the cube may swing through, for tests)
};

// Plant files are read and written here only; schema_version 1 (a file without it, like those in data/plants/, is
// version 1: core/json_input.hpp).
inline constexpr int plant_file_schema_version = 1;
// Reads a plant file. Each value is a number or {"value": number, "unit": ..., "source": ...}; absent values
// keep the defaults above; body.cross_section_m is three [x, y] corners (or {"value": those, ...}). Every key at
// every level must be one of the layout's: a misspelt one is an InputError naming its path ("body.mass_kgs"). Throws IoError (unreadable) or InputError (malformed, non-physical value).
PlantParameters load_plant(const std::filesystem::path& path);
PlantParameters plant_from_json(const nlohmann::json& document, const std::string& file_name = "");
// Plain numbers, SI units, with the same keys load_plant accepts.
nlohmann::json to_json(const PlantParameters& plant);

// Throws InputError naming the first value that is not physically meaningful.
void validate(const PlantParameters& plant, const std::string& file_name = "");

}  // namespace imutk::sim
