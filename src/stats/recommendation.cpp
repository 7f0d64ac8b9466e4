#include "imutk/stats/recommendation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/core/quantile.hpp"

namespace imutk::stats {
namespace {

// Allan variance of one recording at tau, log-log interpolated between the octave points around it.
double allan_variance_at(const RecordingStats& recording, double tau) {
  const auto& points = recording.oadev.points;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const auto& a = points[i];
    const auto& b = points[i + 1];
    if (tau < a.tau || tau > b.tau || !(a.dev > 0.0) || !(b.dev > 0.0)) continue;
    const double w = std::log(tau / a.tau) / std::log(b.tau / a.tau);
    return std::exp(2.0 * ((1.0 - w) * std::log(a.dev) + w * std::log(b.dev)));
  }
  if (points.size() == 1 && std::abs(points[0].tau - tau) <= 1e-9 * tau) return points[0].dev * points[0].dev;
  const std::string range = format_number(points.empty() ? 0.0 : points.front().tau, digits::measured) + " to " +
                            format_number(points.empty() ? 0.0 : points.back().tau, digits::measured) + " s";
  throw UsageError("--criterion adev: tau " + std::to_string(tau) + " s is outside the Allan curve of " +
                   recording.source + " (" + range + ")");
}

// The criterion over a resample (indices into the group's recordings).
double value_over(const GroupStats& group, const Criterion& criterion, const std::vector<std::size_t>& indices) {
  double sum = 0.0;
  for (const std::size_t i : indices)
    sum += criterion.kind == CriterionKind::std ? group.recordings[i].std
                                                : allan_variance_at(group.recordings[i], criterion.tau_s);
  const double mean = sum / static_cast<double>(indices.size());
  return criterion.kind == CriterionKind::std ? mean : std::sqrt(mean);
}

std::vector<std::size_t> all_indices(std::size_t n) {
  std::vector<std::size_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = i;
  return out;
}

}  // namespace

Criterion parse_criterion(std::string_view text) {
  if (text == "std") return {};
  if (text == "balance") return {CriterionKind::balance, 0.0};
  if (text.substr(0, 5) == "adev:") {
    const std::string number(text.substr(5));
    double tau = 0.0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), tau);
    if (error == std::errc() && end == number.data() + number.size() && std::isfinite(tau) && tau > 0.0)
      return {CriterionKind::allan_deviation, tau};
  }
  throw UsageError("--criterion: expected std, adev:TAU (TAU in seconds, > 0) or balance, got '" + std::string(text) + "'");
}

std::string describe(const Criterion& criterion) {
  if (criterion.kind == CriterionKind::std) return "mean of the recordings' standard deviations";
  if (criterion.kind == CriterionKind::balance) return "predicted balance performance";
  return "Allan deviation at tau = " + format_number(criterion.tau_s) + " s";
}

std::string key(const Criterion& criterion) {
  if (criterion.kind == CriterionKind::std) return "std";
  if (criterion.kind == CriterionKind::balance) return "balance";
  return "adev:" + format_number(criterion.tau_s);
}

double criterion_value(const GroupStats& group, const Criterion& criterion) {
  if (criterion.kind == CriterionKind::balance)
    throw UsageError("the balance criterion has no value from the recordings alone: it needs the simulation");
  return value_over(group, criterion, all_indices(group.recordings.size()));
}

std::vector<Recommendation> recommend(const PlacementStats& stats, const Criterion& criterion,
                                      const BootstrapOptions& bootstrap) {
  if (criterion.kind == CriterionKind::balance)
    throw UsageError("--criterion balance ranks by the balance simulation: it needs --simulate");
  std::vector<Recommendation> out;
  for (const auto& across : stats.across) {
    std::vector<const GroupStats*> groups;
    for (const auto& name : across.groups)
      for (const auto& g : stats.groups)
        if (g.name == name) groups.push_back(&g);
    Recommendation r;
    r.at = across.at;
    r.criterion = describe(criterion);
    r.criterion_key = key(criterion);
    r.resamples = bootstrap.resamples;
    std::vector<double> values;
    for (const GroupStats* g : groups) values.push_back(criterion_value(*g, criterion));
    const std::size_t best = static_cast<std::size_t>(std::min_element(values.begin(), values.end()) - values.begin());

    // Resample every group's recordings; count wins and keep the log ratio of each group to the best.
    std::mt19937_64 engine(bootstrap.seed);
    std::vector<std::size_t> wins(groups.size(), 0);
    std::vector<std::vector<double>> log_ratio(groups.size());
    std::vector<double> resampled(groups.size());
    for (std::size_t b = 0; b < bootstrap.resamples; ++b) {
      for (std::size_t g = 0; g < groups.size(); ++g) {
        std::vector<std::size_t> indices(groups[g]->recordings.size());
        for (auto& i : indices) i = resample_index(engine, indices.size());
        resampled[g] = value_over(*groups[g], criterion, indices);
      }
      ++wins[static_cast<std::size_t>(std::min_element(resampled.begin(), resampled.end()) - resampled.begin())];
      for (std::size_t g = 0; g < groups.size(); ++g) log_ratio[g].push_back(std::log(resampled[g] / resampled[best]));
    }
    for (std::size_t g = 0; g < groups.size(); ++g)
      r.candidates.push_back({groups[g]->name, values[g],
                              static_cast<double>(wins[g]) / static_cast<double>(std::max<std::size_t>(1, bootstrap.resamples))});
    std::stable_sort(r.candidates.begin(), r.candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.value < b.value; });

    if (criterion.kind == CriterionKind::std) {
      for (const auto& entry : across.ranking)
        if (entry.group == groups[best]->name) r.indistinguishable = entry.not_distinguishable_from;
      r.indistinguishable_rule = "Welch tests on the log of each recording's std, Holm-adjusted, at " +
                                 std::to_string(static_cast<int>(std::lround(100.0 * (1.0 - stats.confidence)))) + " %";
    } else {
      const double alpha = 1.0 - stats.confidence;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        if (g == best) continue;
        std::sort(log_ratio[g].begin(), log_ratio[g].end());
        if (quantile_sorted(log_ratio[g], alpha / 2.0) <= 0.0) r.indistinguishable.push_back(groups[g]->name);
      }
      r.indistinguishable_rule = "a placement is indistinguishable when the bootstrap " +
                                 std::to_string(static_cast<int>(std::lround(100.0 * stats.confidence))) +
                                 " % interval of its ratio to the best includes 1";
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace imutk::stats
