#include "imutk/stats/quality.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>


#include "imutk/core/number_format.hpp"

namespace imutk::stats {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

QualityFlag flag(const Recording& recording, QualityKind kind, const std::vector<std::size_t>& indices,
                 std::string detail) {
  QualityFlag out{recording.where, recording.source, kind, {}, indices.size(), std::move(detail)};
  out.samples.assign(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(
                                                            std::min(indices.size(), kMaxListedSamples)));
  return out;
}

void find_spikes(const Recording& r, const QualityOptions& o, std::vector<QualityFlag>& out) {
  const auto& x = r.values;
  if (x.size() < 8) return;
  std::vector<double> d(x.size() - 1);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) d[i] = x[i + 1] - x[i];
  const double centre = median(d);
  std::vector<double> deviation(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) deviation[i] = std::abs(d[i] - centre);
  double scale = 1.4826 * median(deviation);
  if (!(scale > 0.0)) {  // mostly repeated values: the mean absolute deviation still measures the steps
    double sum = 0.0;
    for (const double v : deviation) sum += v;
    scale = 1.2533 * sum / static_cast<double>(deviation.size());
  }
  if (!(scale > 0.0)) return;
  std::vector<std::size_t> at;
  double worst = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double z = deviation[i] / scale;
    if (z <= o.spike_sigmas) continue;
    worst = std::max(worst, z);
    // A spike is a jump there and back: count the sample jumped to once, not also the jump back from it.
    if (at.empty() || at.back() != i) at.push_back(i + 1);
  }
  if (!at.empty())
    out.push_back(flag(r, QualityKind::spike, at,
                       "first difference up to " + format_number(worst, digits::measured) +
                           " robust sigmas from the median difference "
                           "(robust sigma " +
                           format_number(scale, digits::measured) + ", threshold " +
                           format_number(o.spike_sigmas, digits::measured) + ")"));
}

// Runs of identical consecutive values, as (start, length).
std::vector<std::pair<std::size_t, std::size_t>> equal_runs(const std::vector<double>& x) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < x.size();) {
    std::size_t j = i + 1;
    while (j < x.size() && x[j] == x[i]) ++j;
    if (j - i > 1) runs.emplace_back(i, j - i);
    i = j;
  }
  return runs;
}

void find_stuck_and_saturated(const Recording& r, const QualityOptions& o, std::vector<QualityFlag>& out) {
  const auto& x = r.values;
  if (x.size() < 8) return;
  std::size_t equal = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) equal += x[i + 1] == x[i];
  const double p_equal = static_cast<double>(equal) / static_cast<double>(x.size() - 1);
  const auto runs = equal_runs(x);
  // Expected number of runs of length >= L: about n * p^(L-1).
  const auto unlikely = [&](std::size_t length) {
    return length >= o.min_stuck_run &&
           static_cast<double>(x.size()) * std::pow(p_equal, static_cast<double>(length - 1)) < o.stuck_expected_count;
  };
  const auto [min_it, max_it] = std::minmax_element(x.begin(), x.end());
  std::vector<std::size_t> stuck, saturated;
  std::size_t longest = 0, longest_at_extreme = 0;
  for (const auto& [start, length] : runs) {
    const bool at_extreme = x[start] == *min_it || x[start] == *max_it;
    if (at_extreme && length >= 2 && p_equal < 0.05) {
      saturated.push_back(start);
      longest_at_extreme = std::max(longest_at_extreme, length);
    } else if (unlikely(length)) {
      stuck.push_back(start);
      longest = std::max(longest, length);
    }
  }
  if (!stuck.empty())
    out.push_back(flag(r, QualityKind::stuck, stuck,
                       std::to_string(stuck.size()) + " run(s) of identical values, the longest " +
                           std::to_string(longest) + " samples; consecutive samples are equal " +
                           format_number(100.0 * p_equal, digits::measured) + " % of the time elsewhere"));
  if (!saturated.empty())
    out.push_back(
        flag(r, QualityKind::saturation, saturated,
             "repeated samples at the recording's extreme value (" + format_number(*min_it, digits::measured) + " or " +
                 format_number(*max_it, digits::measured) + "), the longest run " + std::to_string(longest_at_extreme) +
                 " samples, in a signal that otherwise rarely repeats a value"));
}

void find_clock_gaps(const Recording& r, const QualityOptions& o, std::vector<QualityFlag>& out) {
  const auto& t = r.time_s;
  if (t.size() < 3) return;
  std::vector<double> steps(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) steps[i] = t[i + 1] - t[i];
  const double typical = median(steps);
  std::vector<std::size_t> at;
  double longest = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (!(steps[i] > 0.0) || steps[i] > o.gap_factor * typical) {
      at.push_back(i + 1);
      longest = std::max(longest, std::abs(steps[i]));
    }
  if (!at.empty())
    out.push_back(flag(r, QualityKind::clock_gap, at,
                       "time steps of up to " + format_number(longest, digits::measured) +
                           " s (or not increasing) against a median step of " +
                           format_number(typical, digits::measured) + " s"));
}

}  // namespace

const char* to_string(QualityKind kind) {
  switch (kind) {
    case QualityKind::spike: return "spike";
    case QualityKind::stuck: return "stuck values";
    case QualityKind::saturation: return "saturation";
    case QualityKind::clock_gap: return "clock gap";
    case QualityKind::outlier_recording: return "outlier recording";
  }
  return "?";
}

std::vector<QualityFlag> recording_quality(const Recording& recording, const QualityOptions& options) {
  std::vector<QualityFlag> out;
  find_spikes(recording, options, out);
  find_stuck_and_saturated(recording, options, out);
  find_clock_gaps(recording, options, out);
  return out;
}

std::vector<QualityFlag> group_outliers(const std::vector<RecordingStats>& recordings, const QualityOptions& options) {
  std::vector<QualityFlag> out;
  const std::size_t n = recordings.size();
  if (n < 3) return out;
  const double level = 1.0 - options.outlier_alpha / (2.0 * static_cast<double>(n));
  // With three recordings the others' spread rests on one degree of freedom: still a valid (very wide) interval.
  const double t_crit = boost::math::quantile(boost::math::students_t(static_cast<double>(n - 2)), level);
  struct Measure {
    const char* name;
    double (*value)(const RecordingStats&);
  };
  const Measure measures[] = {{"log std", [](const RecordingStats& r) { return std::log(r.std); }},
                              {"mean", [](const RecordingStats& r) { return r.mean; }}};
  for (std::size_t i = 0; i < n; ++i) {
    std::string detail;
    for (const auto& measure : measures) {
      double sum = 0.0, sum2 = 0.0;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) sum += measure.value(recordings[j]);
      const double mean = sum / static_cast<double>(n - 1);
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) sum2 += std::pow(measure.value(recordings[j]) - mean, 2);
      const double sd = std::sqrt(sum2 / static_cast<double>(n - 2));
      if (!(sd > 0.0)) continue;
      const double t = (measure.value(recordings[i]) - mean) / (sd * std::sqrt(1.0 + 1.0 / static_cast<double>(n - 1)));
      if (std::abs(t) > t_crit)
        detail += std::string(detail.empty() ? "" : "; ") + measure.name + " " +
                  format_number(measure.value(recordings[i]), digits::measured) + " against " +
                  format_number(mean, digits::measured) + " +- " + format_number(sd, digits::measured) +
                  " in the other " + std::to_string(n - 1) + " (t = " + format_number(t, digits::measured) +
                  ", limit " + format_number(t_crit, digits::measured) + ")";
    }
    if (!detail.empty())
      out.push_back({recordings[i].where, recordings[i].source, QualityKind::outlier_recording, {}, 1, detail});
  }
  return out;
}

}  // namespace imutk::stats
