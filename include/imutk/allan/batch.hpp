#pragma once
// Several deviations for many channels of one log, on a small pool of threads over (channel, deviation) jobs.
// Memory, const form: one phase array per worker (rate channels are integrated into it, each segment between gaps
// on its own; angle channels are used in place), threads x (samples + segments) doubles whatever the number of
// channels. Consuming form (issue 25): the caller hands over the samples once nothing else needs them and each rate
// channel without gaps is integrated in its own memory, so the batch adds nothing but the one more value per channel
// (none where the reader's buffer has room for it). The integration is the same compensated serial sum either way,
// so the phase and the deviations are the same to the bit; a command orders its work so that whatever reads the
// samples (channel means, spectrum, wavelet variance) runs first, or in the consuming form's BeforeConsuming, after
// the batch's checks (allan-variance --fit's spectra).
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/progress.hpp"
#include "imutk/core/unit.hpp"

namespace imutk::allan {

struct ChannelInput {
  std::string name;
  Unit units;                       // the channel's; its text becomes AllanCurve::units
  std::span<const double> samples;  // not owned; must outlive the call
  double rate_hz = 0.0;
  DataType type = DataType::rate;
  // Sample indices k where a gap lies between samples k-1 and k (io::ImuLog::breaks), ascending; not owned. The
  // continuous segments between them are analysed as one record without differences across the gaps
  // (allan/segmented.hpp). Empty: one continuous run.
  std::span<const std::size_t> breaks;
};

// The largest sample magnitude compute_all accepts: squares of differences of larger values overflow.
inline constexpr double max_abs_value = 1e100;

struct BatchOptions {
  std::vector<Deviation> deviations{Deviation::oadev};
  TauGrid taus = TauGrid::parse("octave");  // resolved per channel and deviation
  DeviationOptions deviation;               // confidence level, bounds on/off
  std::size_t threads = 0;                  // workers for core/parallel_for (0: all cores)
};

// One curve per (channel, deviation), channel-major: result[c * deviations.size() + d], with channel and units set.
// Everything that can be checked (rates, sample counts, explicit taus against each deviation's
// largest factor) is checked before any work starts; UsageError / InputError as in compute(). An error inside a
// job is rethrown here after the workers stop. progress gets the fraction of points done and "<deviation> <channel>";
// it is called from worker threads, one call at a time.
[[nodiscard]] std::vector<AllanCurve> compute_all(const std::vector<ChannelInput>& channels,
                                                  const BatchOptions& options = {},
                                                  const ProgressCallback& progress = {});

// Whatever else reads the samples (a fit's spectra), given the channels with their samples once every check of
// compute_all has passed, before any sample is overwritten: its errors come after the checks' errors, as they would
// after a compute_all that keeps the samples.
using BeforeConsuming = std::function<void(const std::vector<ChannelInput>& channels)>;

// The consuming form: samples[c] are channel c's samples (channels[c].samples is ignored), taken over by the call;
// afterwards they hold the rate channels' phases (allan/phase.hpp's rate_to_phase_in_place), the others' samples.
// Logs with gaps are integrated per worker as above. Same results and errors as the const form; UsageError when
// the counts differ. `before_consuming`, when given, runs after the checks and before the integration.
[[nodiscard]] std::vector<AllanCurve> compute_all(std::vector<ChannelInput> channels,
                                                  std::vector<std::vector<double>>&& samples,
                                                  const BatchOptions& options = {},
                                                  const ProgressCallback& progress = {},
                                                  const BeforeConsuming& before_consuming = {});

}  // namespace imutk::allan
