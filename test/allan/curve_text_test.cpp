#include "imutk/allan/curve_text.hpp"

#include <gtest/gtest.h>

namespace imutk::allan {
namespace {

AllanCurve curve(std::string channel, std::string units) {
  AllanCurve c;
  c.channel = std::move(channel);
  c.units = std::move(units);
  c.deviation = Deviation::mdev;
  c.points = {{0.1, 10, 990, 0.25, 0.2, 0.3, -1, 12.5}};
  return c;
}

TEST(CurveText, CsvRowsInShortestFormWithNamesQuotedAndDefused) {
  const std::string csv = format_csv({curve("gx", "deg/s"), curve("=cmd|x", "a,b")});
  EXPECT_EQ(csv,
            "channel,units,deviation,data_type,tau,m,n,dev,lo,hi,alpha,edf\n"
            "gx,deg/s,mdev,rate,0.1,10,990,0.25,0.2,0.3,-1,12.5\n"
            "'=cmd|x,\"a,b\",mdev,rate,0.1,10,990,0.25,0.2,0.3,-1,12.5\n");
}

TEST(CurveText, TableBlockPerCurve) {
  const std::string table = format_table({curve("gx", "deg/s"), curve("gy", "")});
  EXPECT_NE(table.find("\ngx [deg/s]  MDEV  (rate data)\n"), std::string::npos) << table;
  EXPECT_NE(table.find("\ngy  MDEV  (rate data)\n"), std::string::npos) << table;
  EXPECT_NE(table.find(" 1.00000e-01         10        990    -1      12.5  2.00000e-01  2.50000e-01  3.00000e-01\n"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace imutk::allan
