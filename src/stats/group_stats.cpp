#include "imutk/stats/group_stats.hpp"

#include <cmath>
#include <map>

#include "imutk/core/error.hpp"
#include "imutk/stats/descriptive.hpp"

namespace imutk::stats {
namespace {

// The group's Allan deviation at the averaging factors every recording has: the mean of the Allan variances
// (the estimator that pools the recordings), with tau the mean of m / rate.
std::vector<GroupAllanPoint> pool_oadev(const std::vector<RecordingStats>& recordings) {
  std::map<long, std::pair<std::size_t, GroupAllanPoint>> by_factor;
  for (const auto& recording : recordings)
    for (const auto& point : recording.oadev.points) {
      auto& [count, pooled] = by_factor[point.m];
      ++count;
      pooled.m = point.m;
      pooled.tau += point.tau;
      pooled.dev += point.dev * point.dev;
      pooled.lo += point.lo * point.lo;
      pooled.hi += point.hi * point.hi;
    }
  std::vector<GroupAllanPoint> out;
  for (auto& [m, entry] : by_factor) {
    auto& [count, pooled] = entry;
    if (count != recordings.size()) continue;
    const auto n = static_cast<double>(count);
    pooled.tau /= n;
    pooled.dev = std::sqrt(pooled.dev / n);
    pooled.lo = std::sqrt(pooled.lo / n);
    pooled.hi = std::sqrt(pooled.hi / n);
    out.push_back(pooled);
  }
  return out;
}

}  // namespace

std::vector<std::string> GroupStats::mismatches() const {
  std::vector<std::string> out;
  if (published_std && !published_std->supported) out.emplace_back("std");
  if (published_mean && !published_mean->supported) out.emplace_back("mean");
  return out;
}

GroupStats compute_group_stats(const Group& group, std::vector<RecordingStats> recordings,
                               const GroupOptions& options) {
  if (recordings.size() < 2)
    throw InputError("group " + group.name + " has " + std::to_string(recordings.size()) +
                     " recording(s); at least two are needed");
  GroupStats out;
  out.id = group.id;
  out.name = group.name;
  out.placement = group.placement;
  out.position_m = group.position_m;
  out.description = group.description;
  out.conditions = group.conditions;
  std::vector<double> stds, means;
  std::vector<std::size_t> counts;
  for (const auto& recording : recordings) {
    stds.push_back(recording.std);
    means.push_back(recording.mean);
    counts.push_back(recording.samples);
  }
  out.mean_of_stds = mean_of(stds);
  out.mean_of_means = mean_of(means);
  out.pooled = pooled_std(stds, counts, options.confidence);
  BootstrapOptions bootstrap = options.bootstrap;
  bootstrap.confidence = options.confidence;
  out.pooled_std_bootstrap = bootstrap_interval(
      recordings.size(),
      [&](std::span<const std::size_t> indices) {
        double squares = 0.0, dof = 0.0;
        for (const std::size_t i : indices) {
          const auto d = static_cast<double>(counts[i] - 1);
          squares += d * stds[i] * stds[i];
          dof += d;
        }
        return std::sqrt(squares / dof);
      },
      bootstrap);
  out.between_recording_std_of_mean = sample_std_of(means);
  out.mean_stderr = out.between_recording_std_of_mean / std::sqrt(static_cast<double>(means.size()));
  out.recordings = std::move(recordings);
  out.oadev = pool_oadev(out.recordings);
  if (group.published) {
    if (group.published->std) out.published_std = check_published(*group.published->std, out.mean_of_stds);
    if (group.published->mean) out.published_mean = check_published(*group.published->mean, out.mean_of_means);
  }
  return out;
}

}  // namespace imutk::stats
