#include "column_names.hpp"

#include <gtest/gtest.h>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {
namespace {

TEST(ColumnNames, SplitsBracketedUnits) {
  const auto euroc = split_column_name("#timestamp [ns]");
  EXPECT_EQ(euroc.name, "timestamp");
  EXPECT_EQ(euroc.units, "ns");
  const auto rate = split_column_name(" w_RS_S_x [rad s^-1] ");
  EXPECT_EQ(rate.name, "w_RS_S_x");
  EXPECT_EQ(rate.units, "rad s^-1");
  const auto plain = split_column_name("\"gx\"");
  EXPECT_EQ(plain.name, "gx");
  EXPECT_EQ(plain.units, "");
}

// Issue 21: `"c,d"` gave the channels `"c` and `d"`, and `"a""b"` kept both quotes.
TEST(ColumnNames, QuotedFieldsFollowRfc4180) {
  EXPECT_EQ(split_column_name("\"c,d\"").name, "c,d");
  EXPECT_EQ(split_column_name("\"a\"\"b\"").name, "a\"b");
  EXPECT_EQ(split_column_name("\"\"\"\"").name, "\"");
  const auto units = split_column_name("\"gyro, x [deg/s]\"");
  EXPECT_EQ(units.name, "gyro, x");
  EXPECT_EQ(units.units, "deg/s");
  EXPECT_EQ(split_column_name("a\"b").name, "a\"b");     // a quote inside an unquoted field is text
  EXPECT_EQ(split_column_name("\"open").name, "open");  // never closed: runs to the end
}

TEST(ColumnNames, RecognisesTimeNames) {
  for (const char* name : {"t", "time", "Time", "TIMESTAMP", "time_s", "time_ms", "t_us", "timestamp_ns", "seconds"})
    EXPECT_TRUE(is_time_name(name)) << name;
  for (const char* name : {"gx", "tx", "timer", "gyro_s", "seconds_ms", ""}) EXPECT_FALSE(is_time_name(name)) << name;
  EXPECT_EQ(time_unit_from_name("time_ms"), TimeUnit::ms);
  EXPECT_EQ(time_unit_from_name("timestamp_ns"), TimeUnit::ns);
  EXPECT_EQ(time_unit_from_name("time"), std::nullopt);
  EXPECT_EQ(time_unit_from_name("gyro_ms"), std::nullopt);
}

TEST(ColumnNames, ParsesTimeUnits) {
  EXPECT_EQ(time_unit_from_text("s"), TimeUnit::s);
  EXPECT_EQ(time_unit_from_text(" sec "), TimeUnit::s);
  EXPECT_EQ(time_unit_from_text("MS"), TimeUnit::ms);
  EXPECT_EQ(time_unit_from_text("\xC2\xB5s"), TimeUnit::us);
  EXPECT_EQ(time_unit_from_text("ns"), TimeUnit::ns);
  EXPECT_EQ(time_unit_from_text("min"), std::nullopt);
  EXPECT_DOUBLE_EQ(seconds_per(TimeUnit::us), 1e-6);
  EXPECT_EQ(join_names({"a", "b"}), "a, b");
}

}  // namespace
}  // namespace imutk::io::detail
