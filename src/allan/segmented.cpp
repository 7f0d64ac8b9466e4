#include "imutk/allan/segmented.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "imutk/allan/confidence.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

// The pooled estimate at one factor: n-weighted variance, the terms used, and each contributing segment's share.
struct Pooled {
  double variance = 0.0;
  long n = 0;
  long longest_n = 0;                                // the longest segment's own terms (Stable32's B1 count)
  std::vector<std::pair<std::size_t, long>> terms;   // (segment length, n_s) of the segments that contribute
};

Pooled pool(std::span<const std::span<const double>> segments, std::size_t longest, Deviation deviation, long m,
            double tau0) {
  Pooled pooled;
  double weighted = 0.0;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (m > max_averaging_factor(deviation, segments[s].size())) continue;
    const VarianceAtTau v = estimate(deviation, segments[s], m, tau0);
    if (v.n < 1) continue;
    weighted += v.variance * static_cast<double>(v.n);
    pooled.n += v.n;
    pooled.terms.emplace_back(segments[s].size(), v.n);
    if (s == longest) pooled.longest_n = v.n;
  }
  pooled.variance = pooled.n > 0 ? weighted / static_cast<double>(pooled.n) : 0.0;
  return pooled;
}

// Satterthwaite's edf of the n-weighted mean of independent segment estimates; segments of one length share nu_s.
double pooled_edf(const Pooled& pooled, Deviation deviation, int alpha, long m) {
  std::map<std::size_t, double> edf_of_length;
  double inverse = 0.0;
  for (const auto& [length, n] : pooled.terms) {
    auto found = edf_of_length.find(length);
    if (found == edf_of_length.end())
      found = edf_of_length.emplace(length, equivalent_dof(deviation, alpha, m, length)).first;
    const double w = static_cast<double>(n) / static_cast<double>(pooled.n);
    inverse += w * w / found->second;
  }
  return 1.0 / inverse;
}

// The samples of each continuous segment: [begin, end) between the breaks.
std::vector<std::pair<std::size_t, std::size_t>> sample_segments(std::size_t samples,
                                                                 std::span<const std::size_t> breaks) {
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  std::size_t begin = 0;
  for (const std::size_t k : breaks) {
    if (k <= begin || k >= samples) throw UsageError("gap positions must ascend within the samples");
    segments.emplace_back(begin, k);
    begin = k;
  }
  segments.emplace_back(begin, samples);
  return segments;
}

}  // namespace

std::size_t longest_segment(std::size_t samples, std::span<const std::size_t> breaks) {
  std::size_t longest = 0;
  for (const auto& [begin, end] : sample_segments(samples, breaks)) longest = std::max(longest, end - begin);
  return longest;
}

std::vector<std::span<const double>> segment_phases(std::span<const double> samples,
                                                    std::span<const std::size_t> breaks, double rate_hz,
                                                    DataType type, PhaseArray& storage) {
  const auto segments = sample_segments(samples.size(), breaks);
  std::vector<std::span<const double>> parts;
  if (type == DataType::angle) {
    for (const auto& [begin, end] : segments) parts.push_back(samples.subspan(begin, end - begin));
    return parts;
  }
  storage.resize(samples.size() + segments.size());
  std::size_t offset = 0;
  for (const auto& [begin, end] : segments) {
    const std::span<double> part(storage.data() + offset, end - begin + 1);
    rate_to_phase(samples.subspan(begin, end - begin), rate_hz, part);
    parts.emplace_back(part);
    offset += part.size();
  }
  return parts;
}

AllanCurve compute_segmented(std::span<const double> data, std::span<const std::size_t> breaks, double rate_hz,
                             DataType type, Deviation deviation, std::span<const long> averaging_factors,
                             const DeviationOptions& options) {
  if (breaks.empty()) return compute(data, rate_hz, type, deviation, averaging_factors, options);
  PhaseArray storage;
  const auto parts = segment_phases(data, breaks, rate_hz, type, storage);
  return compute_segmented(parts, rate_hz, type, deviation, averaging_factors, options);
}

AllanCurve compute_segmented(std::span<const std::span<const double>> segments, double rate_hz, DataType type,
                             Deviation deviation, std::span<const long> averaging_factors,
                             const DeviationOptions& options, const ProgressCallback& progress) {
  if (segments.empty()) throw InputError("no samples for " + to_string(deviation));
  std::size_t longest = 0;
  for (std::size_t s = 1; s < segments.size(); ++s)
    if (segments[s].size() > segments[longest].size()) longest = s;
  if (segments.size() == 1)
    return compute_from_phase(segments[0], rate_hz, type, deviation, averaging_factors, options, progress);
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw UsageError("sample rate must be positive and finite, got " + std::to_string(rate_hz) + " Hz");
  if (options.bounds && !(options.confidence > 0.0 && options.confidence < 1.0))
    throw UsageError("confidence level must be between 0 and 1, got " + std::to_string(options.confidence));
  const std::span<const double> main = segments[longest];
  const long max_m = max_averaging_factor(deviation, main.size());
  if (max_m < 1)
    throw InputError("too few samples for " + to_string(deviation) + ": the longest segment between gaps has " +
                     std::to_string(main.size()) + " phase samples, at least 3 are needed");
  for (const long m : averaging_factors)
    if (m < 1) throw UsageError("averaging factor must be at least 1, got " + std::to_string(m));
  const double tau0 = 1.0 / rate_hz;
  AllanCurve curve;
  curve.deviation = deviation;
  curve.data_type = type;
  curve.rate_hz = rate_hz;
  std::optional<int> previous_alpha, reliable_alpha;  // as in compute_from_phase, on the longest segment
  std::size_t done = 0;
  for (const long m : averaging_factors) {
    if (m > max_m) continue;
    const Pooled pooled = pool(segments, longest, deviation, m, tau0);
    AllanPoint point;
    point.m = m;
    point.tau = static_cast<double>(m) * tau0;
    point.n = pooled.n;
    point.dev = std::sqrt(pooled.variance);
    if (options.bounds) {
      point.alpha = identify_noise(main, type, deviation, m, pooled.longest_n, previous_alpha, options.noise_id,
                                   reliable_alpha)
                        .alpha;
      point.edf = pooled_edf(pooled, deviation, point.alpha, m);
      const Interval bounds = chi_squared_bounds(point.dev, point.edf, options.confidence);
      point.lo = bounds.lo;
      point.hi = bounds.hi;
      previous_alpha = point.alpha;
      if (non_overlapping_averages(main.size(), m) >= monotone_below_averages) reliable_alpha = point.alpha;
    }
    curve.points.push_back(point);
    report_progress(progress, static_cast<double>(++done) / static_cast<double>(averaging_factors.size()),
                    to_string(deviation));
  }
  return curve;
}

}  // namespace imutk::allan
