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

// results.json is stats/placement_results_file.hpp's: the document's `results` is its to_json, and the later analyses
// add their parts (balance_prediction..., placement_map...) under their own keys.

// "Best placement at motor = enabled: E, on the ... It comes out best in 97.1 % of 4000 bootstrap resamples ..."
std::vector<std::string> recommendation_sentences(const std::vector<stats::Recommendation>& recommendations,
                                                  const std::string& units);

Document placement_document(const stats::PlacementSet& set, const stats::PlacementStats& stats,
                            const std::vector<stats::Recommendation>& recommendations, const Provenance& provenance,
                            const stats::QualityOptions& quality = {});

}  // namespace imutk::report
