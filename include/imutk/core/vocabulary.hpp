#pragma once
// The value types every module shares, so that no module takes another's internal types in its public API:
// an interval, an estimate with its 1-sigma and units, the identity of a placement group with its one display
// name, and the per-placement noise that the placement statistics hand to the Kalman tuning and the balance
// simulation. The noise model itself (IEEE 952 terms of one channel) is noise/model.hpp, built on Estimate.
#include <string>
#include <vector>

namespace imutk {

// A closed interval [lo, hi] (a confidence interval unless said otherwise).
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// Where an estimate stopped on a limit of the estimator's search range (a correlation time at twice the last tau, a
// filter at its slowest): the value is then that limit, not a measurement, and carries no sigma.
enum class RangeLimit { none, lower, upper };

struct Estimate {
  double value = 0.0;
  double sigma = 0.0;  // 1-sigma uncertainty; 0 when the estimator gives none
  std::string units;   // e.g. "deg/s*sqrt(s)"
  RangeLimit limit = RangeLimit::none;  // not none: value is the limit it ended on, sigma 0
};

// "lower" / "upper" ("" for none), as the outputs name a limit.
[[nodiscard]] inline const char* to_string(RangeLimit limit) {
  return limit == RangeLimit::lower ? "lower" : limit == RangeLimit::upper ? "upper" : "";
}

// " (upper limit)" after a value that ended on a limit, "" otherwise: how the tables, legends and notes mark it.
[[nodiscard]] inline std::string limit_note(RangeLimit limit) {
  return limit == RangeLimit::none ? std::string() : std::string(" (") + to_string(limit) + " limit)";
}

// The limit a decreasing function of the parameter ends on (a bandwidth 1/(2 pi T) from its time constant T).
[[nodiscard]] inline RangeLimit opposite(RangeLimit limit) {
  return limit == RangeLimit::lower ? RangeLimit::upper : limit == RangeLimit::upper ? RangeLimit::lower : limit;
}

// One condition a group was recorded under: a factor of the study and its level ("motor", "disabled").
struct GroupCondition {
  std::string factor;
  std::string level;
  bool operator==(const GroupCondition&) const = default;
};

// One placement group: the placement, and the conditions its name carries. A study names a group by the
// conditions that are not at their reference level (a placement-compare study: the factor's first level in the
// manifest; a file without a design: the first group's level), so "A" and "E (motor disabled)" in the thesis
// study, whose motor state is an ordinary condition like any other factor.
struct GroupId {
  std::string position;  // the placement: "A" .. "E", "arm"
  std::string label;     // free description
  std::vector<GroupCondition> conditions;  // the conditions the name carries, in the study's factor order
};

// The name a group goes by in tables, figures, comparisons, headers and reports: its placement followed by the
// conditions the name carries ("A", "E (motor disabled)", "P (mount tape, temperature 40)").
// The only place a group's display name is built.
[[nodiscard]] std::string qualified_name(const GroupId& group);

// The accelerometer-angle noise measured at one placement: the group's pooled standard deviation [deg] with its
// 1-sigma (from the interval the placement statistics trust), as read from placement-compare's results.json.
struct PlacementNoise {
  GroupId group;
  Estimate angle_std;  // deg
};

}  // namespace imutk
