#include "imutk/sim/drive_response.hpp"

#include <cmath>

#include "imutk/core/error.hpp"

namespace imutk::sim {

DriveResponse::DriveResponse(double winding_rate, double lag) : winding_rate_(winding_rate), lag_(lag) {
  if (!(winding_rate > 0.0) || !(lag > 0.0) || std::abs(lag * winding_rate - 1.0) < 1e-6) {
    throw UsageError("DriveResponse: needs R/L > 0 and a lag > 0 other than L/R");
  }
}

void DriveResponse::restart(double t, double current, double target) { begin(t, current, current, target); }

void DriveResponse::hold(double t, double target) {
  const Value now = at(t);
  begin(t, now.current, now.lagged, target);
}

void DriveResponse::begin(double t, double current, double lagged, double target) {
  start_ = t;
  target_ = target;
  a_ = current - target;
  // Substituting s and g into g' = (s - g) / T: b (1/T - R/L) = a / T.
  const double inverse_lag = 1.0 / lag_;
  b_ = a_ * inverse_lag / (inverse_lag - winding_rate_);
  c_ = lagged - target - b_;
}

DriveResponse::Value DriveResponse::at(double t) const {
  const double elapsed = t - start_;
  const double e = std::exp(-elapsed * winding_rate_), f = std::exp(-elapsed / lag_);
  Value v;
  v.current = target_ + a_ * e;
  v.current_rate = -winding_rate_ * a_ * e;
  v.lagged = target_ + b_ * e + c_ * f;
  v.lagged_rate = (v.current - v.lagged) / lag_;
  return v;
}

}  // namespace imutk::sim
