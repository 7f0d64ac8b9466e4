#include "imutk/core/unit.hpp"

#include <array>
#include <cctype>
#include <ostream>

#include "imutk/core/angle.hpp"

namespace imutk {
namespace {

// The text without spaces, lower case, with the UTF-8 degree sign (C2 B0) as "deg" and superscript two (C2 B2)
// as "^2", so "°/s", "deg / s" and "DEG/S" are one name.
std::string normalise(std::string_view units) {
  std::string text;
  for (std::size_t i = 0; i < units.size(); ++i) {
    const auto c = static_cast<unsigned char>(units[i]);
    if (std::isspace(c)) continue;
    const auto next = i + 1 < units.size() ? static_cast<unsigned char>(units[i + 1]) : 0;
    if (c == 0xC2 && (next == 0xB0 || next == 0xB2)) {
      text += next == 0xB0 ? "deg" : "^2";
      ++i;
      continue;
    }
    text += static_cast<char>(std::tolower(c));
  }
  return text;
}

struct Name {
  std::string_view name;  // normalised
  Quantity quantity;
  double first;   // deg/s or m/s^2 per unit
  double second;  // rad/s or g per unit
};

// The one table of unit names. Each factor is written as the exact expression the conversions have always used,
// so that a result does not move in its last bit.
constexpr double dps = 1.0, rps = 1.0 / deg_per_rad;
constexpr std::array<Name, 19> names{{
    {"deg/s", Quantity::angular_rate, dps, rps},
    {"deg/sec", Quantity::angular_rate, dps, rps},
    {"dps", Quantity::angular_rate, dps, rps},
    {"degree/s", Quantity::angular_rate, dps, rps},
    {"degrees/s", Quantity::angular_rate, dps, rps},
    {"degs^-1", Quantity::angular_rate, dps, rps},
    {"rad/s", Quantity::angular_rate, deg_per_rad, 1.0},
    {"rad/sec", Quantity::angular_rate, deg_per_rad, 1.0},
    {"rads^-1", Quantity::angular_rate, deg_per_rad, 1.0},  // EuRoC/Kalibr CSV headers: "rad s^-1"
    {"deg/h", Quantity::angular_rate, 1.0 / 3600.0, 1.0 / 3600.0 / deg_per_rad},
    {"m/s^2", Quantity::acceleration, 1.0, 1.0 / standard_gravity},
    {"m/s2", Quantity::acceleration, 1.0, 1.0 / standard_gravity},
    {"ms^-2", Quantity::acceleration, 1.0, 1.0 / standard_gravity},
    {"m/s/s", Quantity::acceleration, 1.0, 1.0 / standard_gravity},
    {"m/sec^2", Quantity::acceleration, 1.0, 1.0 / standard_gravity},
    {"g", Quantity::acceleration, standard_gravity, 1.0},
    {"mg", Quantity::acceleration, standard_gravity * 1e-3, 1e-3},
    {"counts", Quantity::counts, 0.0, 0.0},
    {"lsb", Quantity::counts, 0.0, 0.0},
}};

}  // namespace

Unit::Unit(std::string text) : text_(std::move(text)) {
  const std::string key = normalise(text_);
  for (const Name& n : names) {
    if (n.name != key) continue;
    quantity_ = n.quantity;
    first_ = n.first;
    second_ = n.second;
    return;
  }
}

std::ostream& operator<<(std::ostream& out, const Unit& units) { return out << units.text(); }

std::string_view to_string(Quantity quantity) {
  switch (quantity) {
    case Quantity::angular_rate:
      return "gyro";
    case Quantity::acceleration:
      return "accelerometer";
    case Quantity::counts:
      return "counts";
    case Quantity::unknown:
      break;
  }
  return "unknown";
}

}  // namespace imutk
