#include "imutk/stats/placement.hpp"

#include <algorithm>
#include <cmath>

#include "imutk/stats/holm.hpp"

namespace imutk::stats {
namespace {

std::vector<double> log_stds(const GroupStats& group) {
  std::vector<double> out;
  for (const auto& recording : group.recordings) out.push_back(std::log(recording.std));
  return out;
}

// Compares the recordings' stds of two groups on the log scale; the difference of mean logs is the log of the
// geometric-mean ratio, so the Welch interval maps to an interval of the ratio.
StdComparison compare_stds(const GroupStats& a, const GroupStats& b, double confidence) {
  StdComparison out;
  out.a = a.name;
  out.b = b.name;
  out.std_a = a.mean_of_stds;
  out.std_b = b.mean_of_stds;
  out.welch = welch_test(log_stds(a), log_stds(b), confidence);
  out.ratio = std::exp(out.welch.difference);
  out.ratio_ci = {std::exp(out.welch.ci.lo), std::exp(out.welch.ci.hi)};
  out.p_holm = out.welch.p;
  out.significant = out.p_holm < 1.0 - confidence;
  return out;
}

FTest sample_level_test(const std::vector<const GroupStats*>& groups, const PlacementSet& set) {
  std::vector<std::vector<double>> residuals;
  for (const GroupStats* group : groups) {
    std::vector<double> values;
    for (const auto& source : set.groups)
      if (source.name == group->name)
        for (std::size_t r = 0; r < source.recordings.size(); ++r)
          for (const double x : source.recordings[r].values) values.push_back(x - group->recordings[r].mean);
    residuals.push_back(std::move(values));
  }
  return levene(residuals, LeveneCenter::median);
}

AcrossPlacements compare_placements(const std::vector<const GroupStats*>& groups, const PlacementSet& set,
                                    double confidence) {
  AcrossPlacements out;
  out.at = groups.front()->conditions;
  std::vector<std::vector<double>> logs;
  for (const GroupStats* group : groups) {
    out.groups.push_back(group->name);
    logs.push_back(log_stds(*group));
  }
  out.log_std_anova = one_way_anova(logs);
  out.brown_forsythe_on_log_stds = levene(logs, LeveneCenter::median);
  out.sample_level_brown_forsythe = sample_level_test(groups, set);

  for (std::size_t i = 0; i < groups.size(); ++i)
    for (std::size_t j = i + 1; j < groups.size(); ++j)
      out.pairwise.push_back(compare_stds(*groups[i], *groups[j], confidence));
  std::vector<double> p;
  for (const auto& comparison : out.pairwise) p.push_back(comparison.welch.p);
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t k = 0; k < out.pairwise.size(); ++k) {
    out.pairwise[k].p_holm = adjusted[k];
    out.pairwise[k].significant = adjusted[k] < 1.0 - confidence;
  }

  std::vector<const GroupStats*> order = groups;
  std::stable_sort(order.begin(), order.end(),
                   [](const GroupStats* a, const GroupStats* b) { return a->mean_of_stds < b->mean_of_stds; });
  for (std::size_t r = 0; r < order.size(); ++r) {
    RankEntry entry;
    entry.rank = static_cast<int>(r + 1);
    entry.group = order[r]->name;
    entry.mean_of_stds = order[r]->mean_of_stds;
    entry.pooled_std = order[r]->pooled.value;
    for (const GroupStats* other : order) {
      if (other == order[r]) continue;
      for (const auto& comparison : out.pairwise) {
        const bool involves = (comparison.a == entry.group && comparison.b == other->name) ||
                              (comparison.b == entry.group && comparison.a == other->name);
        if (!involves) continue;
        if (comparison.significant && order[r]->mean_of_stds < other->mean_of_stds)
          entry.significantly_quieter_than.push_back(other->name);
        else if (!comparison.significant)
          entry.not_distinguishable_from.push_back(other->name);
      }
    }
    out.ranking.push_back(std::move(entry));
  }
  return out;
}

// Each group's statistics, recording by recording, with the quality flags of its recordings and its outliers.
std::vector<GroupStats> group_statistics(const PlacementSet& set, const PlacementStatsOptions& options,
                                         const ProgressCallback& progress) {
  std::vector<GroupStats> groups;
  std::size_t total = 0, done = 0;
  for (const auto& group : set.groups) total += group.recordings.size();
  GroupOptions group_options;
  group_options.confidence = options.confidence;
  group_options.bootstrap = options.bootstrap;
  for (const auto& group : set.groups) {
    std::vector<RecordingStats> recordings;
    for (const auto& recording : group.recordings) {
      report_progress(progress, static_cast<double>(done) / static_cast<double>(total), "statistics " + group.name);
      recordings.push_back(compute_recording_stats(recording, options.recording));
      ++done;
    }
    groups.push_back(compute_group_stats(group, std::move(recordings), group_options));
    auto& quality = groups.back().quality;
    for (const auto& recording : group.recordings)
      for (auto& flag : recording_quality(recording, options.quality)) quality.push_back(std::move(flag));
    for (auto& flag : group_outliers(groups.back().recordings, options.quality)) quality.push_back(std::move(flag));
  }
  report_progress(progress, 1.0, "statistics");
  return groups;
}

// The main comparison: groups sharing every condition level, in the order the levels first appear.
std::vector<AcrossPlacements> compare_across(const std::vector<GroupStats>& groups, const PlacementSet& set,
                                             double confidence) {
  std::vector<std::vector<const GroupStats*>> cells;
  for (const auto& group : groups) {
    auto cell = std::find_if(cells.begin(), cells.end(),
                             [&](const auto& c) { return c.front()->conditions == group.conditions; });
    if (cell == cells.end()) cells.push_back({&group});
    else cell->push_back(&group);
  }
  std::vector<AcrossPlacements> across;
  for (const auto& cell : cells)
    if (cell.size() >= 2) across.push_back(compare_placements(cell, set, confidence));
  return across;
}

// The effect of paired factor f (named `factor`) within one cluster (the same placement, every other condition
// equal, sorted by the factor's levels): each pair of levels, Holm-adjusted within the cluster.
void compare_levels(const std::vector<const GroupStats*>& cluster, const std::string& factor, std::size_t f,
                    double confidence, std::vector<PairedComparison>& paired) {
  const std::size_t first = paired.size();
  for (std::size_t i = 0; i < cluster.size(); ++i)
    for (std::size_t j = i + 1; j < cluster.size(); ++j) {
      const GroupStats& a = *cluster[i];
      const GroupStats& b = *cluster[j];
      PairedComparison effect;
      effect.factor = factor;
      effect.placement = a.placement;
      for (std::size_t k = 0; k < a.conditions.size(); ++k)
        if (k != f) effect.others.push_back(a.conditions[k]);
      effect.level_a = a.conditions[f].level;
      effect.level_b = b.conditions[f].level;
      effect.std_effect = compare_stds(a, b, confidence);
      std::vector<double> means_a, means_b;
      for (const auto& recording : a.recordings) means_a.push_back(recording.mean);
      for (const auto& recording : b.recordings) means_b.push_back(recording.mean);
      effect.mean_shift = welch_test(means_a, means_b, confidence);
      paired.push_back(std::move(effect));
    }
  std::vector<double> p;
  for (std::size_t k = first; k < paired.size(); ++k) p.push_back(paired[k].std_effect.welch.p);
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t k = first; k < paired.size(); ++k) {
    paired[k].std_effect.p_holm = adjusted[k - first];
    paired[k].std_effect.significant = adjusted[k - first] < 1.0 - confidence;
  }
}

// The manifest's paired factors: for each, the clusters of groups that differ in that factor only.
std::vector<PairedComparison> compare_paired(const std::vector<GroupStats>& groups, const Manifest& manifest,
                                             double confidence) {
  std::vector<PairedComparison> paired;
  for (const auto& factor : manifest.paired) {
    const auto f = static_cast<std::size_t>(
        std::find_if(manifest.factors.begin(), manifest.factors.end(),
                     [&](const Factor& x) { return x.name == factor; }) - manifest.factors.begin());
    if (f >= manifest.factors.size()) continue;
    const auto& levels = manifest.factors[f].levels;
    const auto level_rank = [&](const GroupStats* g) {
      return std::find(levels.begin(), levels.end(), g->conditions[f].level) - levels.begin();
    };
    // Clusters: the same placement with every other condition equal.
    std::vector<std::vector<const GroupStats*>> clusters;
    for (const auto& group : groups) {
      auto cluster = std::find_if(clusters.begin(), clusters.end(), [&](const auto& c) {
        if (c.front()->placement != group.placement) return false;
        for (std::size_t k = 0; k < group.conditions.size(); ++k)
          if (k != f && !(c.front()->conditions[k] == group.conditions[k])) return false;
        return true;
      });
      if (cluster == clusters.end()) clusters.push_back({&group});
      else cluster->push_back(&group);
    }
    for (auto& cluster : clusters) {
      if (cluster.size() < 2) continue;
      std::stable_sort(cluster.begin(), cluster.end(),
                       [&](const GroupStats* a, const GroupStats* b) { return level_rank(a) < level_rank(b); });
      compare_levels(cluster, factor, f, confidence, paired);
    }
  }
  return paired;
}

}  // namespace

PlacementStats analyse(const PlacementSet& set, const PlacementStatsOptions& options,
                       const ProgressCallback& progress) {
  PlacementStats out;
  out.name = set.manifest.name;
  out.signal_name = set.manifest.signal_name;
  out.units = set.manifest.signal_units;
  out.confidence = options.confidence;
  out.groups = group_statistics(set, options, progress);
  out.across = compare_across(out.groups, set, options.confidence);
  out.paired = compare_paired(out.groups, set.manifest, options.confidence);
  return out;
}

}  // namespace imutk::stats
