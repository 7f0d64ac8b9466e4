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

using nlohmann::json;

// A value is a plain number or an object {"value": x, "unit": ..., "source": ...}.
void read_number(const json& section, const char* key, double& target, double scale, const std::string& file,
                 const std::string& where) {
  if (!section.contains(key)) return;
  const json& entry = section.at(key);
  const json& value = entry.is_object() ? (entry.contains("value") ? entry.at("value") : json()) : entry;
  if (!value.is_number()) {
    throw InputError(file, 0, 0, where + "." + key + ": expected a number or {\"value\": number, ...}");
  }
  target = value.get<double>() * scale;
}

// A section and the keys its layout has: any other key, in the section or in a value's object, is refused with its
// path, so a misspelt key is an error instead of a default silently simulated.
const json& section_or_empty(const json& document, const char* key, const std::string& file,
                             std::initializer_list<std::string_view> keys) {
  static const json empty = json::object();
  if (!document.contains(key)) return empty;
  const json& section = document.at(key);
  if (!section.is_object()) throw InputError(file, 0, 0, std::string(key) + ": expected an object");
  for (const auto& item : section.items()) {
    const std::string where = std::string(key) + "." + item.key();
    if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) {
      std::string accepted;
      for (const auto k : keys) accepted.append(accepted.empty() ? "" : ", ").append(k);
      throw InputError(file, 0, 0, where + ": unknown key (" + key + " has " + accepted + ")");
    }
    if (!item.value().is_object()) continue;
    for (const auto& field : item.value().items())
      if (field.key() != "value" && field.key() != "unit" && field.key() != "source")
        throw InputError(file, 0, 0, where + "." + field.key() + ": unknown key (a value has value, unit, source)");
  }
  return section;
}

// body.cross_section_m: three [x, y] corners, or {"value": those, ...}.
std::optional<CrossSection> read_cross_section(const json& body, const std::string& file) {
  if (!body.contains("cross_section_m")) return std::nullopt;
  const json& entry = body.at("cross_section_m");
  const json& value = entry.is_object() ? (entry.contains("value") ? entry.at("value") : json()) : entry;
  const auto point = [&](std::size_t k) {
    const json& p = value.at(k);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(file, 0, 0, "body.cross_section_m[" + std::to_string(k) + "]: expected [x, y] in metres");
    return std::array<double, 2>{p[0].get<double>(), p[1].get<double>()};
  };
  if (!value.is_array() || value.size() != 3)
    throw InputError(file, 0, 0, "body.cross_section_m: expected three corners [[x, y], [x, y], [x, y]] (a corner and "
                                 "its two neighbours)");
  return CrossSection{point(0), point(1), point(2)};
}

}  // namespace

// One function: the plant file read key by key in the order of its documented layout.
PlantParameters plant_from_json(const json& document, const std::string& file) {
  if (!document.is_object()) throw InputError(file, 0, 0, "a plant file must hold a JSON object");
  (void)json_input::schema_version(json_input::Node(document, file), plant_file_schema_version, "plant");
  // Every section is optional (defaults: the thesis cube), so a file that is not a plant file at all (a results.json
  // given by mistake) would otherwise simulate the defaults and report success.
  static constexpr std::array<std::string_view, 9> sections = {"schema_version", "name",  "description", "body",  "motor",
                                                               "gear",           "wheel", "driver",      "ground_contact"};
  for (const auto& item : document.items())
    if (std::find(sections.begin(), sections.end(), item.key()) == sections.end())
      throw InputError(file, 0, 0, "unknown key '" + item.key() +
                                       "' (a plant file has name, description, body, motor, gear, wheel, driver, "
                                       "ground_contact)");
  PlantParameters p;
  if (document.contains("name") && document.at("name").is_string()) p.name = document.at("name").get<std::string>();
  if (document.contains("description") && document.at("description").is_string()) {
    p.description = document.at("description").get<std::string>();
  }
  const json& body = section_or_empty(document, "body", file,
                                      {"mass_kg", "com_distance_m", "inertia_about_pivot_kg_m2", "gravity_m_s2",
                                       "lie_down_angle_deg", "cross_section_m"});
  read_number(body, "mass_kg", p.body.mass, 1.0, file, "body");
  read_number(body, "com_distance_m", p.body.com_distance, 1.0, file, "body");
  read_number(body, "inertia_about_pivot_kg_m2", p.body.inertia_about_pivot, 1.0, file, "body");
  read_number(body, "gravity_m_s2", p.body.gravity, 1.0, file, "body");
  read_number(body, "lie_down_angle_deg", p.body.lie_down_angle, rad_per_deg, file, "body");
  p.body.cross_section = read_cross_section(body, file);

  const json& motor = section_or_empty(document, "motor", file,
                                       {"torque_constant_nm_per_a", "back_emf_constant_v_s_per_rad", "resistance_ohm",
                                        "inductance_h", "rotor_inertia_kg_m2", "efficiency"});
  read_number(motor, "torque_constant_nm_per_a", p.motor.torque_constant, 1.0, file, "motor");
  read_number(motor, "back_emf_constant_v_s_per_rad", p.motor.back_emf_constant, 1.0, file, "motor");
  read_number(motor, "resistance_ohm", p.motor.resistance, 1.0, file, "motor");
  read_number(motor, "inductance_h", p.motor.inductance, 1.0, file, "motor");
  read_number(motor, "rotor_inertia_kg_m2", p.motor.rotor_inertia, 1.0, file, "motor");
  read_number(motor, "efficiency", p.motor.efficiency, 1.0, file, "motor");

  const json& gear = section_or_empty(document, "gear", file,
                                      {"ratio", "efficiency", "backlash_deg", "contact_stiffness_nm_per_rad",
                                       "contact_damping_nm_s_per_rad", "contact_smoothing_deg"});
  read_number(gear, "ratio", p.gear.ratio, 1.0, file, "gear");
  read_number(gear, "efficiency", p.gear.efficiency, 1.0, file, "gear");
  read_number(gear, "backlash_deg", p.gear.backlash, rad_per_deg, file, "gear");
  read_number(gear, "contact_stiffness_nm_per_rad", p.gear.contact_stiffness, 1.0, file, "gear");
  read_number(gear, "contact_damping_nm_s_per_rad", p.gear.contact_damping, 1.0, file, "gear");
  read_number(gear, "contact_smoothing_deg", p.gear.contact_smoothing, rad_per_deg, file, "gear");

  const json& wheel = section_or_empty(document, "wheel", file,
                                       {"inertia_kg_m2", "viscous_friction_nm_s_per_rad", "coulomb_friction_nm",
                                        "coulomb_smoothing_rad_s"});
  read_number(wheel, "inertia_kg_m2", p.wheel.inertia, 1.0, file, "wheel");
  read_number(wheel, "viscous_friction_nm_s_per_rad", p.wheel.viscous_friction, 1.0, file, "wheel");
  read_number(wheel, "coulomb_friction_nm", p.wheel.coulomb_friction, 1.0, file, "wheel");
  read_number(wheel, "coulomb_smoothing_rad_s", p.wheel.coulomb_smoothing_speed, 1.0, file, "wheel");

  const json& driver = section_or_empty(document, "driver", file,
                                        {"supply_voltage_v", "pwm_steps", "continuous_current_a", "shutdown_current_a",
                                         "shutdown_recovery_s"});
  read_number(driver, "supply_voltage_v", p.driver.supply_voltage, 1.0, file, "driver");
  double steps = p.driver.pwm_steps;
  read_number(driver, "pwm_steps", steps, 1.0, file, "driver");
  if (steps < 0 || steps != std::floor(steps) || steps > 1e6) {
    throw InputError(file, 0, 0, "driver.pwm_steps: expected a whole number >= 0");
  }
  p.driver.pwm_steps = static_cast<int>(steps);
  read_number(driver, "continuous_current_a", p.driver.continuous_current, 1.0, file, "driver");
  read_number(driver, "shutdown_current_a", p.driver.shutdown_current, 1.0, file, "driver");
  read_number(driver, "shutdown_recovery_s", p.driver.shutdown_recovery, 1.0, file, "driver");

  if (document.contains("ground_contact")) {
    const json& ground = document.at("ground_contact");
    if (ground.is_object())
      for (const auto& field : ground.items())
        if (field.key() != "value" && field.key() != "unit" && field.key() != "source")
          throw InputError(file, 0, 0, "ground_contact." + field.key() + ": unknown key (a value has value, unit, source)");
    const json& value = ground.is_object() && ground.contains("value") ? ground.at("value") : ground;
    if (!value.is_boolean()) throw InputError(file, 0, 0, "ground_contact: expected true or false");
    p.ground_contact = value.get<bool>();
  }
  validate(p, file);
  return p;
}

PlantParameters load_plant(const std::filesystem::path& path) {
  return plant_from_json(json_input::parse(read_file(path), path.string()), path.string());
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
