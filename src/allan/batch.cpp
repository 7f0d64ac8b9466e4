#include "imutk/allan/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <utility>
#include <vector>

#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/allan/segmented.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/core/parallel.hpp"

namespace imutk::allan {
namespace {

struct Job {
  std::size_t channel = 0;
  Deviation deviation = Deviation::oadev;
  std::vector<long> factors;
};

// The phase length of the longest segment, which bounds the averaging factors.
std::size_t phase_length(const ChannelInput& channel) {
  const std::size_t longest = longest_segment(channel.samples.size(), channel.breaks);
  return channel.type == DataType::rate ? longest + 1 : longest;
}

// The index of the first sample beyond +-max_abs_value (or NaN), else samples.size(). Blocks are scanned by a
// vectorised all-in-range test; only a block that fails is searched sample by sample.
std::size_t first_beyond(std::span<const double> samples) {
  constexpr std::size_t block = 4096;
  for (std::size_t begin = 0; begin < samples.size(); begin += block) {
    const std::size_t end = std::min(begin + block, samples.size());
    int outside = 0;
#pragma omp simd reduction(| : outside)
    for (std::size_t i = begin; i < end; ++i) outside |= std::abs(samples[i]) <= max_abs_value ? 0 : 1;
    if (outside == 0) continue;
    for (std::size_t i = begin; i < end; ++i)
      if (!(std::abs(samples[i]) <= max_abs_value)) return i;
  }
  return samples.size();
}

// One job per (channel, deviation), channel-major, with its averaging factors; everything that can be refused is
// refused here, before any work.
// Squares of differences of larger values overflow: every deviation would be inf, printed as null. The channels are
// scanned on the workers (one read of every sample, the first of the batch), the first channel at fault reported.
void check_magnitudes(const std::vector<ChannelInput>& channels, std::size_t threads) {
  std::vector<std::size_t> first_bad(channels.size());
  parallel_for(
      channels.size(), [&](std::size_t c, std::size_t) { first_bad[c] = first_beyond(channels[c].samples); },
      worker_count(channels.size(), threads));
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (first_bad[c] < channels[c].samples.size())
      throw InputError("channel " + channels[c].name + ": sample " + std::to_string(first_bad[c] + 1) + " (" +
                       format_number(channels[c].samples[first_bad[c]]) +
                       ") is beyond the +-1e100 the deviations can square; rescale it (--scale)");
}

std::vector<Job> plan_jobs(const std::vector<ChannelInput>& channels, const BatchOptions& options) {
  if (options.deviations.empty()) throw UsageError("no deviation requested");
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const ChannelInput& channel = channels[c];
    if (!(channel.rate_hz > 0.0) || !std::isfinite(channel.rate_hz))
      throw UsageError("channel " + channel.name + ": sample rate must be positive and finite");
    for (const Deviation deviation : options.deviations) {
      const long max_m = max_averaging_factor(deviation, phase_length(channel));
      if (max_m < 1)
        throw InputError("channel " + channel.name + ": too few samples for " + to_string(deviation) + " (" +
                         std::to_string(channel.samples.size()) + ")");
      jobs.push_back({c, deviation, options.taus.factors(channel.rate_hz, max_m, channel.samples.size())});
    }
  }
  return jobs;
}

// The jobs on the workers. phases_given: the rate channels without gaps hold their phase already (the consuming
// compute_all integrated them in place); else each worker integrates into its own array.
// Kept whole: the job body is one closure over the shared progress state.
std::vector<AllanCurve> run_jobs(const std::vector<ChannelInput>& channels, const std::vector<Job>& jobs,
                                 bool phases_given, const BatchOptions& options, const ProgressCallback& progress) {
  std::size_t total_points = 0;
  for (const Job& job : jobs) total_points += job.factors.size();
  std::vector<AllanCurve> results(jobs.size());
  std::atomic<std::size_t> points_done{0};
  std::mutex progress_mutex;
  // Each worker keeps its phase array across jobs (jobs of one channel are adjacent), so the extra memory is
  // workers x (samples + 1) doubles.
  const std::size_t workers = worker_count(jobs.size(), options.threads);
  std::vector<PhaseArray> phases(workers);
  std::vector<std::size_t> phase_channel(workers, channels.size());
  parallel_for(jobs.size(), [&](std::size_t index, std::size_t worker) {
    const Job& job = jobs[index];
    const ChannelInput& channel = channels[job.channel];
    std::span<const double> x = channel.samples;
    std::vector<std::span<const double>> segments;
    if (!channel.breaks.empty()) {
      segments = segment_phases(channel.samples, channel.breaks, channel.rate_hz, channel.type, phases[worker]);
      phase_channel[worker] = channels.size();  // the array no longer holds a whole channel's phase
    } else if (channel.type == DataType::rate && !phases_given) {
      if (phase_channel[worker] != job.channel) {
        rate_to_phase(channel.samples, channel.rate_hz, phases[worker]);
        phase_channel[worker] = job.channel;
      }
      x = phases[worker];
    }
    const std::string stage = to_string(job.deviation) + " " + channel.name;
    std::size_t reported = 0;
    ProgressCallback on_point;
    if (progress) {
      on_point = [&](double fraction, std::string_view) {
        const auto now = static_cast<std::size_t>(fraction * static_cast<double>(job.factors.size()) + 0.5);
        const std::size_t done = points_done.fetch_add(now - reported) + (now - reported);
        reported = now;
        const std::lock_guard lock(progress_mutex);
        progress(total_points ? static_cast<double>(done) / static_cast<double>(total_points) : 1.0, stage);
      };
    }
    AllanCurve curve =
        segments.empty()
            ? compute_from_phase(x, channel.rate_hz, channel.type, job.deviation, job.factors, options.deviation,
                                 on_point)
            : compute_segmented(segments, channel.rate_hz, channel.type, job.deviation, job.factors,
                                options.deviation, on_point);
    curve.channel = channel.name;
    curve.units = channel.units.text();
    results[index] = std::move(curve);
  }, workers);
  return results;
}

}  // namespace

std::vector<AllanCurve> compute_all(const std::vector<ChannelInput>& channels, const BatchOptions& options,
                                    const ProgressCallback& progress) {
  const std::vector<Job> jobs = plan_jobs(channels, options);
  check_magnitudes(channels, options.threads);
  return run_jobs(channels, jobs, false, options, progress);
}

std::vector<AllanCurve> compute_all(std::vector<ChannelInput> channels, std::vector<std::vector<double>>&& samples,
                                    const BatchOptions& options, const ProgressCallback& progress,
                                    const BeforeConsuming& before_consuming) {
  if (samples.size() != channels.size())
    throw UsageError("compute_all: " + std::to_string(samples.size()) + " sample buffers for " +
                     std::to_string(channels.size()) + " channels");
  for (std::size_t c = 0; c < channels.size(); ++c) channels[c].samples = samples[c];
  const std::vector<Job> jobs = plan_jobs(channels, options);
  check_magnitudes(channels, options.threads);
  if (before_consuming) before_consuming(channels);
  const auto in_place = [&](std::size_t c) { return channels[c].type == DataType::rate && channels[c].breaks.empty(); };
  // One channel per worker at a time: the integrations are serial chains, the channels independent.
  parallel_for(
      channels.size(),
      [&](std::size_t c, std::size_t) {
        if (in_place(c)) rate_to_phase_in_place(samples[c], channels[c].rate_hz);
      },
      worker_count(channels.size(), options.threads));
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (in_place(c)) channels[c].samples = samples[c];
  return run_jobs(channels, jobs, true, options, progress);
}

}  // namespace imutk::allan
