#pragma once
// The exact response of an ideal R-L winding to a voltage held between control instants (zero-order hold),
//   s' = (v_k / R - s) R / L,
// and of that current through a first-order lag of time constant T,
//   g' = (s - g) / T,
// both solved in closed form on each held segment and continuous across segments. PlantIntegrator subtracts
// them from the state so that CVODE does not have to resolve the winding's fast transient (integrator.hpp).
namespace imutk::sim {

class DriveResponse {
 public:
  struct Value {
    double current = 0.0;       // s, A
    double current_rate = 0.0;  // s', A/s
    double lagged = 0.0;        // g, A
    double lagged_rate = 0.0;   // g', A/s
  };

  // winding_rate = R / L (1/s); lag = T (s), different from L / R.
  DriveResponse(double winding_rate, double lag);

  // A new start at time t with s = g = current, the winding driven towards target = v / R.
  void restart(double t, double current, double target);
  // The drive changes at time t: s and g go on from their values there, towards the new target.
  void hold(double t, double target);

  [[nodiscard]] Value at(double t) const;
  [[nodiscard]] double lag() const noexcept { return lag_; }

 private:
  void begin(double t, double current, double lagged, double target);
  double winding_rate_, lag_;
  double start_ = 0.0, target_ = 0.0;
  // On the segment, with e = exp(-(t - start) R / L), f = exp(-(t - start) / T):
  //   s = target + a e,  g = target + b e + c f.
  double a_ = 0.0, b_ = 0.0, c_ = 0.0;
};

}  // namespace imutk::sim
