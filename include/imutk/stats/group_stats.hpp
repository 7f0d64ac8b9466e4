#pragma once
// Per-group figures: the usual ones (mean over recordings of each recording's std and mean) and better ones.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "imutk/stats/bootstrap.hpp"
#include "imutk/stats/pooled.hpp"
#include "imutk/stats/published.hpp"
#include "imutk/stats/quality.hpp"
#include "imutk/stats/recording_stats.hpp"

namespace imutk::stats {

// One point of the group's Allan deviation: the recordings' Allan variances averaged at one averaging factor.
struct GroupAllanPoint {
  long m = 0;
  double tau = 0.0;  // mean over recordings of m / rate
  double dev = 0.0;  // sqrt(mean of the recordings' dev^2)
  // The recordings' own bounds pooled the same way: the bounds of a typical single recording, wider than those of
  // the pooled estimate (which has more degrees of freedom), so they err on the cautious side.
  double lo = 0.0, hi = 0.0;
};

struct GroupStats {
  GroupId id;            // Group::id
  std::string name;      // "A", "E (motor disabled)": qualified_name(id)
  std::string placement;
  std::optional<std::array<double, 3>> position_m;
  std::string description;
  std::vector<Condition> conditions;
  std::vector<RecordingStats> recordings;
  double mean_of_stds = 0.0;    // mean over recordings of each recording's std
  double mean_of_means = 0.0;   // mean over recordings of each recording's mean
  PooledStd pooled;             // with the chi-squared interval on the pooled dof (samples treated as independent)
  Interval pooled_std_bootstrap;  // percentile bootstrap over recordings
  double between_recording_std_of_mean = 0.0;  // sample std of the recording means
  double mean_stderr = 0.0;     // between_recording_std_of_mean / sqrt(recordings)
  std::vector<GroupAllanPoint> oadev;
  std::vector<QualityFlag> quality;  // per recording, and leave-one-out outliers among them
  std::optional<PublishedCheck> published_std;
  std::optional<PublishedCheck> published_mean;
  // Which published figures the data does not support: "std", "mean".
  [[nodiscard]] std::vector<std::string> mismatches() const;
};

struct GroupOptions {
  double confidence = 0.95;
  BootstrapOptions bootstrap;  // its confidence is overwritten by `confidence`
};

// Throws InputError when the group has fewer than two recordings.
GroupStats compute_group_stats(const Group& group, std::vector<RecordingStats> recordings,
                               const GroupOptions& options = {});

}  // namespace imutk::stats
