// The model average (fit_average.hpp) on hand-made candidates: a sinusoid's amplitude sigma grows by the spread of
// the candidates as a term's does, counting 0 where a candidate lacks the line.
#include <gtest/gtest.h>

#include <cmath>

#include "../../src/noise/fit_average.hpp"

namespace imutk::noise::detail {
namespace {

NoiseModel with_line(double amplitude, double sigma) {
  NoiseModel m;
  m.units = "deg/s";
  m.set(Term::N, {Estimate{0.01, 0.0001, "deg/s*sqrt(s)"}});
  if (amplitude > 0.0) m.sinusoids = {{{amplitude, sigma, "deg/s"}, 0.56, 0.01}};
  return m;
}

WeightedModel candidate(NoiseModel model, double weight) {
  TermSet terms = TermSet::none();
  terms.insert(Term::N);
  std::vector<double> lines;
  for (const Sinusoid& s : model.sinusoids) lines.push_back(s.frequency);
  return {std::move(model), terms, lines, weight, 10.0, static_cast<int>(1 + lines.size())};
}

TEST(ModelAverage, LineAmplitudeSigmaTakesTheCandidatesSpread) {
  TermSet tried = TermSet::none();
  tried.insert(Term::N);
  // 0.6 of the weight on a candidate with the line at 0.012, 0.4 on one without it.
  NoiseModel selected = with_line(0.01, 0.001);
  FitSummary summary;
  apply_model_average({candidate(with_line(0.012, 0.001), 0.6), candidate(with_line(0.0, 0.0), 0.4)}, tried,
                      selected, summary);
  const double spread = 0.6 * 0.002 * 0.002 + 0.4 * 0.01 * 0.01;
  ASSERT_EQ(selected.sinusoids.size(), 1u);
  EXPECT_NEAR(selected.sinusoids[0].amplitude.sigma, std::sqrt(0.001 * 0.001 + spread), 1e-15);
  EXPECT_DOUBLE_EQ(selected.sinusoids[0].amplitude.value, 0.01);  // the selected model keeps its value

  // Candidates that agree on the amplitude leave its sigma as it was.
  NoiseModel agreed = with_line(0.01, 0.001);
  FitSummary quiet;
  apply_model_average({candidate(with_line(0.01, 0.001), 0.7), candidate(with_line(0.01, 0.002), 0.3)}, tried, agreed,
                      quiet);
  EXPECT_DOUBLE_EQ(agreed.sinusoids[0].amplitude.sigma, 0.001);
}

}  // namespace
}  // namespace imutk::noise::detail
