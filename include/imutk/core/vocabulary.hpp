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

// One placement group. From placement-compare, `position` is the group's full name (placement and conditions,
// "E (motor disabled)") and `motor` is empty; hand-written files and the thesis' Table 4.1 give the placement and
// the motor state separately.
struct GroupId {
  std::string position;  // "A" .. "E", or the group's full name
  std::string motor;     // the motor state when given apart from the name
  std::string label;     // free description
};

// The name a group goes by in tables, figures and comparisons: its position, with the motor state when it is given
// apart ("A (motor enabled)", "E (motor disabled)").
[[nodiscard]] std::string qualified_name(const GroupId& group);

// The accelerometer-angle noise measured at one placement: the group's pooled standard deviation [deg] with its
// 1-sigma (from the interval the placement statistics trust), as read from placement-compare's results.json.
struct PlacementNoise {
  GroupId group;
  Estimate angle_std;  // deg
};

}  // namespace imutk
