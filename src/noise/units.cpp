#include "imutk/noise/units.hpp"

#include <cctype>
#include <numbers>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

std::string normalise(std::string_view units) {
  std::string text;
  for (std::size_t i = 0; i < units.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(units[i]);
    if (std::isspace(c)) continue;
    // UTF-8 degree sign (C2 B0) and superscript two (C2 B2).
    if (c == 0xC2 && i + 1 < units.size() && static_cast<unsigned char>(units[i + 1]) == 0xB0) {
      text += "deg";
      ++i;
      continue;
    }
    if (c == 0xC2 && i + 1 < units.size() && static_cast<unsigned char>(units[i + 1]) == 0xB2) {
      text += "^2";
      ++i;
      continue;
    }
    text += static_cast<char>(std::tolower(c));
  }
  return text;
}

// Factors from the channel units to deg/s and rad/s (gyro) or to m/s^2 and ug (accelerometer).
struct Scales {
  double primary;    // deg/s or m/s^2 per channel unit
  double secondary;  // rad/s or ug per channel unit
};

Scales scales(ChannelKind kind) {
  switch (kind) {
    case ChannelKind::gyro_deg: return {1.0, 1.0 / deg_per_rad};
    case ChannelKind::gyro_rad: return {deg_per_rad, 1.0};
    case ChannelKind::accel_ms2: return {1.0, 1e6 / standard_gravity};
    case ChannelKind::accel_g: return {standard_gravity, 1e6};
    case ChannelKind::unknown: break;
  }
  return {0.0, 0.0};
}

Estimate scaled(const Estimate& e, double factor, std::string units) {
  return Estimate{e.value * factor, e.sigma * factor, std::move(units)};
}

}  // namespace

ChannelKind detect_kind(std::string_view units) {
  const std::string u = normalise(units);
  if (u == "deg/s" || u == "dps" || u == "degree/s" || u == "degrees/s" || u == "degs^-1" || u == "deg/sec")
    return ChannelKind::gyro_deg;
  if (u == "rad/s" || u == "rads^-1" || u == "rad/sec") return ChannelKind::gyro_rad;
  if (u == "m/s^2" || u == "m/s2" || u == "ms^-2" || u == "m/s/s" || u == "m/sec^2") return ChannelKind::accel_ms2;
  if (u == "g") return ChannelKind::accel_g;
  return ChannelKind::unknown;
}

bool is_gyro(ChannelKind kind) { return kind == ChannelKind::gyro_deg || kind == ChannelKind::gyro_rad; }
bool is_accelerometer(ChannelKind kind) { return kind == ChannelKind::accel_ms2 || kind == ChannelKind::accel_g; }

std::string_view to_string(ChannelKind kind) {
  if (is_gyro(kind)) return "gyro";
  if (is_accelerometer(kind)) return "accelerometer";
  return "unknown";
}

std::vector<Estimate> convert(Term term, const Estimate& e, ChannelKind kind) {
  if (kind == ChannelKind::unknown) return {};
  const Scales s = scales(kind);
  std::vector<Estimate> out;
  for (const DatasheetUnit& unit : is_gyro(kind) ? info(term).gyro_units : info(term).accel_units)
    out.push_back(scaled(e, (unit.scale == Scale::primary ? s.primary : s.secondary) * unit.a * unit.b,
                         std::string(unit.units)));
  return out;
}

double kalibr_density(double native, ChannelKind kind) {
  if (kind == ChannelKind::unknown) throw UsageError("Kalibr densities need a gyro (deg/s, rad/s) or accelerometer (m/s^2, g) channel");
  const Scales s = scales(kind);
  return native * (is_gyro(kind) ? s.secondary : s.primary);
}

}  // namespace imutk::noise
