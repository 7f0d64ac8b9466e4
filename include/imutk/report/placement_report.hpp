#pragma once
// The placement comparison's report, every sentence generated from the manifest and the results: the
// recommendation (best placement on the chosen criterion, its bootstrap probability, the placements it cannot be
// told apart from), the study design, findings, per-group statistics (with the published figures and mismatch
// flags when the manifest has them), data quality per recording, time series, std per group, the groups' Allan
// deviations, the tests, every recording and provenance. Sections, in order:
//   recommendation, design, summary, groups, quality, time-series, spread, allan, tests, recordings, provenance
// A later analysis (e.g. the balance simulation's "Predicted balance performance") inserts its own section with
// Document::insert_section(section) — before "provenance" by default — and adds its numbers under its own key of
// Document::results; nothing here needs to change.
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/vocabulary.hpp"

#include "imutk/report/document.hpp"
#include "imutk/stats/placement.hpp"
#include "imutk/stats/recommendation.hpp"

namespace imutk::report {

struct Provenance {
  std::string manifest;      // path as given
  std::string tool_version;  // "placement-compare 0.1.0"
  std::string command_line;
  std::string generated_utc; // ISO 8601; empty: now
};

// The plain-language findings: at each set of condition levels the test across placements and each pairwise
// comparison, each paired comparison of one condition at the same placement, the data-quality flags and every
// published figure the data does not support.
std::vector<std::string> placement_findings(const stats::PlacementStats& stats);

// results.json is written and read here only (schema_version 2; a file without schema_version is version 1,
// core/json_input.hpp; version 1 could name a group's motor state in "motor", read as the condition "motor"):
// {"schema_version", "name", "signal", "design", "confidence", "recommendation": [...], "groups": [...], "tests":
// {"across_placements": [...], "paired": [...]}, "findings", "provenance"} and, with
// --simulate, "balance_prediction" (sim/prediction_report.hpp). Each recommendation: {"at", "criterion" (in words),
// "criterion_key" ("std", "adev:TAU", "balance"), "best", "candidates": [{"group", "value", "probability_best" and,
// for balance, "summary" and "measures": {"success_rate", "runs", "stayed_up", "rms_tilt_up_deg",
// "mean_time_to_fall_s"}}], "indistinguishable_from_best", "indistinguishable_rule", "resamples", "resampled"} and, for
// balance, "ranking_rule". Version 2 writes every condition, the motor's too, in "conditions" and no "motor" key.
inline constexpr int placement_results_schema_version = 2;
nlohmann::ordered_json placement_results(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                                         const std::vector<stats::Recommendation>& recommendations,
                                         const Provenance& provenance);

// "Best placement at motor = enabled: E, on the ... It comes out best in 97.1 % of 4000 bootstrap resamples ..."
std::vector<std::string> recommendation_sentences(const std::vector<stats::Recommendation>& recommendations,
                                                  const std::string& units);

// What qr-tune and balance-sim take from a results.json: each group's identity and pooled std [deg] with its
// 1-sigma. The identity is the group's "name" (placement and conditions, "E (motor disabled)"); files without it
// name the placement in "position" and the motor state in "motor". The sigma comes from pooled_std_bootstrap_ci
// (resampling recordings), not pooled_std_ci: the chi-squared interval treats every sample as independent and is
// far too narrow for autocorrelated recordings (stats/pooled.hpp). A hand-written file with only pooled_std_ci
// falls back to it; with neither, sigma is 0. The interval's level is the root "confidence" (default 0.95);
// sigma = width / (2 z) (normal approximation).
struct PlacementResults {
  double confidence = 0.95;
  std::vector<PlacementNoise> groups;
};
[[nodiscard]] PlacementResults read_placement_results(std::string_view text, const std::string& source);
// The groups of `stats` in the same form, without a file in between (placement-compare --simulate).
[[nodiscard]] std::vector<PlacementNoise> placement_noise(const stats::PlacementStats& stats);

Document placement_document(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                            const std::vector<stats::Recommendation>& recommendations, const Provenance& provenance,
                            const stats::QualityOptions& quality = {});

}  // namespace imutk::report
