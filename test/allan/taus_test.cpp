#include "imutk/allan/taus.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

using Factors = std::vector<long>;

TEST(Taus, OctaveAndDecadeGrids) {
  EXPECT_EQ(averaging_factors("octave", 1.0, 100, 1000), (Factors{1, 2, 4, 8, 16, 32, 64}));
  EXPECT_EQ(averaging_factors("octave", 1.0, 128, 1000), (Factors{1, 2, 4, 8, 16, 32, 64, 128}));
  EXPECT_EQ(averaging_factors("decade", 200.0, 500, 1000),
            (Factors{1, 2, 4, 10, 20, 40, 100, 200, 400}));
  EXPECT_EQ(averaging_factors("decade", 1.0, 1, 10), (Factors{1}));
}

TEST(Taus, AllIsEveryFactorAndRefusedOnLongLogs) {
  EXPECT_EQ(averaging_factors("all", 1.0, 5, 11), (Factors{1, 2, 3, 4, 5}));
  EXPECT_NO_THROW((void)averaging_factors("all", 1.0, 5, all_taus_sample_limit));
  try {
    (void)averaging_factors("all", 200.0, 4'000'000, 8'640'000);
    FAIL() << "all accepted on 8.64 M samples";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("log:"), std::string::npos) << e.what();
  }
}

TEST(Taus, LogGridIsDeduplicatedToIntegers) {
  // 10^(k/10) = 1, 1.26, 1.58, 2.0, 2.5, 3.2, 4.0, 5.0, 6.3, 7.9, 10, 12.6, ...
  EXPECT_EQ(averaging_factors("log:10", 1.0, 20, 1000), (Factors{1, 2, 3, 4, 5, 6, 8, 10, 13, 16, 20}));
  EXPECT_EQ(averaging_factors("log:1", 1.0, 5000, 100000), (Factors{1, 10, 100, 1000}));
  const Factors dense = averaging_factors("log:100", 1.0, 1'000'000, 10'000'000);
  for (std::size_t i = 1; i < dense.size(); ++i) ASSERT_LT(dense[i - 1], dense[i]);
  EXPECT_EQ(dense.front(), 1);
  EXPECT_EQ(dense.back(), 1'000'000);
}

TEST(Taus, ExplicitTausAreConvertedWithTheRate) {
  EXPECT_EQ(averaging_factors("0.005,1,0.01,1", 200.0, 10000, 100000), (Factors{1, 2, 200}));
  EXPECT_EQ(averaging_factors("0.1,0.3,0.7", 10.0, 100, 1000), (Factors{1, 3, 7}));  // 0.3 * 10 rounds to 3
  const TauGrid grid = TauGrid::parse("1e-2,2.5");
  EXPECT_EQ(grid.kind(), TauGrid::Kind::explicit_taus);
  EXPECT_EQ(grid.taus_s(), (std::vector<double>{0.01, 2.5}));
}

TEST(Taus, BadSpecificationsAreUsageErrors) {
  for (const char* spec : {"", "octaves", "log:", "log:0", "log:x", "log:-3", "1,,2", "1,abc", "-1", "0", "1,",
                           "nan", "inf"}) {
    EXPECT_THROW((void)TauGrid::parse(spec), UsageError) << "'" << spec << "'";
  }
  // Not a multiple of the sample interval, below it, or beyond the largest computable factor.
  EXPECT_THROW((void)averaging_factors("0.0075", 200.0, 1000, 10000), UsageError);
  EXPECT_THROW((void)averaging_factors("0.001", 200.0, 1000, 10000), UsageError);
  EXPECT_THROW((void)averaging_factors("10", 200.0, 1000, 10000), UsageError);
  EXPECT_THROW((void)averaging_factors("octave", 0.0, 1000, 10000), UsageError);
}


// Finding 5 of issue 13: --taus 1e300 converted 1e302 to long ("averaging factor -9223372036854775808").
TEST(Taus, HugeTauIsRefusedWithItsFactorAsANumber) {
  try {
    (void)averaging_factors("1e300", 100.0, 1000, 10000);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("needs averaging factor 1e+302, above the largest computable, 1000"), std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace imutk::allan
