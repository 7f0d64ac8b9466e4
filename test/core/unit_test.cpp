// The one table of unit names: every spelling the readers meet, the factors to the reference units, and the
// names that were once known to only one of the noise and Kalman conversions.
#include "imutk/core/unit.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace imutk {
namespace {

TEST(Unit, SpellingsOfOneUnitAreOneUnit) {
  for (const char* text : {"deg/s", "\xC2\xB0/s", "dps", "deg/sec", "DEG / S", "deg s^-1", "degrees/s"}) {
    const Unit u(text);
    EXPECT_EQ(u.quantity(), Quantity::angular_rate) << text;
    EXPECT_EQ(u.to_deg_per_s(), 1.0) << text;
    EXPECT_EQ(u.text(), text);  // the text stays as written
  }
  for (const char* text : {"rad/s", "rad s^-1", "rad/sec"}) {
    EXPECT_EQ(Unit(text).quantity(), Quantity::angular_rate) << text;
    EXPECT_EQ(Unit(text).to_rad_per_s(), 1.0) << text;
  }
  for (const char* text : {"m/s^2", "m/s2", "m s^-2", "m/s\xC2\xB2", "m/s/s", "m/sec^2"}) {
    EXPECT_EQ(Unit(text).quantity(), Quantity::acceleration) << text;
    EXPECT_EQ(Unit(text).to_m_per_s2(), 1.0) << text;
  }
  for (const char* text : {"counts", "LSB", "lsb"}) EXPECT_EQ(Unit(text).quantity(), Quantity::counts) << text;
  for (const char* text : {"", "deg", "V", "m/s"}) EXPECT_EQ(Unit(text).quantity(), Quantity::unknown) << text;
}

TEST(Unit, FactorsToTheReferenceUnits) {
  EXPECT_DOUBLE_EQ(Unit("rad/s").to_deg_per_s(), 180.0 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(Unit("deg/s").to_rad_per_s(), std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(Unit("deg/h").to_deg_per_s(), 1.0 / 3600.0);
  EXPECT_DOUBLE_EQ(Unit("g").to_m_per_s2(), 9.80665);
  EXPECT_DOUBLE_EQ(Unit("mg").to_g(), 1e-3);
  EXPECT_DOUBLE_EQ(Unit("mg").to_m_per_s2(), 9.80665e-3);
  EXPECT_DOUBLE_EQ(Unit("m/s^2").to_g(), 1.0 / 9.80665);
  // A factor of another quantity is 0, never a silent 1.
  EXPECT_EQ(Unit("deg/s").to_g(), 0.0);
  EXPECT_EQ(Unit("counts").to_deg_per_s(), 0.0);
  EXPECT_EQ(Unit("m/s^2").to_rad_per_s(), 0.0);
}

TEST(Unit, ComparesByText) {
  EXPECT_EQ(Unit("deg/s"), Unit("deg/s"));
  EXPECT_NE(Unit("deg/s"), Unit("dps"));  // one quantity, but the text a file gave is kept apart
  EXPECT_TRUE(Unit().empty());
  EXPECT_EQ(to_string(Quantity::acceleration), "accelerometer");
}

}  // namespace
}  // namespace imutk
