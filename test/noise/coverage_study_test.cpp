// Issue 19's coverage study: the generated channel whose terms overlap (white noise through a 30 Hz first-order
// low-pass, flicker B 0.006, K 6e-4, one Gauss-Markov term sigma 0.01 / 30 s; 100 Hz, 10 000 s; N 0.01, which the
// issue leaves open), over seeds, with and without a 0.56 Hz sinusoid. Per term with non-zero truth: how often it
// is reported (a value with sigma, or an interval), and how often what is reported holds the truth (within 2 sigma,
// or inside the interval). Targets: reported >= 80 %, covered >= 85 %. The table is printed for the README.
// 24 seeds in the Release build; 4 under the sanitizers, where each seed costs ~10x (the assertions then only check
// that the study runs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/noise/term_report.hpp"
#include "imutk/synth/generator.hpp"

#include "sanitized_build.hpp"

namespace imutk::noise {
namespace {

constexpr int seeds = test::sanitized_build ? 4 : 24;

constexpr double rate = 100.0, duration = 10000.0;

struct Tally {
  int reported = 0, covered = 0;
  int kept = 0, unresolved = 0, bounded = 0;  // how it was reported
};

// Over the seeds: the selected term sets, and how many seeds said that the choice was uncertain.
struct Selection {
  std::map<std::string, int> sets;
  std::vector<std::pair<std::string, bool>> per_seed;  // selected set, terms_uncertain
  int raised = 0, lines_found = 0, poor = 0;           // seeds whose lower fit bound rose, with a line, poor fits
};

synth::ChannelSpec overlapping_channel(double sine) {
  synth::ChannelSpec c;
  c.name = "g";
  c.units = "deg/s";
  c.white = 0.01;
  c.white_bandwidth_hz = 30.0;
  c.flicker = 0.006;
  c.random_walk = 6e-4;
  c.gauss_markov_sigma = 0.01;
  c.gauss_markov_tau = 30.0;
  c.sine = sine;
  c.sine_hz = 0.56;
  return c;
}

ChannelNoise analyse_seed(const synth::ChannelSpec& spec, std::uint64_t seed) {
  const std::vector<double> y =
      synth::generate_channel(spec, rate, static_cast<std::size_t>(rate * duration), seed, 0);
  const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, y.size() + 1);
  const std::vector<long> factors = allan::averaging_factors("octave", rate, max_m, y.size());
  allan::AllanCurve curve = allan::compute(y, rate, allan::DataType::rate, allan::Deviation::oadev, factors);
  curve.channel = spec.name;
  curve.units = spec.units;
  ChannelNoiseOptions options;
  options.fit = FitOptions::real_sensor();
  return analyse(curve, options, y);
}

void count(Tally& tally, const std::optional<ReportedValue>& reported, double truth) {
  if (!reported) return;
  ++tally.reported;
  tally.covered += reported->lo <= truth && truth <= reported->hi;
  tally.kept += reported->status == TermStatus::kept;
  tally.unresolved += reported->status == TermStatus::unresolved;
  tally.bounded += reported->status == TermStatus::bounded;
}

std::string selected_set(const ChannelNoise& noise) {
  TermSet set = TermSet::none();
  for (const TermInfo& entry : term_table())
    if (noise.fit.model.has(entry.id)) set.insert(entry.id);
  return to_string(set) + (noise.fit.model.sinusoids.empty() ? "" : "+SIN");
}

std::map<std::string, Tally> study(double sine, Selection& selection) {
  const synth::ChannelSpec spec = overlapping_channel(sine);
  std::map<std::string, Tally> tallies;
  for (int seed = 1; seed <= seeds; ++seed) {
    const ChannelNoise noise = analyse_seed(spec, static_cast<std::uint64_t>(seed));
    const std::string set = selected_set(noise);
    ++selection.sets[set];
    selection.per_seed.push_back({set, noise.fit.summary.terms_uncertain});
    selection.raised += noise.fit.summary.tau_min.has_value();
    selection.poor += !noise.fit.summary.good;
    if (noise.spectrum)
      for (const SpectralLine& line : noise.spectrum->lines) selection.lines_found += std::abs(line.frequency - 0.56) < 0.01;
    count(tallies["N"], reported_value(noise, Term::N), spec.white);
    count(tallies["B"], reported_value(noise, Term::B), spec.flicker);
    count(tallies["K"], reported_value(noise, Term::K), spec.random_walk);
    count(tallies["GM sigma"], reported_value(noise, Term::GM), spec.gauss_markov_sigma);
    count(tallies["GM tau_c"], reported_value(noise, Term::GM, 1), spec.gauss_markov_tau);
    count(tallies["LP f_c"], reported_value(noise, Term::LP), spec.white_bandwidth_hz);
  }
  return tallies;
}

void check(double sine, const char* title) {
  Selection selection;
  const std::map<std::string, Tally> tallies = study(sine, selection);
  std::printf("coverage study, %s, %d seeds:\n  %-9s %-10s %-9s %s\n", title, seeds, "term", "reported %", "covered %",
              "as value+-sigma / interval / bound");
  for (const auto& [term, t] : tallies)
    std::printf("  %-9s %-10.0f %-9.0f %d / %d / %d\n", term.c_str(), 100.0 * t.reported / seeds,
                t.reported ? 100.0 * t.covered / t.reported : 0.0, t.kept, t.unresolved, t.bounded);
  std::string modal;
  for (const auto& [set, n] : selection.sets) {
    std::printf("  selected %-24s %d seeds\n", set.c_str(), n);
    if (modal.empty() || n > selection.sets.at(modal)) modal = set;
  }
  int silent_flips = 0, uncertain = 0;
  for (const auto& [set, flagged] : selection.per_seed) {
    silent_flips += set != modal && !flagged;
    uncertain += flagged;
  }
  std::printf("  'choice of terms is uncertain' said on %d seeds; a set other than %s without it: %d\n", uncertain,
              modal.c_str(), silent_flips);
  std::printf("  lower fit bound raised on %d seeds, poor fits %d, the 0.56 Hz line found on %d\n", selection.raised,
              selection.poor, selection.lines_found);
  // The term set may not flip between seeds without the output saying that the choice is uncertain.
  EXPECT_EQ(silent_flips, 0) << title;
  // A line never costs the short taus.
  EXPECT_EQ(selection.raised, 0) << title;
  EXPECT_EQ(selection.lines_found, sine > 0.0 ? seeds : 0) << title;
  if (!test::sanitized_build) {
    for (const auto& [term, t] : tallies) {
      EXPECT_GE(t.reported, 0.8 * seeds) << title << ": " << term;
      EXPECT_GE(t.covered, 0.85 * t.reported) << title << ": " << term;
    }
  }
}

TEST(CoverageStudy, OverlappingProcesses) { check(0.0, "white/30 Hz + B + K + GM"); }

// The sinusoid at 0.56 Hz: PSD about 70x the floor there.
TEST(CoverageStudy, OverlappingProcessesWithLine) { check(0.016, "the same with a 0.56 Hz line"); }

}  // namespace
}  // namespace imutk::noise
