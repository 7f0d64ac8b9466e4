// Issue 20's study of the GMWM's low-pass LP near and above Nyquist: WN + GM + RW through a first-order low-pass at
// cutoffs from 0.1 to 6 x Nyquist (the model's limit is 20 / (2 pi) x the rate = 6.37 x Nyquist), 100 Hz, estimated
// with the true terms over seeds. Per cutoff and parameter: how many seeds report the parameter as value +- sigma,
// how many on a limit of the fit's range, the median relative bias, the 2-sigma cover of the asymptotic sigma and of
// the parametric bootstrap's (gmwm_bootstrap.hpp: robust spread, one-sided where its replicates reach a limit; a
// one-sided interval covers when the truth lies on its side of the bound), how many bootstrap intervals are one-sided,
// and the cover of what the automatic choice reports with gmwm_trust.hpp's rule (asymptotic where the fit is trusted,
// else the bootstrap). 10^4 and 10^5 samples with the bootstrap (100 and 50 replicates); 10^6 samples asymptotic only
// (100 replicates of 10^6 samples reach the automatic choice's budget, so there it keeps the asymptotic sigmas and
// warns). The tables are printed for the README. 50 seeds in Release (about 4, 6 and 3 minutes at load 6); under the
// sanitizers 2 seeds, 3 cutoffs, 10 replicates and at most 2 x 10^4 samples, where the study only runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "composite_process.hpp"
#include "imutk/noise/gmwm_selection.hpp"
#include "sanitized_build.hpp"
#include "study_support.hpp"

namespace imutk::noise {
namespace {

using study_support::median;
using study_support::parameter_name;
using study_support::tally;

constexpr int seeds = test::sanitized_build ? 2 : 50;
constexpr double rate = 100.0, nyquist = rate / 2.0;

std::vector<double> cutoffs() {
  if (test::sanitized_build) return {0.25, 0.9, 3.0};
  return {0.1, 0.25, 0.4, 0.5, 0.7, 0.9, 1.2, 1.8, 3.0, 6.0};
}

struct Cover : study_support::Tally {
  int asymptotic = 0, bootstrap = 0, one_sided = 0, automatic = 0;
  int trusted = 0, trusted_covered = 0;  // the parameter's own asymptotic sigma trusted by the diagnostic
};
using Row = std::map<std::string, Cover>;  // per parameter

bool covers(const GmwmParameterSigma& p, double value, double truth) {
  if (p.one_sided == RangeLimit::upper) return truth >= p.bound;
  if (p.one_sided == RangeLimit::lower) return truth <= p.bound;
  return std::abs(value - truth) <= 2.0 * p.bootstrap;
}

void count(Row& row, const GmwmSelection& s, const NoiseModel& truth, const NoiseModel& asymptotic) {
  for (const auto& [term, values] : truth.terms)
    for (std::size_t p = 0; p < values.size(); ++p) {
      const auto e = asymptotic.get(term, p);
      if (!e) continue;
      Cover& c = row[parameter_name(term, p)];
      if (!tally(c, *e, values[p].value)) continue;
      const bool asymptotic_covers = std::abs(e->value - values[p].value) <= 2.0 * e->sigma;
      c.asymptotic += asymptotic_covers;
      for (const GmwmParameterTrust& t : s.trust.parameters)
        if (t.line < 0 && t.term == term && t.parameter == p && t.trusted) {
          ++c.trusted;
          c.trusted_covered += asymptotic_covers;
        }
      if (!s.bootstrap) {
        c.automatic += asymptotic_covers;
        continue;
      }
      for (const GmwmParameterSigma& b : s.bootstrap->parameters)
        if (b.line < 0 && b.term == term && b.parameter == p) {
          const bool bootstrap_covers = covers(b, e->value, values[p].value);
          c.bootstrap += bootstrap_covers;
          c.one_sided += b.one_sided != RangeLimit::none;
          c.automatic += s.trust.trusted ? asymptotic_covers : bootstrap_covers;
        }
    }
}

double percent(int part, int whole) { return whole ? 100.0 * part / whole : 0.0; }

void print(std::size_t samples, bool with_bootstrap, const std::map<double, Row>& rows) {
  std::printf(
      "GMWM low-pass study, WN + GM + RW through LP, %d seeds of %zu samples at %.0f Hz\n"
      "  %-6s %-10s %-22s %-8s %-34s %s\n",
      seeds, samples, rate, "f_c/Ny", "parameter", "present / limit / +-s", "bias", "2s cover: asymptotic / bootstrap",
      "one-sided; trusted (cover); automatic cover");
  for (const auto& [cutoff, row] : rows)
    for (const auto& [name, c] : row) {
      std::printf("  %-6.2f %-10s %3d / %3d / %3d        %+7.1f%%  %5.0f %% / ", cutoff, name.c_str(), c.present,
                  c.at_limit, c.reported, 100.0 * median(c.relative), percent(c.asymptotic, c.reported));
      if (with_bootstrap)
        std::printf("%5.0f %%                 %3d; ", percent(c.bootstrap, c.reported), c.one_sided);
      else
        std::printf("    -                     -; ");
      std::printf("%3d (%3.0f %%); %5.0f %%\n", c.trusted, percent(c.trusted_covered, c.trusted),
                  percent(c.automatic, c.reported));
    }
}

test::CompositeSpec spec_at(double cutoff) {
  test::CompositeSpec s;
  s.rate_hz = rate;
  s.white = 0.005;
  s.bandwidth_hz = cutoff * nyquist;
  s.walk = 1e-4;
  s.ar1 = {{0.003, 2.0}};
  return s;
}

// Kept whole: the loop over cutoffs and seeds fits each log once and tallies every parameter.
std::map<double, Row> run(std::size_t samples, int replicates) {
  if (test::sanitized_build) samples = std::min<std::size_t>(samples, 20'000);
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = parse_terms("N,K,GM,LP");
  options.uncertainty = replicates > 0 ? GmwmUncertainty::bootstrap : GmwmUncertainty::asymptotic;
  options.bootstrap.replicates = test::sanitized_build ? 10 : replicates;
  std::map<double, Row> rows;
  for (double cutoff : cutoffs()) {
    const test::CompositeSpec spec = spec_at(cutoff);
    for (int seed = 1; seed <= seeds; ++seed) {
      const std::vector<double> y = test::simulate(spec, samples, 7000 + static_cast<std::uint64_t>(seed));
      const GmwmSelection s = gmwm_select(y, rate, "g", "deg/s", options);
      // The asymptotic sigmas are the bootstrap's "asymptotic" entries; the model itself carries the bootstrap's.
      NoiseModel asymptotic = s.selected.model;
      if (s.bootstrap)
        for (const GmwmParameterSigma& b : s.bootstrap->parameters)
          if (b.line < 0 && asymptotic.has(b.term)) asymptotic.terms[b.term][b.parameter].sigma = b.asymptotic;
      count(rows[cutoff], s, spec.model(), asymptotic);
    }
  }
  print(samples, replicates > 0, rows);
  return rows;
}

// The rule is needed and enough: LP's asymptotic sigma, pooled over the cutoffs at or below the rule
// (GmwmTrustOptions::max_filter_nyquist), covers the truth on at least 86 % of the seeds reporting it (95 % less 2.5
// binomial standard deviations of 50 seeds), and pooled over those above it on fewer than 86 %. With the bootstrap,
// what the automatic choice reports covers at least 86 % at every cutoff, for every parameter reported as value +-
// sigma on at least half the seeds, and the parameters the diagnostic trusts are covered by their asymptotic sigma as
// often.
void check(const std::map<double, Row>& rows, bool with_bootstrap) {
  if (test::sanitized_build) return;
  const double rule = GmwmTrustOptions{}.max_filter_nyquist;
  int below = 0, below_covered = 0, above = 0, above_covered = 0, trusted = 0, trusted_covered = 0;
  for (const auto& [cutoff, row] : rows)
    for (const auto& [name, c] : row) {
      trusted += c.trusted;
      trusted_covered += c.trusted_covered;
      if (name == "LP") {
        (cutoff > rule ? above : below) += c.reported;
        (cutoff > rule ? above_covered : below_covered) += c.asymptotic;
      }
      if (with_bootstrap && 2 * c.reported >= seeds) {
        EXPECT_GE(100 * c.automatic, 86 * c.reported) << cutoff << " x Nyquist, " << name;
      }
    }
  EXPECT_GE(100 * below_covered, 86 * below);
  EXPECT_LT(100 * above_covered, 86 * above);
  EXPECT_GE(100 * trusted_covered, 86 * trusted);
}

TEST(GmwmLowPassStudy, TenThousandSamples) { check(run(10'000, 100), true); }

TEST(GmwmLowPassStudy, AHundredThousandSamples) { check(run(100'000, 50), true); }

TEST(GmwmLowPassStudy, AMillionSamplesAsymptotic) { check(run(1'000'000, 0), false); }

}  // namespace
}  // namespace imutk::noise
