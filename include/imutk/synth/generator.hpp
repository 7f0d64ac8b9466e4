#pragma once
// Synthetic IMU logs with known noise terms, for tests, demos and benchmarks. Deterministic for a seed.
// Term definitions match noise/model.hpp, so a fit of the generated data should recover them:
//   white [u*sqrt(s)] -> N, flicker [u] -> B, random_walk [u/sqrt(s)] -> K, quantization [u*s] -> Q,
//   ramp [u/s] -> R, plus a constant bias [u], an optional Gauss-Markov term, and output rounding to an LSB.
// Each sample y_i (rate units u, at t_i = i / rate) is the sum of
//   bias + ramp * t_i                                     (R: AVAR R^2 tau^2 / 2)
//   white * sqrt(rate) * w_i                              (N: AVAR N^2 / tau)
//   quantization * (a_{i+1} - a_i) * rate                 (Q: white angle noise a ~ N(0, Q^2), AVAR 3 Q^2 / tau^2)
//   b_i, b_{i+1} = b_i + random_walk * sqrt(dt) * w       (K: AVAR K^2 tau / 3; b_0 = 0)
//   a first-order Gauss-Markov process of std sigma and correlation time tau_c, started stationary
//   flicker noise with ADEV floor sqrt(2 ln 2 / pi) * B = 0.664 B (see flicker.hpp)
//   sine * sin(2 pi sine_hz t_i + phi), phi uniform from its own stream (a periodic disturbance, IEEE 952 Annex C:
//   AVAR sine^2 (sin^2(pi f tau) / (pi f tau))^2)
// and is then rounded to a multiple of lsb when lsb > 0. Every term of every channel draws from its own random
// stream derived from (seed, channel index, term), so adding a channel or a term leaves the others unchanged.
// The flicker band follows the log length, so a longer log is not an extension of a shorter one.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "imutk/core/progress.hpp"
#include "imutk/io/log.hpp"

namespace imutk::synth {

struct ChannelSpec {
  std::string name = "gx";
  std::string units = "deg/s";
  double bias = 0.0;
  double white = 0.0;          // N: white rate noise density
  double flicker = 0.0;        // B: bias instability (1/f rate noise)
  double random_walk = 0.0;    // K: rate random walk
  double quantization = 0.0;   // Q: white angle noise (IEEE 952 quantization term)
  double ramp = 0.0;           // R: rate ramp
  double gauss_markov_sigma = 0.0;  // first-order Markov bias: steady-state std [u]
  double gauss_markov_tau = 0.0;    // and its correlation time [s]
  double gauss_markov2_sigma = 0.0;  // a second, independent Markov bias process
  double gauss_markov2_tau = 0.0;
  // When > 0, the white noise passes a first-order low-pass of this -3 dB bandwidth [Hz] before sampling (as a
  // sensor's own filter does): an AR(1) sequence with phi = exp(-2 pi f_c / rate) whose long-tau density stays
  // `white` (noise::filtered_white_variance gives its exact Allan variance).
  double white_bandwidth_hz = 0.0;
  double sine = 0.0;           // amplitude [u] of a sinusoid
  double sine_hz = 0.0;        // and its frequency [Hz]
  double lsb = 0.0;            // when > 0, each output sample is rounded to a multiple of lsb
};

struct LogSpec {
  double rate_hz = 200.0;
  double duration_s = 3600.0;
  std::uint64_t seed = 1;
  bool with_time = true;  // add a time column (seconds from 0)
  // When >= 0, every value (time included) is rounded to this many decimal places, as a logger printing "%.6f"
  // would: it keeps text logs at a realistic size (shortest round-trip digits of k * lsb run to 17 digits).
  int decimals = -1;
  std::vector<ChannelSpec> channels;
};

// Throws UsageError for a non-positive rate or duration, negative terms, no channels, or decimals above 15.
// Channels are generated in parallel on all cores; progress is reported as channels and terms complete.
io::ImuLog generate(const LogSpec& spec, const ProgressCallback& progress = {});

// The UsageError checks of generate(), without generating (fewer than 2 samples is also an error).
void validate(const LogSpec& spec);

// round(duration_s * rate_hz).
[[nodiscard]] std::size_t sample_count(const LogSpec& spec);

// One channel's samples, identical to channel `channel_index` of generate() for the same seed.
[[nodiscard]] std::vector<double> generate_channel(const ChannelSpec& channel, double rate_hz, std::size_t samples,
                                                   std::uint64_t seed, std::size_t channel_index);

}  // namespace imutk::synth
