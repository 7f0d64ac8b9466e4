#include "imutk/stats/recording_stats.hpp"

#include "imutk/stats/descriptive.hpp"
#include "imutk/stats/drift.hpp"
#include "imutk/allan/segmented.hpp"

namespace imutk::stats {

std::vector<long> octave_factors(std::size_t samples) {
  std::vector<long> factors;
  for (long m = 1; static_cast<std::size_t>(4 * m) <= samples; m *= 2) factors.push_back(m);
  return factors;
}

RecordingStats compute_recording_stats(const Recording& recording, const RecordingOptions& options) {
  const Descriptive d = describe(recording.values);
  RecordingStats out;
  out.where = recording.where;
  out.source = recording.source;
  out.samples = d.n;
  out.rate_hz = recording.rate_hz;
  out.duration_s = static_cast<double>(d.n) / recording.rate_hz;
  out.mean = d.mean;
  out.std = d.std;
  out.rms_about_mean = d.rms_about_mean;
  out.min = d.min;
  out.max = d.max;
  std::vector<double> time = recording.time_s;
  if (time.empty()) {  // uniform sampling at the recording's rate
    time.resize(d.n);
    for (std::size_t i = 0; i < d.n; ++i) time[i] = static_cast<double>(i) / recording.rate_hz;
  }
  const LinearDrift drift = fit_drift(time, recording.values);
  out.drift_slope = drift.slope;
  out.drift_slope_stderr = drift.slope_stderr;
  // The angle is treated as frequency-type data: OADEV of the samples themselves, how the angle's noise averages.
  allan::DeviationOptions deviation;
  deviation.confidence = options.oadev_confidence;
  // Across gaps in the time no difference is taken (allan/segmented.hpp); without gaps this is allan::compute.
  out.oadev = allan::compute_segmented(recording.values, recording.breaks, recording.rate_hz, allan::DataType::rate,
                                       allan::Deviation::oadev,
                                       octave_factors(allan::longest_segment(d.n, recording.breaks)), deviation);
  return out;
}

}  // namespace imutk::stats
