#pragma once
// The value types every module shares, so that no module takes another's internal types in its public API:
// an interval, an estimate with its 1-sigma and units, the identity of a placement group, and the per-placement
// noise that the placement statistics hand to the Kalman tuning and the balance simulation. The noise model
// itself (IEEE 952 terms of one channel) is noise/model.hpp, built on Estimate.
#include <string>

namespace imutk {

// A closed interval [lo, hi] (a confidence interval unless said otherwise).
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

struct Estimate {
  double value = 0.0;
  double sigma = 0.0;  // 1-sigma uncertainty; 0 when the estimator gives none
  std::string units;   // e.g. "deg/s*sqrt(s)"
};

// One placement group: where the IMU sat and under which motor condition ("enabled" / "disabled").
struct GroupId {
  std::string position;  // "A" .. "E"
  std::string motor;
  std::string label;     // free description
};

// The one name a group goes by in tables, findings and comparisons: "A", or "E (motor disabled)".
[[nodiscard]] std::string display_name(const GroupId& group);
// The name that always states the motor condition (best / worst of a balance prediction): "A (motor enabled)".
[[nodiscard]] std::string qualified_name(const GroupId& group);
// The compact label of the balance-prediction tables and figures: "A", or "E (motor off)".
[[nodiscard]] std::string compact_name(const GroupId& group);

// The accelerometer-angle noise measured at one placement: the group's pooled standard deviation [deg] with its
// 1-sigma (from the interval the placement statistics trust), as read from placement-compare's results.json.
struct PlacementNoise {
  GroupId group;
  Estimate angle_std;  // deg
};

}  // namespace imutk
