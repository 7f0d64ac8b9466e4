#pragma once
// Generated composite logs for the GMWM's tests and study (issue 20): white noise (optionally through a first-order
// low-pass), random walk, quantization, drift and any number of AR(1) = sampled first-order Gauss-Markov processes,
// each simulated exactly in discrete time so that the truth is the model of noise/gmwm_process.hpp.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "imutk/noise/model.hpp"
#include "imutk/synth/normal.hpp"

namespace imutk::test {

struct CompositeSpec {
  double rate_hz = 100.0;
  double white = 0.0;         // N [u sqrt(s)]
  double bandwidth_hz = 0.0;  // > 0: N through a first-order low-pass of this bandwidth
  double walk = 0.0;          // K [u/sqrt(s)]
  double quantization = 0.0;  // Q [u s]
  double drift = 0.0;         // R [u/s]
  std::vector<std::pair<double, double>> ar1;  // (sigma [u], correlation time [s]), ascending time

  // The same as the model the GMWM reports (GM, GM2, GM3 by ascending time).
  [[nodiscard]] noise::NoiseModel model() const {
    noise::NoiseModel m;
    m.sample_interval = 1.0 / rate_hz;
    if (white > 0.0) m.set(noise::Term::N, {{white, 0.0, ""}});
    if (bandwidth_hz > 0.0) m.set(noise::Term::LP, {{bandwidth_hz, 0.0, ""}});
    if (walk > 0.0) m.set(noise::Term::K, {{walk, 0.0, ""}});
    if (quantization > 0.0) m.set(noise::Term::Q, {{quantization, 0.0, ""}});
    if (drift > 0.0) m.set(noise::Term::R, {{drift, 0.0, ""}});
    const noise::Term names[] = {noise::Term::GM, noise::Term::GM2, noise::Term::GM3};
    for (std::size_t i = 0; i < ar1.size() && i < 3; ++i)
      m.set(names[i], {{ar1[i].first, 0.0, ""}, {ar1[i].second, 0.0, ""}});
    return m;
  }
};

inline std::vector<double> simulate(const CompositeSpec& spec, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  const synth::ZigguratNormal normal;
  const double tau0 = 1.0 / spec.rate_hz;
  std::vector<double> out(n, 0.0);
  const auto ar1_process = [&](double variance, double phi) {
    const double innovation = std::sqrt(variance * (1.0 - phi * phi));
    double x = std::sqrt(variance) * normal(random);  // stationary from the start
    for (std::size_t t = 0; t < n; ++t) {
      out[t] += x;
      x = phi * x + innovation * normal(random);
    }
  };
  if (spec.white > 0.0) {
    if (spec.bandwidth_hz > 0.0) {
      const double phi = std::exp(-2.0 * std::numbers::pi * spec.bandwidth_hz * tau0);
      ar1_process(spec.white * spec.white * (1.0 - phi) / (tau0 * (1.0 + phi)), phi);
    } else {
      const double s = spec.white / std::sqrt(tau0);
      for (double& x : out) x += s * normal(random);
    }
  }
  if (spec.walk > 0.0) {
    const double g = spec.walk * std::sqrt(tau0);
    double w = 0.0;
    for (double& x : out) {
      w += g * normal(random);
      x += w;
    }
  }
  if (spec.quantization > 0.0) {
    const double q = spec.quantization / tau0;
    double previous = normal(random);
    for (double& x : out) {
      const double next = normal(random);
      x += q * (next - previous);
      previous = next;
    }
  }
  for (std::size_t t = 0; t < n && spec.drift > 0.0; ++t) out[t] += spec.drift * tau0 * static_cast<double>(t);
  for (const auto& [sigma, time] : spec.ar1) ar1_process(sigma * sigma, std::exp(-tau0 / time));
  return out;
}

}  // namespace imutk::test
