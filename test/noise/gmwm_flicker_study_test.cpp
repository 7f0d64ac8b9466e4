// Issue 20's study of flicker (bias instability, B) in the data, which the GMWM has no process for: WN + B + RW
// (+ one GM), 100 Hz, flicker by synth/flicker.hpp (its default band, so the floor holds over the whole log), 10^5
// and 10^6 samples, over seeds. On each log the GMWM as the command runs it (--method gmwm: WVIC selection over all
// its terms, automatic uncertainty) and the Allan fit with the true terms (study_support.hpp; N, B, K, GM, none
// eliminated). Per parameter: median relative bias and 2-sigma cover, counted over all seeds (a term the GMWM did not
// select, or reports on a limit, is not covered); and the GMWM's selected models with their counts. The table is
// printed for the README, which decides the default method from it. 50 seeds in Release (2.5-3 minutes each at load
// 6); 2 seeds of a tenth of the length and a bootstrap of 10 replicates under the sanitizers, where the study only
// runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "composite_process.hpp"
#include "imutk/noise/gmwm_selection.hpp"
#include "imutk/synth/flicker.hpp"
#include "sanitized_build.hpp"
#include "study_support.hpp"

namespace imutk::noise {
namespace {

using study_support::allan_fit;
using study_support::median;
using study_support::parameter_name;
using study_support::tally;

constexpr int seeds = test::sanitized_build ? 2 : 50;
constexpr double rate = 100.0, flicker = 5e-4;  // B [u]: an Allan floor of 0.664 B = 3.3e-4, below N's and K's cross

struct Cover : study_support::Tally {
  int covered = 0;  // of all seeds
};
struct Study {
  std::map<std::string, Cover> gmwm, allan;
  std::map<std::string, int> selected;  // the GMWM's selected term sets
};

void count(std::map<std::string, Cover>& tallies, const NoiseModel& model, const NoiseModel& truth) {
  for (const auto& [term, values] : truth.terms)
    for (std::size_t p = 0; p < values.size(); ++p) {
      Cover& t = tallies[parameter_name(term, p)];  // named even when absent: the table lists every true parameter
      const auto e = model.get(term, p);
      if (!e || !tally(t, *e, values[p].value)) continue;
      t.covered += std::abs(e->value - values[p].value) <= 2.0 * e->sigma;
    }
}

void print(const char* title, std::size_t samples, const Study& study) {
  std::printf("GMWM flicker study, %s, %d seeds of %zu samples at %.0f Hz\n  %-10s %-36s %s\n", title, seeds, samples,
              rate, "parameter", "GMWM bias / 2s cover of all (+-s)", "Allan fit bias / 2s cover of all (+-s)");
  for (const auto& [name, a] : study.allan) {
    const auto g = study.gmwm.find(name);
    if (g != study.gmwm.end() && !g->second.relative.empty())
      std::printf("  %-10s %+8.1f %% / %5.0f %% (%2d)               ", name.c_str(), 100.0 * median(g->second.relative),
                  100.0 * g->second.covered / seeds, g->second.reported);
    else
      std::printf("  %-10s %-37s", name.c_str(), "not in any selected model");
    std::printf("%+8.1f %% / %5.0f %% (%2d)\n", 100.0 * median(a.relative), 100.0 * a.covered / seeds, a.reported);
  }
  std::printf("  GMWM selected:");
  for (const auto& [terms, n] : study.selected) std::printf(" %s %d,", terms.c_str(), n);
  std::printf("\n");
}

Study run(const char* title, const test::CompositeSpec& spec, double bias_instability, std::size_t samples) {
  if (test::sanitized_build) samples /= 10;
  NoiseModel truth = spec.model();
  truth.set(Term::B, {{bias_instability, 0.0, ""}});
  TermSet allan_terms = parse_terms("N,B,K");
  if (spec.ar1.size() == 1) allan_terms.insert(Term::GM);
  GmwmSelectionOptions options;  // the command's defaults
  if (test::sanitized_build) options.bootstrap.replicates = 10;
  Study study;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<double> y = test::simulate(spec, samples, 11000 + static_cast<std::uint64_t>(seed));
    synth::add_flicker(y, rate, bias_instability, 12000 + static_cast<std::uint64_t>(seed),
                       synth::default_flicker_band(rate, samples));
    const GmwmSelection s = gmwm_select(y, rate, "g", "deg/s", options);
    count(study.gmwm, s.result.model, truth);
    ++study.selected[to_string(s.candidates.front().terms)];
    count(study.allan, allan_fit(y, rate, allan_terms), truth);
  }
  print(title, samples, study);
  return study;
}

test::CompositeSpec white_and_walk() {
  test::CompositeSpec s;
  s.rate_hz = rate;
  s.white = 0.005;
  s.walk = 1e-4;
  return s;
}

test::CompositeSpec with_gauss_markov() {
  test::CompositeSpec s = white_and_walk();
  s.ar1 = {{0.003, 2.0}};
  return s;
}

// What flicker does to each estimator, measured: the Allan fit, which models B, keeps N honest (cover >= 86 %, 95 %
// less 2.5 binomial standard deviations of 50 seeds); the GMWM, which cannot, covers K less often than the Allan fit
// at 10^6 samples, where both determine it.
void check(const Study& study) {
  if (test::sanitized_build) return;
  EXPECT_GE(100 * study.allan.at("N").covered, 86 * seeds);
  EXPECT_GT(study.allan.at("K").covered, study.gmwm.at("K").covered);
}

TEST(GmwmFlickerStudy, WhiteFlickerWalkAHundredThousand) {
  check(run("WN + B + RW", white_and_walk(), flicker, 100'000));
}

TEST(GmwmFlickerStudy, WhiteFlickerWalkAMillion) { check(run("WN + B + RW", white_and_walk(), flicker, 1'000'000)); }

TEST(GmwmFlickerStudy, WithAGaussMarkovAHundredThousand) {
  check(run("WN + B + RW + GM", with_gauss_markov(), flicker, 100'000));
}

TEST(GmwmFlickerStudy, WithAGaussMarkovAMillion) {
  check(run("WN + B + RW + GM", with_gauss_markov(), flicker, 1'000'000));
}

}  // namespace
}  // namespace imutk::noise
