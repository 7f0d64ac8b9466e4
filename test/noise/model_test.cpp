#include "imutk/noise/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

// Direct evaluation of the Gauss-Markov bracket in long double, as the reference for the series branch.
double shape_reference(double x) {
  const long double lx = x;
  return static_cast<double>((2.0L * lx - 3.0L + 4.0L * std::exp(-lx) - std::exp(-2.0L * lx)) / (lx * lx));
}

TEST(NoiseModel, PowerLawTermsFollowIeee952Coefficients) {
  EXPECT_DOUBLE_EQ(term_variance(Term::Q, 2.0, 3.0), 3.0 * 4.0 / 9.0);
  EXPECT_DOUBLE_EQ(term_variance(Term::N, 2.0, 4.0), 1.0);
  EXPECT_NEAR(std::sqrt(term_variance(Term::B, 1.0, 123.0)), 0.6643, 1e-4);  // the 0.664 of the slope method
  EXPECT_DOUBLE_EQ(term_variance(Term::K, 3.0, 3.0), 9.0);                  // K read at tau = 3
  EXPECT_DOUBLE_EQ(term_variance(Term::R, 2.0, std::sqrt(2.0)), 4.0);       // R read at tau = sqrt 2
}

// One coefficient for the flicker-FM floor everywhere (fit, slope method, tuning, simulator): the same double as the
// expressions it replaced, the sim's std::log(2.0) spelling included, so no figure moves.
TEST(NoiseModel, BiasInstabilityCoefficientIsTwoLnTwoOverPi) {
  volatile double two = 2.0;  // not folded by the compiler: the library's log at run time
  EXPECT_EQ(bias_instability_avar_per_b2, 2.0 * std::log(two) / std::numbers::pi);
  EXPECT_NEAR(std::sqrt(bias_instability_avar_per_b2), 0.66428, 1e-5);
  EXPECT_EQ(term_variance(Term::B, 3.0, 10.0), bias_instability_avar_per_b2 * 9.0);
}

TEST(NoiseModel, GaussMarkovShapeIsContinuousAndHasItsAsymptotes) {
  // Series (x < 0.5) and closed form (x >= 0.5) against a long-double evaluation, accurate to 1e-12 for x >= 0.01.
  for (double x : {1e-2, 0.1, 0.3, 0.49, 0.4999, 0.5, 0.51, 1.0, 5.0})
    EXPECT_NEAR(gauss_markov_shape(x) / shape_reference(x), 1.0, 1e-11) << "x = " << x;
  // tau << T: like rate random walk with K^2 = 2 sigma^2 / T, i.e. g ~ 2x/3.
  EXPECT_NEAR(gauss_markov_shape(1e-6) / (2e-6 / 3.0), 1.0, 1e-5);
  // tau >> T: like white noise with N^2 = 2 sigma^2 T, i.e. g ~ 2/x.
  EXPECT_NEAR(gauss_markov_shape(1e4) / (2.0 / 1e4), 1.0, 2e-4);
  // The Allan deviation of a first-order Markov process peaks at about 0.618 sigma at tau = 1.89 T.
  double peak = 0.0, at = 0.0;
  for (double x = 0.5; x < 5.0; x += 1e-3)
    if (gauss_markov_shape(x) > peak) peak = gauss_markov_shape(x), at = x;
  EXPECT_NEAR(std::sqrt(peak), 0.618, 1e-3);
  EXPECT_NEAR(at, 1.89, 0.01);
}

TEST(NoiseModel, AllanVarianceSumsPresentTermsOnly) {
  NoiseModel model;
  model.units = "deg/s";
  EXPECT_EQ(allan_variance(model, 1.0), 0.0);
  model.set(Term::N, {Estimate{0.01, 0, ""}});
  model.set(Term::K, {Estimate{0.001, 0, ""}});
  EXPECT_DOUBLE_EQ(allan_variance(model, 4.0), 1e-4 / 4.0 + 1e-6 * 4.0 / 3.0);
  model.set(Term::GM, {{0.1, 0, ""}, {10.0, 0, "s"}});
  EXPECT_NEAR(allan_variance(model, 10.0), 1e-4 / 10.0 + 1e-6 * 10.0 / 3.0 + 0.01 * shape_reference(1.0), 1e-15);
}

TEST(NoiseModel, TermsParseAndPrint) {
  EXPECT_EQ(to_string(parse_terms("q, n,GM")), "Q,N,GM");
  EXPECT_EQ(parse_terms("Q,N,B,K,R"), TermSet::power_law());
  EXPECT_EQ(parse_terms("N,K").size(), 2);
  EXPECT_THROW((void)parse_terms("N,X"), UsageError);
  EXPECT_THROW((void)parse_terms(""), UsageError);
  EXPECT_EQ(native_units(Term::N, "deg/s"), "deg/s*sqrt(s)");
  EXPECT_EQ(native_units(Term::K, "m/s^2"), "m/s^2/sqrt(s)");
}

// The closed form against the direct sum it replaces: AVAR(m) = s^2 [4 D(m) - D(2m)] / (2 m^2),
// D(m) = m + 2 sum_{k<m} (m - k) phi^k, s^2 = n^2 (1 - phi) / (tau0 (1 + phi)).
TEST(NoiseModel, FilteredWhiteVarianceMatchesTheDirectSumAndTendsToWhite) {
  const double tau0 = 0.01, n = 0.02;
  for (double time_constant : {0.0006, 0.004, 0.01, 0.05, 0.4}) {
    const double phi = std::exp(-tau0 / time_constant);
    const auto d = [&](long m) {
      double sum = static_cast<double>(m);
      for (long k = 1; k < m; ++k) sum += 2.0 * static_cast<double>(m - k) * std::pow(phi, static_cast<double>(k));
      return sum;
    };
    const double s2 = n * n * (1.0 - phi) / (tau0 * (1.0 + phi));
    for (long m : {1L, 2L, 3L, 8L, 100L, 1000L}) {
      const double direct = s2 * (4.0 * d(m) - d(2 * m)) / (2.0 * double(m) * double(m));
      EXPECT_NEAR(filtered_white_variance(n, time_constant, double(m) * tau0, tau0) / direct, 1.0, 1e-9)
          << "T " << time_constant << ", m " << m;
    }
    // Far beyond the filter the curve is the white noise it was given.
    EXPECT_NEAR(filtered_white_variance(n, time_constant, 1e5 * tau0, tau0) / (n * n / (1e5 * tau0)), 1.0, 1e-3);
  }
  NoiseModel model;
  model.set(Term::N, {Estimate{n, 0.0, "deg/s*sqrt(s)"}});
  model.set(Term::LP, {Estimate{5.0, 0.0, "Hz"}});
  model.sample_interval = tau0;
  EXPECT_LT(allan_variance(model, tau0), n * n / tau0);  // the filter lowers the first tau
  EXPECT_THROW((void)parse_terms("LP"), UsageError);     // a filter needs the white noise it shapes
  EXPECT_EQ(to_string(parse_terms("gm2,lp,n")), "N,GM2,LP");
}

}  // namespace
}  // namespace imutk::noise
