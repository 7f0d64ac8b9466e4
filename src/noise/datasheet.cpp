#include "imutk/noise/datasheet.hpp"

#include <cmath>
#include <cstdio>

#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/core/key_table.hpp"
#include "imutk/noise/analysis.hpp"

namespace imutk::noise {
namespace {

double positive(const nlohmann::json& value, const std::string& key, const std::string& source) {
  if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>()))
    throw InputError(source + ": datasheet key '" + key + "' must be a positive number");
  return value.get<double>();
}

// The converted value in `units` of a native estimate, when the channel's kind has that unit.
std::optional<Estimate> in_units(Term term, const Estimate& e, const Unit& kind, const std::string& units) {
  for (const Estimate& c : convert(term, e, kind))
    if (c.units == units) return c;
  return std::nullopt;
}

}  // namespace

DatasheetSpec parse_datasheet(std::string_view text, const std::string& source) {
  const nlohmann::json document = json_input::parse(text, source);
  if (!document.is_object()) throw InputError(source + ": the datasheet must be a JSON object with 'gyro' and/or 'accelerometer'");
  DatasheetSpec spec;
  for (const auto& [sensor, figures] : document.items()) {
    if ((sensor != "gyro" && sensor != "accelerometer") || !figures.is_object())
      throw InputError(source + ": datasheet key '" + sensor + "' is not 'gyro' or 'accelerometer' (an object)");
    for (const auto& [key, value] : figures.items()) {
      const std::string where = sensor + "." + key;
      if (sensor == "gyro" && key == "arw_deg_per_sqrt_h") spec.gyro_arw = positive(value, where, source);
      else if (sensor == "gyro" && key == "bias_stability_deg_per_h") spec.gyro_bias_stability = positive(value, where, source);
      else if (sensor == "accelerometer" && key == "vrw_m_per_s_per_sqrt_h") spec.accel_vrw = positive(value, where, source);
      else if (sensor == "accelerometer" && key == "bias_stability_ug") spec.accel_bias_stability = positive(value, where, source);
      else throw InputError(source + ": unknown datasheet key '" + where + "'");
    }
  }
  return spec;
}

std::vector<DatasheetRow> compare(const DatasheetSpec& spec, const ChannelNoise& c) {
  std::vector<DatasheetRow> rows;
  if (!is_gyro(c.units) && !is_accelerometer(c.units)) return rows;
  const bool gyro = is_gyro(c.units);
  const std::optional<double> white = gyro ? spec.gyro_arw : spec.accel_vrw;
  const std::optional<double> stability = gyro ? spec.gyro_bias_stability : spec.accel_bias_stability;
  const std::string white_units = gyro ? "deg/sqrt(h)" : "m/s/sqrt(h)", stability_units = gyro ? "deg/h" : "ug";
  if (white && c.fit.model.has(Term::N))
    if (const auto n = in_units(Term::N, *c.fit.model.get(Term::N), c.units, white_units))
      rows.push_back({c.channel, gyro ? "ARW" : "VRW", white_units, *white, n->value, n->value - n->sigma,
                      n->value + n->sigma, n->value <= *white});
  if (stability && c.allan_minimum) {
    const AllanMinimum& a = *c.allan_minimum;
    const auto value = in_units(Term::B, {a.value, 0.0, a.units}, c.units, stability_units);
    const auto lo = in_units(Term::B, {a.lo, 0.0, a.units}, c.units, stability_units);
    const auto hi = in_units(Term::B, {a.hi, 0.0, a.units}, c.units, stability_units);
    if (value && lo && hi)
      rows.push_back({c.channel, "bias stability (Allan minimum)", stability_units, *stability, value->value,
                      lo->value, hi->value, value->value <= *stability});
  }
  return rows;
}

nlohmann::json to_json(const std::vector<DatasheetRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const DatasheetRow& r : rows)
    out.push_back(json_keys::keyed_sorted<datasheet_keys::row>({{"quantity", r.quantity},
                                                                {"units", r.units},
                                                                {"datasheet", r.datasheet},
                                                                {"measured", r.measured},
                                                                {"lo", r.lo},
                                                                {"hi", r.hi},
                                                                {"met", r.met}}));
  return out;
}

std::string format_datasheet(const std::vector<DatasheetRow>& rows) {
  std::string out;
  char line[256];
  for (const DatasheetRow& r : rows) {
    std::snprintf(line, sizeof line, "  datasheet %-4s %-31s %10.4g %-12s measured %.4g [%.4g, %.4g]: %s\n",
                  r.channel.c_str(), r.quantity.c_str(), r.datasheet, r.units.c_str(), r.measured, r.lo, r.hi,
                  r.met ? "met" : "NOT met");
    out += line;
  }
  return out;
}

}  // namespace imutk::noise
