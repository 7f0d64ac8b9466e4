#include "imutk/synth/generator.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <set>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/synth/flicker.hpp"
#include "imutk/synth/normal.hpp"
#include "random_stream.hpp"

namespace imutk::synth {
namespace {

// Stream identifiers of the terms within a channel.
enum Term : std::uint64_t {
  white_term = 1,
  quantization_term,
  random_walk_term,
  gauss_markov_term,
  flicker_term,
  gauss_markov2_term,
  sine_term
};

void require_term(const ChannelSpec& channel, const char* term, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw UsageError("channel '" + channel.name + "': " + term + " must be a finite value >= 0, got " +
                     format_shortest(value));
}

void add_white(std::vector<double>& y, double white, double rate_hz, std::mt19937_64 random) {
  const double sigma = white * std::sqrt(rate_hz);
  const ZigguratNormal normal;
  for (double& value : y) value += sigma * normal(random);
}

// White noise of density `white` through a first-order low-pass of bandwidth f_c, sampled: AR(1) with
// phi = exp(-2 pi f_c / rate) and stationary variance white^2 rate (1 - phi) / (1 + phi), started stationary.
void add_filtered_white(std::vector<double>& y, double white, double bandwidth_hz, double rate_hz,
                        std::mt19937_64 random) {
  const double phi = std::exp(-2.0 * std::numbers::pi * bandwidth_hz / rate_hz);
  const double sigma = white * std::sqrt(rate_hz * (1.0 - phi) / (1.0 + phi));
  const double innovation = sigma * std::sqrt(1.0 - phi * phi);
  const ZigguratNormal normal;
  double state = sigma * normal(random);
  for (double& value : y) {
    value += state;
    state = phi * state + innovation * normal(random);
  }
}

void add_sine(std::vector<double>& y, double amplitude, double frequency_hz, double rate_hz, std::mt19937_64 random) {
  const double phase = std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(random);
  const double step = 2.0 * std::numbers::pi * frequency_hz / rate_hz;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += amplitude * std::sin(step * static_cast<double>(i) + phase);
}

void add_quantization(std::vector<double>& y, double quantization, double rate_hz, std::mt19937_64 random) {
  const ZigguratNormal normal;
  double angle = quantization * normal(random);
  for (double& value : y) {
    const double next = quantization * normal(random);
    value += (next - angle) * rate_hz;
    angle = next;
  }
}

void add_random_walk(std::vector<double>& y, double random_walk, double rate_hz, std::mt19937_64 random) {
  const double step = random_walk / std::sqrt(rate_hz);
  const ZigguratNormal normal;
  double walk = 0.0;
  for (double& value : y) {
    value += walk;
    walk += step * normal(random);
  }
}

void add_gauss_markov(std::vector<double>& y, double sigma, double correlation_time, double rate_hz,
                      std::mt19937_64 random) {
  const double step = 1.0 / (rate_hz * correlation_time);
  const double phi = std::exp(-step);
  const ZigguratNormal normal;
  const double innovation = sigma * std::sqrt(-std::expm1(-2.0 * step));
  double state = sigma * normal(random);
  for (double& value : y) {
    value += state;
    state = phi * state + innovation * normal(random);
  }
}

void round_to_decimals(std::vector<double>& values, int decimals) {
  if (decimals < 0) return;
  const double scale = std::pow(10.0, decimals);
  for (double& value : values) value = std::nearbyint(value * scale) / scale;
}

}  // namespace

std::size_t sample_count(const LogSpec& spec) {
  return static_cast<std::size_t>(std::llround(spec.duration_s * spec.rate_hz));
}

void validate(const LogSpec& spec) {
  if (!std::isfinite(spec.rate_hz) || spec.rate_hz <= 0.0)
    throw UsageError("the sample rate must be > 0 Hz, got " + format_shortest(spec.rate_hz));
  if (!std::isfinite(spec.duration_s) || spec.duration_s <= 0.0)
    throw UsageError("the duration must be > 0 s, got " + format_shortest(spec.duration_s));
  if (spec.duration_s * spec.rate_hz > 1e10)
    throw UsageError("rate x duration is more than 1e10 samples per channel");
  if (sample_count(spec) < 2) throw UsageError("rate x duration gives fewer than 2 samples");
  if (spec.channels.empty()) throw UsageError("no channels to generate");
  if (spec.decimals > 15) throw UsageError("decimals must be at most 15, got " + std::to_string(spec.decimals));
  std::set<std::string> names;
  for (const auto& channel : spec.channels) {
    if (channel.name.empty()) throw UsageError("a channel has an empty name");
    if (!names.insert(channel.name).second) throw UsageError("channel '" + channel.name + "' is given twice");
    if (!std::isfinite(channel.bias)) throw UsageError("channel '" + channel.name + "': bias must be finite");
    if (!std::isfinite(channel.ramp)) throw UsageError("channel '" + channel.name + "': ramp must be finite");
    require_term(channel, "white", channel.white);
    require_term(channel, "flicker", channel.flicker);
    require_term(channel, "random_walk", channel.random_walk);
    require_term(channel, "quantization", channel.quantization);
    require_term(channel, "gauss_markov_sigma", channel.gauss_markov_sigma);
    require_term(channel, "gauss_markov_tau", channel.gauss_markov_tau);
    require_term(channel, "lsb", channel.lsb);
    require_term(channel, "gauss_markov2_sigma", channel.gauss_markov2_sigma);
    require_term(channel, "gauss_markov2_tau", channel.gauss_markov2_tau);
    require_term(channel, "white_bandwidth_hz", channel.white_bandwidth_hz);
    require_term(channel, "sine", channel.sine);
    require_term(channel, "sine_hz", channel.sine_hz);
    if (channel.sine > 0.0 && !(channel.sine_hz > 0.0 && channel.sine_hz < spec.rate_hz / 2.0))
      throw UsageError("channel '" + channel.name + "': a sinusoid needs 0 < sine_hz < half the sample rate");
    if ((channel.gauss_markov_sigma > 0.0 && channel.gauss_markov_tau <= 0.0) ||
        (channel.gauss_markov2_sigma > 0.0 && channel.gauss_markov2_tau <= 0.0))
      throw UsageError("channel '" + channel.name + "': a Gauss-Markov term needs a correlation time > 0");
  }
}

std::vector<double> generate_channel(const ChannelSpec& channel, double rate_hz, std::size_t samples,
                                     std::uint64_t seed, std::size_t channel_index) {
  std::vector<double> y(samples, channel.bias);
  const auto stream = [&](Term term) { return detail::random_stream(seed, channel_index, term); };
  if (channel.ramp != 0.0)
    for (std::size_t i = 0; i < samples; ++i) y[i] += channel.ramp * (static_cast<double>(i) / rate_hz);
  if (channel.white > 0.0 && channel.white_bandwidth_hz > 0.0)
    add_filtered_white(y, channel.white, channel.white_bandwidth_hz, rate_hz, stream(white_term));
  else if (channel.white > 0.0)
    add_white(y, channel.white, rate_hz, stream(white_term));
  if (channel.quantization > 0.0) add_quantization(y, channel.quantization, rate_hz, stream(quantization_term));
  if (channel.random_walk > 0.0) add_random_walk(y, channel.random_walk, rate_hz, stream(random_walk_term));
  if (channel.gauss_markov_sigma > 0.0)
    add_gauss_markov(y, channel.gauss_markov_sigma, channel.gauss_markov_tau, rate_hz, stream(gauss_markov_term));
  if (channel.gauss_markov2_sigma > 0.0)
    add_gauss_markov(y, channel.gauss_markov2_sigma, channel.gauss_markov2_tau, rate_hz, stream(gauss_markov2_term));
  if (channel.flicker > 0.0)
    add_flicker(y, rate_hz, channel.flicker, stream(flicker_term)(), default_flicker_band(rate_hz, samples));
  if (channel.sine > 0.0) add_sine(y, channel.sine, channel.sine_hz, rate_hz, stream(sine_term));
  if (channel.lsb > 0.0)
    for (double& value : y) value = std::nearbyint(value / channel.lsb) * channel.lsb;
  return y;
}

io::ImuLog generate(const LogSpec& spec, const ProgressCallback& progress) {
  validate(spec);
  const std::size_t samples = sample_count(spec);
  io::ImuLog log;
  log.source = "imu-synth";
  log.rate_hz = spec.rate_hz;
  log.channels.resize(spec.channels.size());
  if (spec.with_time) {
    log.time_s.resize(samples);
    for (std::size_t i = 0; i < samples; ++i) log.time_s[i] = static_cast<double>(i) / spec.rate_hz;
    round_to_decimals(log.time_s, spec.decimals);
    log.timing.has_time = true;
    log.timing.median_step_s = log.timing.min_step_s = log.timing.max_step_s = 1.0 / spec.rate_hz;
  }
  log.timing.segment_samples = samples;

  const std::size_t count = spec.channels.size();
  std::atomic<std::size_t> done{0};
  parallel_for(count, [&](std::size_t index, std::size_t) {
    const auto& channel = spec.channels[index];
    log.channels[index] =
        io::Channel{channel.name, channel.units, generate_channel(channel, spec.rate_hz, samples, spec.seed, index)};
    round_to_decimals(log.channels[index].samples, spec.decimals);
    report_progress(progress, static_cast<double>(++done) / static_cast<double>(count), "generating");
  });
  return log;
}

}  // namespace imutk::synth
