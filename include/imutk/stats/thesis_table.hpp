#pragma once
// The founding study's published placement figures (Ramm and Sjöstedt, KTH 2015, Table 4.1: mean over six
// recordings of each recording's standard deviation and mean of the stationary tilt angle, degrees). Used where
// the project needs the study's noise levels as defaults (the demo data set, the balance prediction without a
// placement report); the analysis itself always recomputes them from data. They live with the placement
// statistics, the study's own module, not in the vocabulary every module shares.
#include <array>

namespace imutk::stats {

// The one condition of the study's design, as a factor and level like any other ("motor", "enabled").
struct PublishedCondition {
  const char* factor;
  const char* level;
};

struct PublishedPlacement {
  const char* position;
  PublishedCondition condition;
  const char* label;
  double std_deg;
  double mean_deg;
};

inline constexpr std::array<PublishedPlacement, 6> thesis_table_4_1{{
    {"A", {"motor", "enabled"}, "outer corner of the front face, next to the reaction wheel", 0.92, 44.19},
    {"B", {"motor", "enabled"}, "inner corner", 0.87, 44.44},
    {"C", {"motor", "enabled"}, "middle of the wall, inside", 0.59, 44.26},
    {"D", {"motor", "enabled"}, "centre of the middle wall, inside", 0.52, 44.00},
    {"E", {"motor", "enabled"}, "near the motor, inside", 0.42, 44.15},
    {"E", {"motor", "disabled"}, "near the motor, inside, motor off", 0.11, 44.40},
}};

}  // namespace imutk::stats
