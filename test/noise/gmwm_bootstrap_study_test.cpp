// Issue 20's coverage study of the GMWM's two uncertainties on short logs, where the asymptotic sigmas were found
// too narrow (README: 0-48 % at 10^4 samples, 74-86 % for 3 AR(1) at 10^5): generated composite logs with known
// models, over seeds, estimated with the true terms; per parameter the share of seeds whose 2-sigma interval holds
// the truth, with the asymptotic sigma and with the parametric bootstrap's (gmwm_bootstrap.hpp, 100 replicates) of
// the same fit. The table is printed for the README.
// 50 seeds in the Release build; 3 under the sanitizers (20 replicates), where the study only runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "composite_process.hpp"
#include "imutk/noise/gmwm_selection.hpp"
#include "sanitized_build.hpp"

namespace imutk::noise {
namespace {

constexpr int seeds = test::sanitized_build ? 3 : 50;

struct Cover {
  int reported = 0, asymptotic = 0, bootstrap = 0;
};

TermSet terms_of(const NoiseModel& m) {
  TermSet s = TermSet::none();
  for (const auto& [term, values] : m.terms) s.insert(term);
  return s;
}

// Kept whole: the loop over seeds and the table it prints share the tallies.
std::map<std::string, Cover> run_case(const char* title, const test::CompositeSpec& spec, std::size_t samples) {
  const NoiseModel truth = spec.model();
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = terms_of(truth);
  options.uncertainty = GmwmUncertainty::bootstrap;
  if (test::sanitized_build) options.bootstrap.replicates = 20;
  std::map<std::string, Cover> cover;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::vector<double> y = test::simulate(spec, samples, 5000 + static_cast<std::uint64_t>(seed));
    const GmwmSelection s = gmwm_select(y, spec.rate_hz, "g", "deg/s", options);
    if (!s.bootstrap) continue;  // the asymptotic covariance was singular: no sigmas to judge
    for (const GmwmParameterSigma& p : s.bootstrap->parameters) {
      const auto t = truth.get(p.term, p.parameter);
      if (!t) continue;
      std::string name(to_string(p.term));
      if (p.parameter) name.append(" ").append(info(p.term).parameters[p.parameter].label);
      const double error = std::abs(s.selected.model.get(p.term, p.parameter)->value - t->value);
      EXPECT_TRUE(std::isfinite(p.bootstrap) && p.bootstrap >= 0.0) << name;
      Cover& c = cover[name];
      ++c.reported;
      c.asymptotic += error <= 2.0 * p.asymptotic;
      c.bootstrap += error <= 2.0 * p.bootstrap;
    }
  }
  std::printf("GMWM uncertainty study, %s, %d seeds of %zu samples: 2-sigma cover asymptotic / bootstrap (seeds)\n",
              title, seeds, samples);
  for (const auto& [name, c] : cover)
    std::printf("  %-20s %5.0f %% / %5.0f %% (%d)\n", name.c_str(), 100.0 * c.asymptotic / c.reported,
                100.0 * c.bootstrap / c.reported, c.reported);
  return cover;
}

// Every parameter reported on at least half the seeds has a bootstrap cover of at least 86 % (95 % less 2.5
// binomial standard deviations of 50 seeds), and never below the asymptotic one by more than one seed.
void check(const std::map<std::string, Cover>& cover) {
  if (test::sanitized_build) return;
  for (const auto& [name, c] : cover) {
    if (2 * c.reported < seeds) continue;
    EXPECT_GE(100 * c.bootstrap, 86 * c.reported) << name;
    EXPECT_GE(c.bootstrap + 1, c.asymptotic) << name;
  }
}

test::CompositeSpec composite(std::vector<std::pair<double, double>> ar1) {
  test::CompositeSpec s;
  s.white = 0.005;
  s.walk = 1e-4;
  s.ar1 = std::move(ar1);
  return s;
}

TEST(GmwmBootstrapStudy, TwoGaussMarkovAtTenThousandSamples) {
  check(run_case("2 AR(1) + WN + RW", composite({{0.003, 0.5}, {0.002, 20.0}}), 10'000));
}

TEST(GmwmBootstrapStudy, ThreeGaussMarkovAtTenThousandSamples) {
  check(run_case("3 AR(1) + WN + RW", composite({{0.003, 0.5}, {0.002, 5.0}, {0.0015, 60.0}}), 10'000));
}

TEST(GmwmBootstrapStudy, ThreeGaussMarkovAtAHundredThousandSamples) {
  check(run_case("3 AR(1) + WN + RW", composite({{0.003, 0.5}, {0.002, 5.0}, {0.0015, 60.0}}), 100'000));
}

}  // namespace
}  // namespace imutk::noise
