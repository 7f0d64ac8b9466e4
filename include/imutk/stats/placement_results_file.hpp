#pragma once
// results.json, the placement comparison's file (placement-compare writes it; qr-tune, balance-sim and the Python
// package read it): one struct, its to_json and its reader, owned by stats, whose results it holds.
//
// Layout (schema_version 2; a file without schema_version is version 1, core/json_input.hpp):
// {"schema_version", "name", "signal": {"name", "units"}, "design": {"factors": [{"name", "levels"}], "paired"},
//  "confidence", "recommendation": [...], "groups": [...], "tests": {"across_placements": [...], "paired": [...]},
//  "findings", "provenance"} and, from placement-compare --simulate, "balance_prediction" (sim/prediction_report.hpp),
// "balance_prediction_<controller>" and "placement_map..." (sim/placement_map.hpp). Each recommendation: {"at",
// "criterion" (in words), "criterion_key" ("std", "adev:TAU", "balance"), "best", "candidates": [{"group", "value",
// "probability_best" and, for balance, "summary" and "measures": {"success_rate", "runs", "stayed_up",
// "rms_tilt_up_deg", "mean_time_to_fall_s"}}], "indistinguishable_from_best", "indistinguishable_rule", "resamples",
// "resampled"} and, for balance, "ranking_rule". Version 2 writes every condition, the motor's too, in
// "conditions"; version 1 could name a group's motor state in "motor" (read as the condition "motor").
//
// Layers: the simulation's parts come from sim, which sits above stats, so stats cannot name their types. They are
// held here as the JSON their owner wrote (`parts`, keys "balance_prediction*" and "placement_map*" only) and
// written back unchanged; the struct stays in stats so that the study's own readers (qr-tune, balance-sim) read it
// without the report or the simulation.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/vocabulary.hpp"
#include "imutk/stats/placement.hpp"
#include "imutk/stats/recommendation.hpp"

namespace imutk::stats {

inline constexpr int placement_results_schema_version = 2;

// provenance.recordings[]: every recording the manifest names, the excluded ones too.
struct ResultsRecordingFile {
  std::string entry;               // manifest entry, "groups[0].recordings[3]"
  std::string file;                // as written in the manifest
  std::string variable_or_column;  // MAT variable, else the value column
  std::string excluded;            // why it is left out; empty: analysed
};

struct ResultsProvenance {
  std::string manifest;   // path as given
  std::string source;     // the manifest's "source"
  std::string migration;  // legacy manifest keys and what they were read as
  std::string tool;       // "placement-compare 0.1.0"
  std::string command;
  std::string generated_utc;  // ISO 8601
  std::vector<ResultsRecordingFile> recordings;
};

struct ResultsGroup {
  GroupStats stats;
  std::vector<ExcludedRecording> excluded;
  bool has_published = false;  // "published" is written: the manifest gave published figures for the group
};

struct PlacementResultsFile {
  std::string name;
  std::string signal_name, units;
  std::vector<Factor> factors;      // design.factors
  std::vector<std::string> paired;  // design.paired
  double confidence = 0.95;
  std::vector<Recommendation> recommendation;
  std::vector<ResultsGroup> groups;
  std::vector<AcrossPlacements> across;
  std::vector<PairedComparison> paired_tests;
  std::vector<std::string> findings;
  ResultsProvenance provenance;
  nlohmann::ordered_json parts = nlohmann::ordered_json::object();  // the simulation's, see above
};

// The file's content from the analysis; `provenance` gives manifest, tool, command and generated_utc, the rest of
// it comes from the set. `findings` are the report's sentences (report/placement_report.hpp).
[[nodiscard]] PlacementResultsFile placement_results_file(const PlacementSet& set, const PlacementStats& stats,
                                                          const std::vector<Recommendation>& recommendations,
                                                          std::vector<std::string> findings,
                                                          ResultsProvenance provenance);

[[nodiscard]] nlohmann::ordered_json to_json(const PlacementResultsFile& file);

// The whole file, every key checked (an unknown key at any level is refused naming its path). Version 2 only: a
// version 1 file has another layout (its groups are read by read_placement_results). Throws InputError naming
// `source` and the key.
[[nodiscard]] PlacementResultsFile read_placement_results_file(std::string_view text, const std::string& source);

// What qr-tune and balance-sim take from a results.json of any version: each group's identity and pooled std [deg]
// with its 1-sigma. The identity is the placement with the conditions not at their reference level (the design's
// first level; files without a design: the first group's "motor"). The sigma comes from pooled_std_bootstrap_ci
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
[[nodiscard]] std::vector<PlacementNoise> placement_noise(const PlacementStats& stats);

}  // namespace imutk::stats
