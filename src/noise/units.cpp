#include "imutk/noise/units.hpp"

#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

// Factors from the channel units to deg/s and rad/s (gyro) or to m/s^2 and ug (accelerometer).
struct Scales {
  double primary;    // deg/s or m/s^2 per channel unit
  double secondary;  // rad/s or ug per channel unit
};

Scales scales(const Unit& units) {
  if (is_gyro(units)) return {units.to_deg_per_s(), units.to_rad_per_s()};
  if (is_accelerometer(units)) return {units.to_m_per_s2(), units.to_m_per_s2() * 1e6 / standard_gravity};
  return {0.0, 0.0};
}

Estimate scaled(const Estimate& e, double factor, std::string units) {
  return Estimate{e.value * factor, e.sigma * factor, std::move(units), e.limit};
}

}  // namespace

bool is_gyro(const Unit& units) { return units.quantity() == Quantity::angular_rate; }
bool is_accelerometer(const Unit& units) { return units.quantity() == Quantity::acceleration; }

std::string_view kind_name(const Unit& units) {
  if (is_gyro(units)) return "gyro";
  if (is_accelerometer(units)) return "accelerometer";
  return "unknown";
}

std::vector<Estimate> convert(Term term, const Estimate& e, const Unit& units) {
  if (!is_gyro(units) && !is_accelerometer(units)) return {};
  const Scales s = scales(units);
  std::vector<Estimate> out;
  for (const DatasheetUnit& unit : is_gyro(units) ? info(term).gyro_units : info(term).accel_units)
    out.push_back(scaled(e, (unit.scale == Scale::primary ? s.primary : s.secondary) * unit.a * unit.b,
                         std::string(unit.units)));
  return out;
}

double kalibr_density(double native, const Unit& units) {
  if (!is_gyro(units) && !is_accelerometer(units))
    throw UsageError("Kalibr densities need a gyro (deg/s, rad/s) or accelerometer (m/s^2, g) channel");
  const Scales s = scales(units);
  return native * (is_gyro(units) ? s.secondary : s.primary);
}

}  // namespace imutk::noise
