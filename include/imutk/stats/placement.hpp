#pragma once
// The placement comparison: per-recording and per-group statistics; at each set of condition levels, tests across
// placements, pairwise comparisons with Holm's correction and a ranking; and for each paired factor its levels
// compared at the same placement.
//
// What the tests treat as replicates: the recordings. The ~2200 samples inside one recording are strongly
// autocorrelated (a slow disturbance or wander), so a test that counts every sample as independent
// has thousands of "degrees of freedom" it does not have and gives p-values that are meaninglessly small. The
// primary tests therefore work on one number per recording: the log of its standard deviation (log, because the
// spread of a standard deviation grows with its size; a difference of logs is a ratio of stds). A sample-level
// Brown-Forsythe test is also reported, labelled as pseudo-replicated, to show how misleading it would be.
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/stats/anova.hpp"
#include "imutk/stats/group_stats.hpp"
#include "imutk/stats/placement_set.hpp"
#include "imutk/stats/welch.hpp"

namespace imutk::stats {

struct PlacementStatsOptions {
  double confidence = 0.95;     // intervals; tests are judged at alpha = 1 - confidence
  RecordingOptions recording;
  BootstrapOptions bootstrap;
  QualityOptions quality;
};

// Two groups compared by the std of their recordings.
struct StdComparison {
  std::string a, b;          // group names
  double std_a = 0.0, std_b = 0.0;  // mean_of_stds
  double ratio = 0.0;        // geometric-mean ratio of the recordings' stds, exp(mean log s_a - mean log s_b)
  Interval ratio_ci;         // from the Welch interval of the log difference
  WelchTest welch;           // on log per-recording std
  double p_holm = 1.0;       // Holm-adjusted over the family (equals welch.p for a single comparison)
  bool significant = false;  // p_holm < alpha
};

struct RankEntry {
  int rank = 0;              // 1 = quietest
  std::string group;
  double mean_of_stds = 0.0;
  double pooled_std = 0.0;
  std::vector<std::string> significantly_quieter_than;  // groups this one beats at alpha after Holm
  std::vector<std::string> not_distinguishable_from;    // the others
};

// The main comparison: the placements measured at one set of condition levels.
struct AcrossPlacements {
  std::vector<Condition> at;        // the levels the compared groups share (empty when the study names none)
  std::vector<std::string> groups;  // the groups compared, manifest order
  // Primary: one-way ANOVA on the log of each recording's std. This is Levene's construction (an ANOVA of a
  // dispersion measure) applied at the level of the replicates: one dispersion measure per recording.
  FTest log_std_anova;
  // Brown-Forsythe on those log stds: checks the ANOVA's assumption that they scatter alike in every group.
  FTest brown_forsythe_on_log_stds;
  // Pseudo-replicated, for contrast only: every sample (minus its recording's mean) as an observation.
  FTest sample_level_brown_forsythe;
  std::vector<StdComparison> pairwise;  // every pair of these groups, Holm over this family
  std::vector<RankEntry> ranking;       // quietest first
};

// One factor's levels compared at the same placement with every other condition equal (e.g. motor on vs off).
struct PairedComparison {
  std::string factor;
  std::string placement;
  std::vector<Condition> others;      // the conditions held equal
  std::string level_a, level_b;       // in the manifest's order of levels
  StdComparison std_effect;           // group at level_a vs level_b; Holm over the level pairs at this placement
  WelchTest mean_shift;               // recordings' means, a - b
};

struct PlacementStats {
  std::string name;
  std::string signal_name;
  std::string units;
  double confidence = 0.95;
  std::vector<GroupStats> groups;
  std::vector<AcrossPlacements> across;   // one per set of condition levels measured at two or more placements
  std::vector<PairedComparison> paired;   // for each of the manifest's paired factors
};

PlacementStats analyse(const PlacementSet& set, const PlacementStatsOptions& options = {},
                       const ProgressCallback& progress = {});

}  // namespace imutk::stats
