#pragma once
// Data quality of each recording, before anything is averaged: spikes, stuck and saturated values, clock gaps,
// and recordings whose mean or std is far from the rest of their group (leave-one-out). Each flag names the sample
// indices (0-based, in the recording as read) so a user can look at them and decide whether to exclude the
// recording (manifest "exclude" or --exclude).
#include <cstddef>
#include <string>
#include <vector>

#include "imutk/stats/placement_set.hpp"
#include "imutk/stats/recording_stats.hpp"

namespace imutk::stats {

enum class QualityKind { spike, stuck, saturation, clock_gap, outlier_recording };
[[nodiscard]] const char* to_string(QualityKind kind);

struct QualityFlag {
  std::string where;                 // the recording's manifest entry
  std::string source;
  QualityKind kind = QualityKind::spike;
  std::vector<std::size_t> samples;  // the first kMaxListedSamples affected indices (run starts for runs)
  std::size_t count = 0;             // how many samples (or runs) are affected in all
  std::string detail;                // what was measured, in words
};

inline constexpr std::size_t kMaxListedSamples = 10;

struct QualityOptions {
  // A first difference whose distance from the median difference exceeds this many robust standard deviations
  // (1.4826 x the median absolute deviation of the differences) marks a spike at the sample it jumps to. 10 robust
  // sigmas is never reached by Gaussian noise in fewer than 1e20 samples.
  double spike_sigmas = 10.0;
  // A run of identical values is flagged when runs this long would be expected fewer than this many times in the
  // recording given how often consecutive samples are equal overall (quantised data repeat values naturally).
  double stuck_expected_count = 1e-3;
  std::size_t min_stuck_run = 5;
  // A time step longer than this multiple of the median step is a clock gap; a non-increasing one always is.
  double gap_factor = 1.5;
  // Leave-one-out: a recording whose log std or mean lies outside the others' two-sided t prediction interval at
  // this level (Bonferroni over the group's recordings) is an outlier recording. Needs three or more recordings.
  double outlier_alpha = 0.01;
};

// Spikes, stuck values, saturation and clock gaps of one recording.
std::vector<QualityFlag> recording_quality(const Recording& recording, const QualityOptions& options = {});

// Leave-one-out outliers among a group's recordings (by their log std and by their mean).
std::vector<QualityFlag> group_outliers(const std::vector<RecordingStats>& recordings,
                                        const QualityOptions& options = {});

}  // namespace imutk::stats
