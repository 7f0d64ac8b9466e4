#include "imutk/allan/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

struct Job {
  std::size_t channel = 0;
  Deviation deviation = Deviation::oadev;
  std::vector<long> factors;
};

std::size_t phase_length(const ChannelInput& channel) {
  return channel.type == DataType::rate ? channel.samples.size() + 1 : channel.samples.size();
}

}  // namespace

std::vector<AllanCurve> compute_all(const std::vector<ChannelInput>& channels, const BatchOptions& options,
                                    const ProgressCallback& progress) {
  if (options.deviations.empty()) throw UsageError("no deviation requested");
  const TauGrid grid = TauGrid::parse(options.taus);
  std::vector<Job> jobs;
  std::size_t total_points = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const ChannelInput& channel = channels[c];
    if (!(channel.rate_hz > 0.0) || !std::isfinite(channel.rate_hz))
      throw UsageError("channel " + channel.name + ": sample rate must be positive and finite");
    // Squares of differences of larger values overflow: every deviation would be inf, printed as null.
    for (std::size_t i = 0; i < channel.samples.size(); ++i)
      if (!(std::abs(channel.samples[i]) <= max_abs_value))
        throw InputError("channel " + channel.name + ": sample " + std::to_string(i + 1) + " (" +
                         (std::ostringstream() << channel.samples[i]).str() +
                         ") is beyond the +-1e100 the deviations can square; rescale it (--scale)");
    for (const Deviation deviation : options.deviations) {
      const long max_m = max_averaging_factor(deviation, phase_length(channel));
      if (max_m < 1)
        throw InputError("channel " + channel.name + ": too few samples for " + to_string(deviation) + " (" +
                         std::to_string(channel.samples.size()) + ")");
      Job job{c, deviation, grid.factors(channel.rate_hz, max_m, channel.samples.size())};
      total_points += job.factors.size();
      jobs.push_back(std::move(job));
    }
  }

  std::vector<AllanCurve> results(jobs.size());
  std::atomic<std::size_t> next_job{0};
  std::atomic<std::size_t> points_done{0};
  std::mutex progress_mutex;
  std::mutex error_mutex;
  std::exception_ptr error;
  std::atomic<bool> failed{false};

  auto worker = [&] {
    PhaseArray phase;  // this worker's phase array, reused across jobs
    std::size_t phase_channel = channels.size();
    for (;;) {
      const std::size_t index = next_job.fetch_add(1);
      if (index >= jobs.size() || failed.load()) return;
      const Job& job = jobs[index];
      const ChannelInput& channel = channels[job.channel];
      try {
        std::span<const double> x = channel.samples;
        if (channel.type == DataType::rate) {
          if (phase_channel != job.channel) {
            rate_to_phase(channel.samples, channel.rate_hz, phase);
            phase_channel = job.channel;
          }
          x = phase;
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
            compute_from_phase(x, channel.rate_hz, channel.type, job.deviation, job.factors, options.deviation, on_point);
        curve.channel = channel.name;
        curve.units = channel.units;
        results[index] = std::move(curve);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
        return;
      }
    }
  };

  unsigned threads = options.threads != 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, jobs.size()));
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  }
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace imutk::allan
