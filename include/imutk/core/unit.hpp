#pragma once
// A channel's unit as a value: the text as written ("deg/s", "m s^-2", "°/s") and what the one table of unit names
// makes of it — the quantity and the factors to the reference units every conversion in the toolkit uses. Units
// are looked up here only (noise's datasheet and Kalibr units, the Kalman filter's deg/s and g); io gives every
// channel its Unit when it finishes reading a log.
#include <iosfwd>
#include <string>
#include <string_view>

namespace imutk {

// Standard gravity [m/s^2] (3rd CGPM, 1901): g, mg and micro-g conversions everywhere.
inline constexpr double standard_gravity = 9.80665;

enum class Quantity {
  angular_rate,  // gyro: deg/s, rad/s, deg/h
  acceleration,  // accelerometer: m/s^2, g, mg
  counts,        // raw sensor counts ("counts", "LSB"): a scale only the sensor's full-scale setting gives
  unknown,       // anything else, and no unit: native units only
};

class Unit {
 public:
  Unit() = default;
  // Implicit on purpose: unit text comes from headers, options and files, and a Unit loses none of it.
  Unit(std::string text);                              // NOLINT(google-explicit-constructor)
  Unit(const char* text) : Unit(std::string(text)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] const std::string& text() const noexcept { return text_; }
  [[nodiscard]] bool empty() const noexcept { return text_.empty(); }
  [[nodiscard]] Quantity quantity() const noexcept { return quantity_; }
  // One unit of this in the quantity's reference units: deg/s and rad/s for a rate, m/s^2 and g for an
  // acceleration; 0 for counts and unknown units.
  [[nodiscard]] double to_deg_per_s() const noexcept { return quantity_ == Quantity::angular_rate ? first_ : 0.0; }
  [[nodiscard]] double to_rad_per_s() const noexcept { return quantity_ == Quantity::angular_rate ? second_ : 0.0; }
  [[nodiscard]] double to_m_per_s2() const noexcept { return quantity_ == Quantity::acceleration ? first_ : 0.0; }
  [[nodiscard]] double to_g() const noexcept { return quantity_ == Quantity::acceleration ? second_ : 0.0; }

  bool operator==(const Unit& other) const { return text_ == other.text_; }

 private:
  std::string text_;
  Quantity quantity_ = Quantity::unknown;
  double first_ = 0.0;
  double second_ = 0.0;
};

// The text as written (tables, messages, test output).
std::ostream& operator<<(std::ostream& out, const Unit& units);

// "gyro", "accelerometer", "counts", "unknown".
[[nodiscard]] std::string_view to_string(Quantity quantity);

}  // namespace imutk
