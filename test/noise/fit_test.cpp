#include "imutk/noise/fit.hpp"

#include <gtest/gtest.h>

#include <random>

#include "curve_support.hpp"
#include "imutk/core/error.hpp"

namespace imutk::noise {
namespace {

using test::model_curve;
using test::value;

NoiseModel gyro(std::optional<double> q, std::optional<double> n, std::optional<double> b, std::optional<double> k,
                std::optional<double> r = std::nullopt) {
  NoiseModel model;
  model.channel = "gx";
  model.units = "deg/s";
  if (q) model.set(Term::Q, {value(*q)});
  if (n) model.set(Term::N, {value(*n)});
  if (b) model.set(Term::B, {value(*b)});
  if (k) model.set(Term::K, {value(*k)});
  if (r) model.set(Term::R, {value(*r)});
  return model;
}

TEST(NoiseFit, RecoversExactModelCurve) {
  const NoiseModel truth = gyro(std::nullopt, 0.01, 0.004, 2e-4);
  const FitResult result = fit(model_curve(truth, 200.0, 43200.0));
  ASSERT_TRUE(result.summary.converged) << result.summary.termination;
  ASSERT_TRUE(result.model.get(Term::N) && result.model.get(Term::B) && result.model.get(Term::K));
  EXPECT_FALSE(result.model.get(Term::Q));
  EXPECT_FALSE(result.model.get(Term::R));
  // The exact curve is read through the chi-squared bias correction, which is exact in expectation, not per point:
  // the remaining bias is a small fraction of the 1-sigma widths.
  EXPECT_NEAR(result.model.get(Term::N)->value / 0.01, 1.0, 0.01);
  EXPECT_NEAR(result.model.get(Term::B)->value / 0.004, 1.0, 0.05);
  EXPECT_NEAR(result.model.get(Term::K)->value / 2e-4, 1.0, 0.1);
  EXPECT_EQ(result.model.get(Term::N)->units, "deg/s*sqrt(s)");
  EXPECT_GT(result.model.get(Term::N)->sigma, 0.0);
}

TEST(NoiseFit, PureWhiteKeepsOnlyN) {
  std::mt19937_64 rng(7);
  const FitResult result = fit(model_curve(gyro(std::nullopt, 0.01, std::nullopt, std::nullopt), 200.0, 43200.0, &rng));
  EXPECT_TRUE(result.model.get(Term::N));
  EXPECT_FALSE(result.model.get(Term::Q) || result.model.get(Term::B) || result.model.get(Term::K) || result.model.get(Term::R));
  // Q, B, K, R each with one label: dropped, or unresolved when candidate sets of some weight hold it (the model
  // average, fit_average.hpp); terms not tried have neither.
  std::size_t unresolved = 0;
  for (const TermInclusion& t : result.summary.inclusion) unresolved += t.upper.has_value();
  EXPECT_EQ(result.summary.dropped.size() + unresolved, 4u);
  for (const TermInclusion& t : result.summary.inclusion)
    for (const DroppedTerm& d : result.summary.dropped) EXPECT_FALSE(t.upper && t.term == d.term) << to_string(d.term);
}

TEST(NoiseFit, PureRandomWalkKeepsOnlyK) {
  std::mt19937_64 rng(8);
  const FitResult result = fit(model_curve(gyro(std::nullopt, std::nullopt, std::nullopt, 1e-3), 200.0, 43200.0, &rng));
  EXPECT_TRUE(result.model.get(Term::K));
  EXPECT_FALSE(result.model.get(Term::Q) || result.model.get(Term::N) || result.model.get(Term::B) || result.model.get(Term::R));
}

// Calibration of the reported sigmas on independent chi-squared scatter (1 h at 200 Hz, every term visible): each
// true value inside its reported 2 sigma in at least 90 % of 200 seeded curves (95 % for exact Gaussian sigmas).
TEST(NoiseFit, SigmasAreCalibratedOnIndependentScatter) {
  const NoiseModel truth = gyro(2e-4, 0.01, 0.004, 1e-3);
  const double true_values[] = {2e-4, 0.01, 0.004, 1e-3};
  int inside[4] = {}, all_inside = 0;
  const int runs = 200;
  for (int seed = 0; seed < runs; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    const FitResult r = fit(model_curve(truth, 200.0, 3600.0, &rng));
    const std::optional<Estimate> estimates[] = {r.model.get(Term::Q), r.model.get(Term::N), r.model.get(Term::B), r.model.get(Term::K)};
    bool all = true;
    for (int j = 0; j < 4; ++j) {
      const bool in = estimates[j] && std::abs(estimates[j]->value - true_values[j]) <= 2.0 * estimates[j]->sigma;
      inside[j] += in;
      all = all && in;
    }
    all_inside += all;
  }
  for (int j = 0; j < 4; ++j) EXPECT_GE(inside[j], 0.9 * runs) << "term " << "QNBK"[j] << ": " << inside[j];
  // Jointly, four independent 95 % intervals cover all four about 81 % of the time.
  EXPECT_GE(all_inside, 0.75 * runs) << all_inside;
}

TEST(NoiseFit, FitRangeAndTermSetAreHonoured) {
  const NoiseModel truth = gyro(std::nullopt, 0.01, 0.004, 2e-4);
  FitOptions options;
  options.tau_max = 10.0;
  options.terms = parse_terms("N");
  const FitResult result = fit(model_curve(truth, 200.0, 43200.0), options);
  EXPECT_TRUE(result.model.get(Term::N));
  EXPECT_FALSE(result.model.get(Term::B) || result.model.get(Term::K));
  EXPECT_EQ(result.summary.points, 11);  // 5 ms .. 5.12 s
  EXPECT_GT(result.model.get(Term::N)->value, 0.01);  // flicker leaks into a white-only fit
}

TEST(NoiseFit, GaussMarkovTermIsRecovered) {
  NoiseModel truth = gyro(std::nullopt, 0.01, std::nullopt, std::nullopt);
  truth.set(Term::GM, {value(0.005), value(100.0, "s")});
  FitOptions options;
  options.terms = parse_terms("N,GM");
  const FitResult result = fit(model_curve(truth, 200.0, 43200.0), options);
  ASSERT_TRUE(result.model.has(Term::GM));
  EXPECT_NEAR(result.model.get(Term::GM)->value / 0.005, 1.0, 0.1);
  EXPECT_NEAR(result.model.get(Term::GM, parameter::correlation_time)->value / 100.0, 1.0, 0.2);
}

TEST(NoiseFit, BadFitsAreReported) {
  // Three points cannot support four parameters.
  allan::AllanCurve tiny = model_curve(gyro(std::nullopt, 0.01, 0.004, 2e-4), 200.0, 0.2);
  ASSERT_LE(tiny.points.size(), 3u);
  FitOptions options;
  options.eliminate = false;
  options.terms = parse_terms("N,B,K");
  const FitResult result = fit(tiny, options);
  bool too_few = false;
  for (const auto& w : result.summary.warnings) too_few = too_few || w.find("too few points") != std::string::npos;
  EXPECT_TRUE(too_few);

  // A curve no term set can describe (a bump) gives a poor-fit warning.
  allan::AllanCurve bump = model_curve(gyro(std::nullopt, 0.01, std::nullopt, std::nullopt), 200.0, 3600.0);
  for (std::size_t i = 0; i < bump.points.size(); ++i)
    if (i % 2) bump.points[i].dev *= 3.0;
  const FitResult poor = fit(bump);
  bool flagged = false;
  for (const auto& w : poor.summary.warnings) flagged = flagged || w.find("poor fit") != std::string::npos;
  EXPECT_TRUE(flagged);
  EXPECT_GT(poor.summary.reduced_chi2, 10.0);
}

TEST(NoiseFit, RejectsWhatItCannotFit) {
  allan::AllanCurve curve = model_curve(gyro(std::nullopt, 0.01, std::nullopt, std::nullopt), 200.0, 3600.0);
  FitOptions none;
  none.terms = TermSet::none();
  EXPECT_THROW((void)fit(curve, none), UsageError);
  FitOptions empty_range;
  empty_range.tau_min = 1e6;
  EXPECT_THROW((void)fit(curve, empty_range), InputError);
  curve.deviation = allan::Deviation::mdev;
  EXPECT_THROW((void)fit(curve), UsageError);
}

}  // namespace
}  // namespace imutk::noise
