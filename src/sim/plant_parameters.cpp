#include "imutk/sim/plant_parameters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "imutk/core/angle.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"

namespace imutk::sim {
namespace {

using json_input::Node;
using nlohmann::json;

// A value is a plain number or an object {"value": x, "unit": ..., "source": ...}; returns the number node.
Node value_of(const Node& entry) {
  if (!entry.value().is_object()) return entry;
  entry.only_keys({"value", "unit", "source"});
  return entry.at("value");
}

void read_number(const std::optional<Node>& section, const char* key, double& target, double scale) {
  if (!section) return;
  if (const auto entry = section->find(key)) target = value_of(*entry).number() * scale;
}

// A section and the keys its layout has: any other key is refused with its path, so a misspelt key is an error
// instead of a default silently simulated.
std::optional<Node> section(const Node& root, const char* key, std::initializer_list<std::string_view> keys) {
  auto found = root.find(key);
  if (found) found->only_keys(keys);
  return found;
}

// body.cross_section_m: three [x, y] corners, or {"value": those, ...}.
std::optional<CrossSection> read_cross_section(const std::optional<Node>& body) {
  if (!body || !body->has("cross_section_m")) return std::nullopt;
  const Node value = value_of(body->at("cross_section_m"));
  if (value.size() != 3) value.fail("must be three corners [[x, y], [x, y], [x, y]] (a corner and its two neighbours)");
  const auto point = [&](std::size_t k) {
    const Node p = value[k];
    if (p.size() != 2) p.fail("must be [x, y] in metres");
    return std::array<double, 2>{p[0].number(), p[1].number()};
  };
  return CrossSection{point(0), point(1), point(2)};
}

// One function: the plant file read key by key in the order of its documented layout.
PlantParameters plant_from(const Node& root) {
  (void)json_input::schema_version(root, plant_file_schema_version, "plant");
  // Every section is optional (defaults: the thesis cube), so a file that is not a plant file at all (a results.json
  // given by mistake) would otherwise simulate the defaults and report success.
  root.only_keys(
      {"schema_version", "name", "description", "body", "motor", "gear", "wheel", "driver", "ground_contact"});
  PlantParameters p;
  p.name = root.string_or("name", p.name);
  p.description = root.string_or("description", p.description);
  const auto body = section(root, "body",
                            {"mass_kg", "com_distance_m", "inertia_about_pivot_kg_m2", "gravity_m_s2",
                             "lie_down_angle_deg", "cross_section_m"});
  read_number(body, "mass_kg", p.body.mass, 1.0);
  read_number(body, "com_distance_m", p.body.com_distance, 1.0);
  read_number(body, "inertia_about_pivot_kg_m2", p.body.inertia_about_pivot, 1.0);
  read_number(body, "gravity_m_s2", p.body.gravity, 1.0);
  read_number(body, "lie_down_angle_deg", p.body.lie_down_angle, rad_per_deg);
  p.body.cross_section = read_cross_section(body);

  const auto motor = section(root, "motor",
                             {"torque_constant_nm_per_a", "back_emf_constant_v_s_per_rad", "resistance_ohm",
                              "inductance_h", "rotor_inertia_kg_m2", "efficiency"});
  read_number(motor, "torque_constant_nm_per_a", p.motor.torque_constant, 1.0);
  read_number(motor, "back_emf_constant_v_s_per_rad", p.motor.back_emf_constant, 1.0);
  read_number(motor, "resistance_ohm", p.motor.resistance, 1.0);
  read_number(motor, "inductance_h", p.motor.inductance, 1.0);
  read_number(motor, "rotor_inertia_kg_m2", p.motor.rotor_inertia, 1.0);
  read_number(motor, "efficiency", p.motor.efficiency, 1.0);

  const auto gear = section(root, "gear",
                            {"ratio", "efficiency", "backlash_deg", "contact_stiffness_nm_per_rad",
                             "contact_damping_nm_s_per_rad", "contact_smoothing_deg"});
  read_number(gear, "ratio", p.gear.ratio, 1.0);
  read_number(gear, "efficiency", p.gear.efficiency, 1.0);
  read_number(gear, "backlash_deg", p.gear.backlash, rad_per_deg);
  read_number(gear, "contact_stiffness_nm_per_rad", p.gear.contact_stiffness, 1.0);
  read_number(gear, "contact_damping_nm_s_per_rad", p.gear.contact_damping, 1.0);
  read_number(gear, "contact_smoothing_deg", p.gear.contact_smoothing, rad_per_deg);

  const auto wheel =
      section(root, "wheel",
              {"inertia_kg_m2", "viscous_friction_nm_s_per_rad", "coulomb_friction_nm", "coulomb_smoothing_rad_s"});
  read_number(wheel, "inertia_kg_m2", p.wheel.inertia, 1.0);
  read_number(wheel, "viscous_friction_nm_s_per_rad", p.wheel.viscous_friction, 1.0);
  read_number(wheel, "coulomb_friction_nm", p.wheel.coulomb_friction, 1.0);
  read_number(wheel, "coulomb_smoothing_rad_s", p.wheel.coulomb_smoothing_speed, 1.0);

  const auto driver =
      section(root, "driver",
              {"supply_voltage_v", "pwm_steps", "continuous_current_a", "shutdown_current_a", "shutdown_recovery_s"});
  read_number(driver, "supply_voltage_v", p.driver.supply_voltage, 1.0);
  if (driver && driver->has("pwm_steps")) {
    const Node steps = value_of(driver->at("pwm_steps"));
    if (steps.count() > 1000000) steps.fail("must be a whole number from 0 to 1000000");
    p.driver.pwm_steps = static_cast<int>(steps.count());
  }
  read_number(driver, "continuous_current_a", p.driver.continuous_current, 1.0);
  read_number(driver, "shutdown_current_a", p.driver.shutdown_current, 1.0);
  read_number(driver, "shutdown_recovery_s", p.driver.shutdown_recovery, 1.0);

  if (const auto ground = root.find("ground_contact")) p.ground_contact = value_of(*ground).boolean();
  validate(p, root.source());
  return p;
}

}  // namespace

PlantParameters plant_from_json(const nlohmann::json& document, const std::string& file) {
  const json_input::Document ordered(document);
  return plant_from(Node(ordered, file));
}

PlantParameters load_plant(const std::filesystem::path& path) {
  return json_input::read(read_file(path), path.string(), plant_from);
}

void validate(const PlantParameters& p, const std::string& file) {
  auto require = [&](bool ok, const char* what) {
    if (!ok) throw InputError(file, 0, 0, std::string("plant parameter out of range: ") + what);
  };
  require(p.body.mass > 0, "body.mass_kg must be > 0");
  require(p.body.com_distance > 0, "body.com_distance_m must be > 0");
  require(p.body.gravity > 0, "body.gravity_m_s2 must be > 0");
  require(p.body.lie_down_angle > 0 && p.body.lie_down_angle < std::numbers::pi,
          "body.lie_down_angle_deg must be in (0, 180)");
  require(p.motor.torque_constant > 0, "motor.torque_constant_nm_per_a must be > 0");
  require(p.motor.back_emf_constant >= 0, "motor.back_emf_constant_v_s_per_rad must be >= 0");
  require(p.motor.resistance > 0, "motor.resistance_ohm must be > 0");
  require(p.motor.inductance > 0, "motor.inductance_h must be > 0");
  require(p.motor.rotor_inertia >= 0, "motor.rotor_inertia_kg_m2 must be >= 0");
  require(p.motor.efficiency > 0 && p.motor.efficiency <= 1, "motor.efficiency must be in (0, 1]");
  require(p.gear.ratio > 0, "gear.ratio must be > 0");
  require(p.gear.efficiency > 0 && p.gear.efficiency <= 1, "gear.efficiency must be in (0, 1]");
  require(p.gear.backlash >= 0, "gear.backlash_deg must be >= 0");
  if (p.gear.backlash > 0) {
    require(p.motor.rotor_inertia > 0, "a gear with backlash needs motor.rotor_inertia_kg_m2 > 0");
    require(p.gear.contact_stiffness > 0, "gear.contact_stiffness_nm_per_rad must be > 0");
    require(p.gear.contact_damping >= 0, "gear.contact_damping_nm_s_per_rad must be >= 0");
    require(p.gear.contact_smoothing > 0, "gear.contact_smoothing_deg must be > 0");
  }
  require(p.wheel.inertia > 0, "wheel.inertia_kg_m2 must be > 0");
  require(p.wheel.viscous_friction >= 0, "wheel.viscous_friction_nm_s_per_rad must be >= 0");
  require(p.wheel.coulomb_friction >= 0, "wheel.coulomb_friction_nm must be >= 0");
  require(p.wheel.coulomb_smoothing_speed > 0, "wheel.coulomb_smoothing_rad_s must be > 0");
  require(p.body.inertia_about_pivot > p.wheel.inertia + p.motor.rotor_inertia,
          "body.inertia_about_pivot_kg_m2 must exceed the wheel's and rotor's own inertia");
  require(p.driver.supply_voltage > 0, "driver.supply_voltage_v must be > 0");
  require(p.driver.continuous_current >= 0, "driver.continuous_current_a must be >= 0");
  if (const auto& c = p.body.cross_section) {
    const double area = (c->first[0] - c->corner[0]) * (c->second[1] - c->corner[1]) -
                        (c->first[1] - c->corner[1]) * (c->second[0] - c->corner[0]);
    require(std::isfinite(area) && std::abs(area) > 0, "body.cross_section_m must span an area (three distinct, "
                                                       "non-collinear corners)");
  }
}

json to_json(const PlantParameters& p) {
  json out{
      {"schema_version", plant_file_schema_version},
      {"name", p.name},
      {"description", p.description},
      {"body",
       {{"mass_kg", p.body.mass},
        {"com_distance_m", p.body.com_distance},
        {"inertia_about_pivot_kg_m2", p.body.inertia_about_pivot},
        {"gravity_m_s2", p.body.gravity},
        {"lie_down_angle_deg", p.body.lie_down_angle / rad_per_deg}}},
      {"motor",
       {{"torque_constant_nm_per_a", p.motor.torque_constant},
        {"back_emf_constant_v_s_per_rad", p.motor.back_emf_constant},
        {"resistance_ohm", p.motor.resistance},
        {"inductance_h", p.motor.inductance},
        {"rotor_inertia_kg_m2", p.motor.rotor_inertia},
        {"efficiency", p.motor.efficiency}}},
      {"gear",
       {{"ratio", p.gear.ratio},
        {"efficiency", p.gear.efficiency},
        {"backlash_deg", p.gear.backlash / rad_per_deg},
        {"contact_stiffness_nm_per_rad", p.gear.contact_stiffness},
        {"contact_damping_nm_s_per_rad", p.gear.contact_damping},
        {"contact_smoothing_deg", p.gear.contact_smoothing / rad_per_deg}}},
      {"wheel",
       {{"inertia_kg_m2", p.wheel.inertia},
        {"viscous_friction_nm_s_per_rad", p.wheel.viscous_friction},
        {"coulomb_friction_nm", p.wheel.coulomb_friction},
        {"coulomb_smoothing_rad_s", p.wheel.coulomb_smoothing_speed}}},
      {"driver",
       {{"supply_voltage_v", p.driver.supply_voltage},
        {"pwm_steps", p.driver.pwm_steps},
        {"continuous_current_a", p.driver.continuous_current},
        {"shutdown_current_a", p.driver.shutdown_current},
        {"shutdown_recovery_s", p.driver.shutdown_recovery}}},
      {"ground_contact", p.ground_contact},
  };
  if (const auto& c = p.body.cross_section)
    out["body"]["cross_section_m"] = json::array({{c->corner[0], c->corner[1]}, {c->first[0], c->first[1]},
                                                  {c->second[0], c->second[1]}});
  return out;
}

}  // namespace imutk::sim
