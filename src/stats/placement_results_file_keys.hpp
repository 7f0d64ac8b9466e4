#pragma once
// results.json's keys, one table per object (core/key_table.hpp): placement_results_file.cpp's writer builds each
// object from its table and its reader accepts exactly the table (schema 1: the table and the keys of older
// layouts). placement_results_file_test checks that a full file uses every key of every table.
#include <string_view>

#include "imutk/core/key_table.hpp"

namespace imutk::stats::results_keys {

using namespace std::string_view_literals;

// The root; besides these, the simulation's parts: keys beginning with one of part_prefixes.
inline constexpr std::array root{"schema_version"sv, "name"sv,   "signal"sv, "design"sv,   "confidence"sv,
                                 "recommendation"sv, "groups"sv, "tests"sv,  "findings"sv, "provenance"sv};
inline constexpr std::array part_prefixes{"balance_prediction"sv, "placement_map"sv};
inline constexpr std::array signal{"name"sv, "units"sv};
inline constexpr std::array design{"factors"sv, "paired"sv};
inline constexpr std::array factor{"name"sv, "levels"sv};

inline constexpr std::array recommendation{"at"sv,
                                           "criterion"sv,
                                           "criterion_key"sv,
                                           "best"sv,
                                           "candidates"sv,
                                           "indistinguishable_from_best"sv,
                                           "indistinguishable_rule"sv,
                                           "resamples"sv,
                                           "resampled"sv,
                                           "ranking_rule"sv};
// "summary" and "measures" (by name: success_rate, runs, ...) for the balance criterion only.
inline constexpr std::array candidate{"group"sv, "value"sv, "probability_best"sv, "summary"sv, "measures"sv};

inline constexpr std::array group{"name"sv,
                                  "placement"sv,
                                  "position_m"sv,
                                  "description"sv,
                                  "conditions"sv,
                                  "position"sv,
                                  "label"sv,
                                  "quality"sv,
                                  "excluded"sv,
                                  "recordings"sv,
                                  "mean_of_means"sv,
                                  "mean_of_stds"sv,
                                  "pooled_std"sv,
                                  "pooled_std_dof"sv,
                                  "pooled_std_ci"sv,
                                  "pooled_std_ci_method"sv,
                                  "pooled_std_bootstrap_ci"sv,
                                  "between_recording_std_of_mean"sv,
                                  "mean_stderr"sv,
                                  "oadev"sv,
                                  "published"sv,
                                  "mismatch"sv};
inline constexpr std::array quality{"entry"sv, "source"sv, "issue"sv, "samples"sv, "count"sv, "detail"sv};
inline constexpr std::array excluded{"entry"sv, "source"sv, "reason"sv};
inline constexpr std::array group_point{"m"sv, "tau"sv, "dev"sv};
inline constexpr std::array published{"std"sv, "mean"sv};
inline constexpr std::array check{"published"sv,  "decimals"sv,  "recomputed"sv,
                                  "difference"sv, "tolerance"sv, "supported"sv};

inline constexpr std::array recording{
    "source"sv,         "entry"sv, "n"sv,   "rate_hz"sv,           "duration_s"sv,         "mean"sv, "std"sv,
    "rms_about_mean"sv, "min"sv,   "max"sv, "drift_slope_per_s"sv, "drift_slope_stderr"sv, "oadev"sv};
inline constexpr std::array recording_point{"m"sv, "tau"sv, "dev"sv, "lo"sv, "hi"sv, "n"sv};

inline constexpr std::array tests{"across_placements"sv, "paired"sv};
inline constexpr std::array across{
    "at"sv,       "groups"sv, "primary"sv, "brown_forsythe_on_log_stds"sv, "sample_level_brown_forsythe"sv,
    "pairwise"sv, "ranking"sv};
inline constexpr std::array f_test{"method"sv, "observations"sv, "statistic"sv, "df1"sv, "df2"sv, "p"sv};
inline constexpr std::array pairwise{"method"sv, "alpha"sv, "comparisons"sv};
inline constexpr std::array comparison{
    "a"sv,         "b"sv, "mean_of_stds_a"sv, "mean_of_stds_b"sv, "std_ratio"sv, "std_ratio_ci"sv, "welch_t"sv,
    "welch_dof"sv, "p"sv, "p_holm"sv,         "significant"sv};
inline constexpr std::array ranking{"rank"sv,
                                    "group"sv,
                                    "mean_of_stds"sv,
                                    "pooled_std"sv,
                                    "significantly_quieter_than"sv,
                                    "not_distinguishable_from"sv};
inline constexpr std::array paired{"factor"sv,  "placement"sv, "others"sv,    "level_a"sv,
                                   "level_b"sv, "std"sv,       "mean_shift"sv};
inline constexpr std::array mean_shift{"difference"sv, "ci"sv, "p"sv};

inline constexpr std::array provenance{"manifest"sv, "source"sv,        "migration"sv, "tool"sv,
                                       "command"sv,  "generated_utc"sv, "recordings"sv};
inline constexpr std::array provenance_recording{"entry"sv, "file"sv, "variable_or_column"sv, "excluded"sv};

// Schema 1 (the releases before version 2) wrote these besides the current keys; its reader reads the root and
// the groups only.
inline constexpr std::array legacy_root_only{"balance_prediction"sv, "ranking"sv, "placement_map"sv};
inline constexpr std::array legacy_group_only{"motor"sv};

}  // namespace imutk::stats::results_keys
