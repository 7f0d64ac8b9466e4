// Issue 20's coverage study of the GMWM's uncertainties on short logs, beside the Allan fit on the same logs:
// generated composite logs with known models, over seeds, estimated with the true terms. Per parameter, of the seeds
// whose model has the term:
//  - how many report it as a limit of the fit's range (Estimate::limit: no sigma) and how many as value +- sigma;
//  - of the latter, the share whose 2-sigma interval holds the truth with the asymptotic sigma, with the parametric
//    bootstrap's (gmwm_bootstrap.hpp, 100 replicates) of the same fit, and with the automatic choice between them
//    (gmwm_trust.hpp's diagnostic: asymptotic where it trusts the whole fit, else the bootstrap), and the share of
//    parameters the diagnostic trusts and their asymptotic cover;
//  - the median relative bias;
//  - the Allan fit (OADEV at octave taus, fit.hpp with the same terms, none eliminated) on the same log: bias, limit
//    count and 2-sigma cover. It has two Gauss-Markov terms, so in the 3 AR(1) cases it is given N, K, GM, GM2 and
//    only N and K are compared (its GM and GM2 then describe three processes).
// The table is printed for the README. 50 seeds in the Release build; 3 under the sanitizers (20 replicates), where
// the study only runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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
using study_support::parameter_name;
using study_support::tally;

constexpr int seeds = test::sanitized_build ? 3 : 50;

struct Cover : study_support::Tally {
  int asymptotic = 0, bootstrap = 0, automatic = 0, trusted = 0, trusted_covered = 0;
};
struct AllanCover : study_support::Tally {
  int covered = 0;
};
struct Study {
  std::map<std::string, Cover> gmwm;
  std::map<std::string, AllanCover> allan;
  int automatic_bootstraps = 0;
};

TermSet terms_of(const NoiseModel& m) {
  TermSet s = TermSet::none();
  for (const auto& [term, values] : m.terms) s.insert(term);
  return s;
}

void count_gmwm(Study& study, const GmwmSelection& s, const NoiseModel& truth) {
  const bool automatic_asymptotic = s.trust.trusted;
  study.automatic_bootstraps += automatic_asymptotic ? 0 : 1;
  for (const GmwmParameterSigma& p : s.bootstrap->parameters) {
    const auto t = truth.get(p.term, p.parameter);
    if (!t || p.line >= 0) continue;
    const Estimate e = *s.selected.model.get(p.term, p.parameter);
    EXPECT_TRUE(std::isfinite(p.bootstrap) && p.bootstrap >= 0.0) << parameter_name(p.term, p.parameter);
    Cover& c = study.gmwm[parameter_name(p.term, p.parameter)];
    if (!tally(c, e, t->value)) {
      EXPECT_EQ(e.sigma, 0.0);
      continue;
    }
    const double error = std::abs(e.value - t->value);
    c.asymptotic += error <= 2.0 * p.asymptotic;
    c.bootstrap += error <= 2.0 * p.bootstrap;
    c.automatic += error <= 2.0 * (automatic_asymptotic ? p.asymptotic : p.bootstrap);
    for (const GmwmParameterTrust& trust : s.trust.parameters)
      if (trust.term == p.term && trust.parameter == p.parameter && trust.trusted) {
        ++c.trusted;
        c.trusted_covered += error <= 2.0 * p.asymptotic;
      }
  }
}

void count_allan(Study& study, const NoiseModel& model, const NoiseModel& truth, TermSet compared) {
  for (const auto& [term, values] : truth.terms) {
    if (!compared.contains(term)) continue;
    for (std::size_t p = 0; p < values.size(); ++p) {
      const auto e = model.get(term, p);
      if (!e) continue;
      AllanCover& c = study.allan[parameter_name(term, p)];
      if (!tally(c, *e, values[p].value)) continue;
      c.covered += std::abs(e->value - values[p].value) <= 2.0 * e->sigma;
    }
  }
}

double percent(int part, int whole) { return whole ? 100.0 * part / whole : 0.0; }

void print(const char* title, std::size_t samples, const Study& study) {
  std::printf(
      "GMWM uncertainty study, %s, %d seeds of %zu samples (automatic took the bootstrap on %d)\n"
      "  %-18s %-22s %-44s %-22s %s\n",
      title, seeds, samples, study.automatic_bootstraps, "parameter", "present / limit / +-s",
      "2s cover: asymptotic / bootstrap / automatic", "trusted (its cover)", "bias; Allan fit: bias, limit, cover");
  for (const auto& [name, c] : study.gmwm) {
    std::printf(
        "  %-18s %3d / %3d / %3d        %5.0f %% / %5.0f %% / %5.0f %%               %3d (%3.0f %%)   %+6.1f %%",
        name.c_str(), c.present, c.at_limit, c.reported, percent(c.asymptotic, c.reported),
        percent(c.bootstrap, c.reported), percent(c.automatic, c.reported), c.trusted,
        percent(c.trusted_covered, c.trusted), 100.0 * median(c.relative));
    if (const auto a = study.allan.find(name); a != study.allan.end())
      std::printf(";  %+6.1f %%, %d of %d, %3.0f %% (%d)\n", 100.0 * median(a->second.relative), a->second.at_limit,
                  a->second.present, percent(a->second.covered, a->second.reported), a->second.reported);
    else
      std::printf(";  -\n");
  }
}

// Kept whole: the loop over seeds runs both estimators on each log and tallies them side by side.
Study run_case(const char* title, const test::CompositeSpec& spec, std::size_t samples) {
  const NoiseModel truth = spec.model();
  GmwmSelectionOptions options;
  options.select = false;
  options.terms = terms_of(truth);
  options.uncertainty = GmwmUncertainty::bootstrap;  // both sigmas of every fit; the automatic one picks from them
  if (test::sanitized_build) options.bootstrap.replicates = 20;
  TermSet allan_terms = options.terms;
  allan_terms.erase(Term::GM3);  // the Allan fit's two Gauss-Markov terms
  TermSet compared = allan_terms;
  if (options.terms.contains(Term::GM3)) compared = parse_terms("N,K");
  Study study;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::vector<double> y = test::simulate(spec, samples, 5000 + static_cast<std::uint64_t>(seed));
    const GmwmSelection s = gmwm_select(y, spec.rate_hz, "g", "deg/s", options);
    EXPECT_TRUE(s.bootstrap);
    if (s.bootstrap) count_gmwm(study, s, truth);
    count_allan(study, allan_fit(y, spec.rate_hz, allan_terms), truth, compared);
  }
  print(title, samples, study);
  return study;
}

// Every parameter reported as value +- sigma on at least half the seeds has a bootstrap cover and an automatic cover
// of at least 86 % (95 % less 2.5 binomial standard deviations of 50 seeds), the bootstrap never below the asymptotic
// one by more than one seed; and the parameters the diagnostic trusts are covered by their asymptotic sigma as often.
void check(const Study& study) {
  if (test::sanitized_build) return;
  int trusted = 0, trusted_covered = 0;
  for (const auto& [name, c] : study.gmwm) {
    trusted += c.trusted;
    trusted_covered += c.trusted_covered;
    if (2 * c.reported < seeds) continue;
    EXPECT_GE(100 * c.bootstrap, 86 * c.reported) << name;
    EXPECT_GE(100 * c.automatic, 86 * c.reported) << name;
    EXPECT_GE(c.bootstrap + 1, c.asymptotic) << name;
  }
  EXPECT_GE(100 * trusted_covered, 86 * trusted);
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

// The 60 s process in a 100 s log: its correlation time ends on the 2 tau_last limit, and is reported as that limit.
TEST(GmwmBootstrapStudy, ThreeGaussMarkovAtTenThousandSamples) {
  const Study study = run_case("3 AR(1) + WN + RW", composite({{0.003, 0.5}, {0.002, 5.0}, {0.0015, 60.0}}), 10'000);
  check(study);
  if (test::sanitized_build) return;
  const Cover& gm3 = study.gmwm.at("GM3 tau_c");
  EXPECT_GT(2 * gm3.at_limit, gm3.present);
}

TEST(GmwmBootstrapStudy, ThreeGaussMarkovAtAHundredThousandSamples) {
  check(run_case("3 AR(1) + WN + RW", composite({{0.003, 0.5}, {0.002, 5.0}, {0.0015, 60.0}}), 100'000));
}

}  // namespace
}  // namespace imutk::noise
