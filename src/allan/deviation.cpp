#include "imutk/allan/deviation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "imutk/allan/confidence.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/noise_id.hpp"
#include "imutk/allan/oadev_sweep.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

struct Name {
  Deviation deviation;
  const char* text;
};
constexpr Name deviation_names[] = {{Deviation::adev, "adev"},   {Deviation::oadev, "oadev"},
                                    {Deviation::mdev, "mdev"},   {Deviation::hdev, "hdev"},
                                    {Deviation::ohdev, "ohdev"}, {Deviation::tdev, "tdev"},
                                    {Deviation::totdev, "totdev"}};

void check_rate(double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw UsageError("sample rate must be positive and finite, got " + std::to_string(rate_hz) + " Hz");
}

}  // namespace

AllanCurve compute_from_phase(std::span<const double> phase, double rate_hz, DataType type, Deviation deviation,
                              std::span<const long> averaging_factors, const DeviationOptions& options,
                              const ProgressCallback& progress) {
  check_rate(rate_hz);
  if (options.bounds && !(options.confidence > 0.0 && options.confidence < 1.0))
    throw UsageError("confidence level must be between 0 and 1, got " + std::to_string(options.confidence));
  const long max_m = max_averaging_factor(deviation, phase.size());
  if (max_m < 1)
    throw InputError("too few samples for " + to_string(deviation) + ": " + std::to_string(phase.size()) +
                     " phase samples, at least 3 are needed");
  const double tau0 = 1.0 / rate_hz;
  AllanCurve curve;
  curve.deviation = deviation;
  curve.data_type = type;
  curve.rate_hz = rate_hz;
  curve.points.reserve(averaging_factors.size());
  for (const long m : averaging_factors)
    if (m < 1) throw UsageError("averaging factor must be at least 1, got " + std::to_string(m));
  // OADEV with bounds on rate data: the deviations and the lag-1 series' sums in one sweep over the phase.
  const bool one_sweep = deviation == Deviation::oadev && options.bounds && type == DataType::rate &&
                         std::is_sorted(averaging_factors.begin(), averaging_factors.end());
  OadevSweep sweep;
  if (one_sweep) sweep = oadev_sweep(phase, averaging_factors, tau0, true, lag1_min_averages);
  const std::vector<VarianceAtTau> estimates =
      one_sweep ? std::move(sweep.variances) : estimate(deviation, phase, averaging_factors, tau0);
  std::optional<int> previous_alpha;
  std::optional<int> reliable_alpha;  // at the last factor with monotone_below_averages or more averages
  std::size_t done = 0;
  for (std::size_t j = 0; j < averaging_factors.size(); ++j) {
    const long m = averaging_factors[j];
    if (m > max_m) continue;
    const VarianceAtTau& estimate_m = estimates[j];
    AllanPoint point;
    point.m = m;
    point.tau = static_cast<double>(m) * tau0;
    point.n = estimate_m.n;
    point.dev = std::sqrt(estimate_m.variance);
    if (options.bounds) {
      point.alpha = identify_noise(phase, type, deviation, m, point.n, previous_alpha, options.noise_id, reliable_alpha,
                                   one_sweep ? &sweep.lag1[j] : nullptr)
                        .alpha;
      point.edf = equivalent_dof(deviation, point.alpha, m, phase.size());
      const Interval bounds = chi_squared_bounds(point.dev, point.edf, options.confidence);
      point.lo = bounds.lo;
      point.hi = bounds.hi;
    }
    curve.points.push_back(point);
    if (options.bounds) {
      previous_alpha = point.alpha;
      if (non_overlapping_averages(phase.size(), m) >= monotone_below_averages)
        reliable_alpha = point.alpha;
    }
    report_progress(progress, static_cast<double>(++done) / static_cast<double>(averaging_factors.size()),
                    to_string(deviation));
  }
  return curve;
}

AllanCurve compute(std::span<const double> data, double rate_hz, DataType type, Deviation deviation,
                   std::span<const long> averaging_factors, const DeviationOptions& options) {
  check_rate(rate_hz);
  if (type == DataType::angle)
    return compute_from_phase(data, rate_hz, type, deviation, averaging_factors, options);
  if (data.size() < 2)
    throw InputError("too few samples for " + to_string(deviation) + ": " + std::to_string(data.size()) +
                     " rate samples, at least 2 are needed");
  PhaseArray phase;
  rate_to_phase(data, rate_hz, phase);
  return compute_from_phase(phase, rate_hz, type, deviation, averaging_factors, options);
}

std::string to_string(Deviation deviation) {
  for (const auto& name : deviation_names)
    if (name.deviation == deviation) return name.text;
  return "unknown";
}

Deviation parse_deviation(const std::string& name) {
  for (const auto& entry : deviation_names)
    if (name == entry.text) return entry.deviation;
  throw UsageError("unknown deviation '" + name + "'; expected one of adev, oadev, mdev, hdev, ohdev, tdev, totdev");
}

std::string to_string(DataType type) { return type == DataType::rate ? "rate" : "angle"; }

DataType parse_data_type(const std::string& name) {
  if (name == "rate") return DataType::rate;
  if (name == "angle") return DataType::angle;
  throw UsageError("unknown data type '" + name + "'; expected rate or angle");
}

std::string to_string(NoiseIdRule rule) { return rule == NoiseIdRule::stable32 ? "stable32" : "monotone"; }

NoiseIdRule parse_noise_id_rule(const std::string& name) {
  if (name == "stable32") return NoiseIdRule::stable32;
  if (name == "monotone") return NoiseIdRule::monotone;
  throw UsageError("unknown noise identification rule '" + name + "'; expected stable32 or monotone");
}

}  // namespace imutk::allan
