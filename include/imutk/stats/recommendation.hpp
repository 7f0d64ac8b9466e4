#pragma once
// The answer to a placement study's question: at each set of condition levels, which placement is best on a chosen
// criterion, how likely it is really best (the share of bootstrap resamples over recordings in which it comes out
// best), and which placements cannot be told apart from it.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imutk/stats/bootstrap.hpp"
#include "imutk/stats/placement.hpp"

namespace imutk::stats {

// balance: the predicted balance performance of a closed-loop simulation (placement-compare --simulate); ranked by
// sim::recommend_balance, not here, since it needs the simulation's runs.
enum class CriterionKind { std, allan_deviation, balance };

struct Criterion {
  CriterionKind kind = CriterionKind::std;
  double tau_s = 0.0;  // for allan_deviation
};

// "std", "adev:TAU" (TAU in seconds) or "balance". UsageError otherwise.
Criterion parse_criterion(std::string_view text);
// In words: "mean of the recordings' standard deviations", "Allan deviation at tau = 0.5 s".
std::string describe(const Criterion& criterion);
// The command-line spelling: "std", "adev:0.5", "balance".
std::string key(const Criterion& criterion);

struct Candidate {
  std::string group;
  double value = 0.0;             // the criterion (std, adev: lower is better; balance: share of runs that stayed up)
  double probability_best = 0.0;  // share of bootstrap resamples in which this group is best
  std::string summary;            // the value in words when a bare number would not say it (balance); else empty
  std::vector<std::pair<std::string, double>> measures;  // the figures behind the ranking (balance), named
};

struct Recommendation {
  std::vector<Condition> at;      // the condition levels the candidates share
  std::string criterion;          // describe(criterion), or the balance criterion with its simulation settings
  std::string criterion_key;      // key(criterion)
  std::string value_heading;      // the value's column heading; empty: the criterion with the signal's units
  std::string ranking_rule;       // how the candidates were ordered, in words, when not by the value (balance)
  std::vector<Candidate> candidates;  // best first
  std::vector<std::string> indistinguishable;  // from the best
  std::string indistinguishable_rule;  // how that was decided, in words
  std::size_t resamples = 0;
  std::string resampled = "the recordings";  // what the bootstrap resampled, in words
};

// The criterion's value for one group (std: mean of the recordings' stds; Allan deviation: sqrt of the mean over
// recordings of each recording's Allan variance at tau, interpolated log-log between its octave points).
// UsageError when tau lies outside a recording's Allan curve.
double criterion_value(const GroupStats& group, const Criterion& criterion);

// One recommendation per main comparison (PlacementStats::across), from resampling each group's recordings with
// replacement (independently per group). For the std criterion "cannot be told apart" follows the Holm-adjusted
// pairwise tests of the report; for the Allan deviation it is a bootstrap interval of the ratio to the best that
// contains 1. UsageError for the balance criterion (sim::recommend_balance ranks it).
std::vector<Recommendation> recommend(const PlacementStats& stats, const Criterion& criterion,
                                      const BootstrapOptions& bootstrap = {});

}  // namespace imutk::stats
