// Issue 20's simulation study: generated composite logs with known models, over seeds, estimated by the GMWM (the
// true term set, so every parameter is reported) and by the Allan fit (the same terms, none eliminated) on the same
// logs. Per parameter: the median relative bias and the share of seeds whose 2-sigma interval holds the truth.
// Cases: 2 AR(1) + WN + RW, the same through a 30 Hz first-order low-pass, and 3 AR(1) + WN + RW (0.5, 5, 60 s; the Allan fit has
// no third Gauss-Markov term: GMWM only). 100 Hz, 10^5 samples. Then the consistency check: the spread of the
// GMWM's estimates at 10^4 and 10^5 samples. The table is printed for the README; bench/gmwm_bench.cpp has the
// 10^6-sample figures.
// 50 seeds in the Release build (about 15 s here); 4 under the sanitizers, where the assertions only check that the
// study runs and the estimates are finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "composite_process.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/fit.hpp"
#include "imutk/noise/gmwm_selection.hpp"
#include "sanitized_build.hpp"
#include "study_support.hpp"

namespace imutk::noise {
namespace {

using study_support::allan_fit;
using study_support::median;

constexpr int seeds = test::sanitized_build ? 4 : 50;
constexpr std::size_t samples = 100'000;

struct Tally {
  std::vector<double> relative;  // estimate / truth - 1
  int covered = 0, reported = 0;
};
using Tallies = std::map<std::string, Tally>;

void count(Tallies& tallies, const std::string& name, const NoiseModel& model, Term term, std::size_t p, double truth) {
  Tally& t = tallies[name];
  const auto e = model.get(term, p);
  if (!e || e->limit != RangeLimit::none)
    return;  // a limit has no interval to judge (gmwm_bootstrap_study counts them)
  ++t.reported;
  t.relative.push_back(e->value / truth - 1.0);
  t.covered += std::abs(e->value - truth) <= 2.0 * e->sigma;
}

void count_model(Tallies& tallies, const NoiseModel& model, const NoiseModel& truth) {
  for (const auto& [term, values] : truth.terms)
    for (std::size_t p = 0; p < values.size(); ++p) {
      std::string name(to_string(term));  // appended, not "a" + b: GCC 12's -Wrestrict misreads that
      if (p) name.append(" ").append(info(term).parameters[p].label);
      count(tallies, name, model, term, p, values[p].value);
    }
}

TermSet terms_of(const NoiseModel& m) {
  TermSet s = TermSet::none();
  for (const auto& [term, values] : m.terms) s.insert(term);
  return s;
}

void print(const char* title, const Tallies& gmwm, const Tallies& allan) {
  std::printf("GMWM study, %s, %d seeds of %zu samples (bias: median; cover: of the seeds reporting it):\n"
              "  %-14s %-30s %s\n", title, seeds, samples, "parameter", "GMWM bias / 2s cover (seeds)",
              "Allan fit bias / 2s cover (seeds)");
  for (const auto& [name, g] : gmwm) {
    std::printf("  %-14s %+7.1f %% / %5.0f %% (%2d)      ", name.c_str(), 100.0 * median(g.relative),
                g.reported ? 100.0 * g.covered / g.reported : 0.0, g.reported);
    if (const auto a = allan.find(name); a != allan.end() && a->second.reported)
      std::printf("%+7.1f %% / %5.0f %% (%d seeds)\n", 100.0 * median(a->second.relative),
                  100.0 * a->second.covered / a->second.reported, a->second.reported);
    else
      std::printf("-\n");
  }
}

// `assert_all`: every parameter is asserted (else only N: the 3 AR(1) case at 10^5 samples is beyond what its
// asymptotic sigmas describe, K vanishes on half the seeds; measured and printed, see README).
void run_case(const char* title, const test::CompositeSpec& spec, bool with_allan, bool assert_all) {
  const NoiseModel truth = spec.model();
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = terms_of(truth);
  options.uncertainty = GmwmUncertainty::asymptotic;  // this study is the asymptotic sigmas'; gmwm_bootstrap_study_test
  Tallies gmwm, allan;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::vector<double> y = test::simulate(spec, samples, static_cast<std::uint64_t>(seed));
    const GmwmSelection s = gmwm_select(y, spec.rate_hz, "g", "deg/s", options);
    for (const auto& [term, values] : s.selected.model.terms)
      for (const Estimate& e : values) ASSERT_TRUE(std::isfinite(e.value) && std::isfinite(e.sigma));
    count_model(gmwm, s.selected.model, truth);
    if (with_allan) count_model(allan, allan_fit(y, spec.rate_hz, options.terms), truth);
  }
  print(title, gmwm, allan);
  // Every parameter is reported on at least half the seeds (a weak random walk may vanish, K at 10^5 samples), and
  // 2-sigma intervals hold the truth on at least 80 % of the seeds reporting it (95 % when honest; a binomial sd of
  // about 3 %). The sanitizer build's few seeds only run the code.
  if (test::sanitized_build) return;
  for (const auto& [name, g] : gmwm) {
    if (!assert_all && name != "N") continue;
    EXPECT_GE(2 * g.reported, seeds) << title << ": " << name;
    EXPECT_GE(10 * g.covered, 8 * g.reported) << title << ": " << name;
  }
}

test::CompositeSpec two_ar1(double bandwidth) {
  test::CompositeSpec s;
  s.white = 0.005;
  s.bandwidth_hz = bandwidth;
  s.walk = 1e-4;
  s.ar1 = {{0.003, 0.5}, {0.002, 20.0}};
  return s;
}

TEST(GmwmStudy, TwoGaussMarkovWhiteNoiseAndRandomWalk) { run_case("2 AR(1) + WN + RW", two_ar1(0.0), true, true); }

TEST(GmwmStudy, TheSameThroughALowPass) { run_case("2 AR(1) + WN (30 Hz LP) + RW", two_ar1(30.0), true, true); }

// The shortest correlation time is kept off the 20 tau0 = 0.2 s bound (shorter ones are LP's): a truth on the bound
// is outside the asymptotics the sigmas rest on (at 0.2 s, N's coverage was 76 %).
TEST(GmwmStudy, ThreeGaussMarkovWhiteNoiseAndRandomWalk) {
  test::CompositeSpec s = two_ar1(0.0);
  s.ar1 = {{0.003, 0.5}, {0.002, 5.0}, {0.0015, 60.0}};
  run_case("3 AR(1) + WN + RW", s, false, false);
}

// The robust wavelet variance (--gmwm-robust, wavelet_variance.hpp) in the GMWM: N 0.005 + AR(1) (0.003, 2 s), 10^5
// samples, asymptotic sigmas, clean and with 1 % outliers (+-10 sample sigmas at random samples), beside the plain
// estimator on the same logs. Clean, the robust sigmas are honest (cover >= 80 %, as the plain asymptotic ones at
// this length above); with the outliers the robust N is nearer the truth than the plain one on most seeds.
TEST(GmwmStudy, RobustWaveletVarianceCoverage) {
  test::CompositeSpec spec;
  spec.white = 0.005;
  spec.ar1 = {{0.003, 2.0}};
  const NoiseModel truth = spec.model();
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = terms_of(truth);
  options.uncertainty = GmwmUncertainty::asymptotic;
  GmwmSelectionOptions robust = options;
  robust.wavelet.robust = true;
  Tallies clean, dirty, plain_dirty;
  int nearer = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<double> y = test::simulate(spec, samples, 9000 + static_cast<std::uint64_t>(seed));
    count_model(clean, gmwm_select(y, spec.rate_hz, "g", "deg/s", robust).selected.model, truth);
    std::mt19937_64 random(static_cast<std::uint64_t>(seed));
    std::uniform_int_distribution<std::size_t> where(0, y.size() - 1);
    const double spike = 10.0 * spec.white * std::sqrt(spec.rate_hz);
    for (std::size_t i = 0; i < y.size() / 100; ++i) y[where(random)] += (i % 2 ? spike : -spike);
    const NoiseModel r = gmwm_select(y, spec.rate_hz, "g", "deg/s", robust).selected.model;
    const NoiseModel p = gmwm_select(y, spec.rate_hz, "g", "deg/s", options).selected.model;
    count_model(dirty, r, truth);
    count_model(plain_dirty, p, truth);
    nearer += std::abs(r.get(Term::N)->value - spec.white) < std::abs(p.get(Term::N)->value - spec.white);
  }
  print("N + AR(1), robust wavelet variance, clean / plain estimator beside it", clean, {});
  print("N + AR(1) with 1 % outliers: robust / plain", dirty, plain_dirty);
  std::printf("  robust N nearer the truth than the plain one on %d of %d seeds\n", nearer, seeds);
  if (test::sanitized_build) return;
  for (const auto& [name, c] : clean) EXPECT_GE(10 * c.covered, 8 * c.reported) << "clean " << name;
  EXPECT_GT(2 * nearer, seeds);
}

// Consistency: the estimates' spread shrinks as the log grows (by about sqrt(10) per decade of samples).
TEST(GmwmStudy, SpreadShrinksAsTheLogGrows) {
  const test::CompositeSpec spec = two_ar1(0.0);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = terms_of(spec.model());
  options.uncertainty = GmwmUncertainty::asymptotic;  // the spread of the estimates only
  const int runs = seeds < 20 ? seeds : 20;
  std::map<std::string, std::vector<double>> spread;  // per parameter: rms relative error at each length
  for (std::size_t n : {std::size_t{10'000}, std::size_t{100'000}}) {
    std::map<std::string, double> sum;
    for (int seed = 1; seed <= runs; ++seed) {
      const NoiseModel m =
          gmwm_select(test::simulate(spec, n, 1000 + static_cast<std::uint64_t>(seed)), spec.rate_hz, "g", "", options)
              .selected.model;
      for (const auto& [term, values] : spec.model().terms)
        for (std::size_t p = 0; p < values.size(); ++p) {
          const double r = m.get(term, p)->value / values[p].value - 1.0;
          std::string name(to_string(term));
          name.append(std::to_string(p));
          sum[name] += r * r;
        }
    }
    for (const auto& [name, s] : sum) spread[name].push_back(std::sqrt(s / runs));
  }
  for (const auto& [name, s] : spread) {
    std::printf("  consistency %-5s rms relative error 1e4: %.3f  1e5: %.3f\n", name.c_str(), s[0], s[1]);
    if (!test::sanitized_build) {
      EXPECT_LT(s[1], s[0]) << name;
    }
  }
}

}  // namespace
}  // namespace imutk::noise
