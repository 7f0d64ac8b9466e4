#pragma once
// The answer to a placement study's question: at each set of condition levels, which placement is best on a chosen
// criterion, how likely it is really best (the share of bootstrap resamples over recordings in which it comes out
// best), and which placements cannot be told apart from it.
#include <string>
#include <string_view>
#include <vector>

#include "imutk/stats/bootstrap.hpp"
#include "imutk/stats/placement.hpp"

namespace imutk::stats {

enum class CriterionKind { std, allan_deviation };

struct Criterion {
  CriterionKind kind = CriterionKind::std;
  double tau_s = 0.0;  // for allan_deviation
};

// "std" or "adev:TAU" (TAU in seconds). UsageError otherwise.
Criterion parse_criterion(std::string_view text);
// In words: "mean of the recordings' standard deviations", "Allan deviation at tau = 0.5 s".
std::string describe(const Criterion& criterion);

struct Candidate {
  std::string group;
  double value = 0.0;             // the criterion (lower is better)
  double probability_best = 0.0;  // share of bootstrap resamples in which this group is best
};

struct Recommendation {
  std::vector<Condition> at;      // the condition levels the candidates share
  std::string criterion;          // describe(criterion)
  std::vector<Candidate> candidates;  // best first
  std::vector<std::string> indistinguishable;  // from the best
  std::string indistinguishable_rule;  // how that was decided, in words
  std::size_t resamples = 0;
};

// The criterion's value for one group (std: mean of the recordings' stds; Allan deviation: sqrt of the mean over
// recordings of each recording's Allan variance at tau, interpolated log-log between its octave points).
// UsageError when tau lies outside a recording's Allan curve.
double criterion_value(const GroupStats& group, const Criterion& criterion);

// One recommendation per main comparison (PlacementStats::across), from resampling each group's recordings with
// replacement (independently per group). For the std criterion "cannot be told apart" follows the Holm-adjusted
// pairwise tests of the report; for the Allan deviation it is a bootstrap interval of the ratio to the best that
// contains 1.
std::vector<Recommendation> recommend(const PlacementStats& stats, const Criterion& criterion,
                                      const BootstrapOptions& bootstrap = {});

}  // namespace imutk::stats
