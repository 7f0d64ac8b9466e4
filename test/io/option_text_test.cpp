#include "imutk/io/option_text.hpp"

#include <gtest/gtest.h>

#include "imutk/core/error.hpp"

namespace imutk::io {
namespace {

TEST(OptionText, ScaleIsOneFactorOrOnePerChannel) {
  ReadOptions all;
  parse_scale("1/131", all);
  EXPECT_DOUBLE_EQ(*all.scale, 1.0 / 131.0);
  ReadOptions each;
  parse_scale("gx=0.5, gy = 1/4", each);
  EXPECT_DOUBLE_EQ(each.channel_scale.at("gx"), 0.5);
  EXPECT_DOUBLE_EQ(each.channel_scale.at("gy"), 0.25);
  EXPECT_FALSE(each.scale);
  ReadOptions untouched;
  parse_scale("", untouched);
  EXPECT_FALSE(untouched.scale);
  for (const char* bad : {"0", "-2", "abc", "1/0", "inf", "gx=0", "=2", "gx=", "gx=2,gy"}) {
    ReadOptions options;
    EXPECT_THROW(parse_scale(bad, options), UsageError) << bad;
  }
}

TEST(OptionText, UnitsAreOneForAllOrOnePerChannel) {
  ReadOptions all;
  parse_units("deg/s", all);
  EXPECT_EQ(all.units, "deg/s");
  EXPECT_TRUE(all.channel_units.empty());
  ReadOptions each;
  parse_units("gx=rad/s, ax = m/s^2", each);
  EXPECT_EQ(each.channel_units.at("gx"), "rad/s");
  EXPECT_EQ(each.channel_units.at("ax"), "m/s^2");
  EXPECT_TRUE(each.units.empty());
  for (const char* bad : {"gx=", "=deg/s", "gx=deg/s,ay"}) {
    ReadOptions options;
    EXPECT_THROW(parse_units(bad, options), UsageError) << bad;
  }
}

TEST(OptionText, TimeUnits) {
  EXPECT_EQ(parse_time_unit("us"), TimeUnit::us);
  EXPECT_EQ(parse_time_unit("ns"), TimeUnit::ns);
  EXPECT_THROW((void)parse_time_unit("hours"), UsageError);
}

}  // namespace
}  // namespace imutk::io
