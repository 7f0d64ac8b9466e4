#include "imutk/noise/slope.hpp"

#include <gtest/gtest.h>

#include "curve_support.hpp"
#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

NoiseModel single(Term term, double value) {
  NoiseModel model;
  model.channel = "gx";
  model.units = "deg/s";
  const Estimate e = test::value(value);
  model.set(term, {e});
  return model;
}

// On an exact single-term curve each line is read exactly, and no other term appears.
TEST(SlopeMethod, ReadsEachTermOnItsOwnLine) {
  for (auto [term, value] : {std::pair{Term::Q, 3e-3}, {Term::N, 0.01}, {Term::K, 2e-4}, {Term::R, 1e-6}}) {
    const SlopeResult r = slope_method(test::model_curve(single(term, value), 200.0, 3600.0));
    ASSERT_EQ(r.readings.size(), 1u) << to_string(term);
    EXPECT_EQ(r.readings.front().term, term);
    const std::optional<Estimate> estimate = r.model.get(term);
    ASSERT_TRUE(estimate);
    EXPECT_NEAR(estimate->value / value, 1.0, 1e-9) << to_string(term);
    EXPECT_GT(estimate->sigma, 0.0);
    EXPECT_EQ(estimate->units, native_units(term, "deg/s"));
  }
}

TEST(SlopeMethod, BiasInstabilityFromAnInteriorMinimum) {
  NoiseModel model = single(Term::N, 0.01);
  model.set(Term::B, {test::value(0.004)});
  model.set(Term::K, {test::value(1e-4)});
  const SlopeResult r = slope_method(test::model_curve(model, 200.0, 43200.0));
  ASSERT_TRUE(r.model.get(Term::B));
  // The minimum of the exact curve lies slightly above the flicker floor (white and walk still add there).
  EXPECT_GT(r.model.get(Term::B)->value, 0.004);
  EXPECT_LT(r.model.get(Term::B)->value, 0.004 * 1.15);
  // A falling curve has no minimum to read.
  const SlopeResult falling = slope_method(test::model_curve(single(Term::N, 0.01), 200.0, 3600.0));
  EXPECT_FALSE(falling.model.get(Term::B));
  EXPECT_FALSE(falling.notes.empty());
}

TEST(SlopeMethod, AbsentSlopesAreNotInvented) {
  // White plus flicker: no -1, +1/2 or +1 region.
  NoiseModel model = single(Term::N, 0.01);
  model.set(Term::B, {test::value(0.004)});
  const SlopeResult r = slope_method(test::model_curve(model, 200.0, 3600.0));
  EXPECT_TRUE(r.model.get(Term::N));
  EXPECT_FALSE(r.model.get(Term::Q) || r.model.get(Term::K) || r.model.get(Term::R));
  allan::AllanCurve mdev = test::model_curve(model, 200.0, 3600.0);
  mdev.deviation = allan::Deviation::mdev;
  EXPECT_THROW((void)slope_method(mdev), UsageError);
}

}  // namespace
}  // namespace imutk::noise
