#include "imutk/sim/sensors.hpp"

#include <cmath>

#include "imutk/core/angle.hpp"
#include "imutk/core/error.hpp"
#include "imutk/kalman/units.hpp"

namespace imutk::sim {
namespace {

// Allan variance of a Gauss-Markov process of unit variance at tau = x T (IEEE Std 952 Annex C):
//   (2 / x) [1 - (3 - 4 e^-x + e^-2x) / (2 x)].
double gauss_markov_avar(double x) {
  return 2.0 / x * (1.0 - (3.0 - 4.0 * std::exp(-x) + std::exp(-2.0 * x)) / (2.0 * x));
}

double gauss_markov_avar_peak() {
  // Golden-section search on the single maximum (near x = 1.89).
  double a = 0.5, b = 5.0;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int k = 0; k < 100; ++k) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (gauss_markov_avar(c) > gauss_markov_avar(d)) b = d; else a = c;
  }
  return gauss_markov_avar(0.5 * (a + b));
}

}  // namespace

double gauss_markov_sigma_for_bias_instability(double bias_instability) {
  static const double peak = gauss_markov_avar_peak();
  const double floor_variance = noise::bias_instability_avar_per_b2 * bias_instability * bias_instability;
  return std::sqrt(floor_variance / peak);
}

GyroNoise gyro_noise_from_fit(const noise::NoiseModel& fit, GyroNoise base) {
  const double scale = kalman::gyro_to_dps(fit.units);
  const auto n = fit.get(noise::Term::N), b = fit.get(noise::Term::B), k = fit.get(noise::Term::K);
  if (!n) throw InputError("noise fit of channel '" + fit.channel + "' has no N (white rate noise) term");
  base.white_density = n->value * scale;
  base.bias_instability = b ? b->value * scale : 0.0;
  base.rate_random_walk = k ? k->value * scale : 0.0;
  if (!(base.white_density > 0.0) || base.bias_instability < 0.0 || base.rate_random_walk < 0.0) {
    throw InputError("noise fit of channel '" + fit.channel + "' has non-physical N, B or K");
  }
  return base;
}

ImuSimulator::ImuSimulator(const SensorNoise& noise, std::uint64_t seed) : noise_(noise), rng_(seed) {
  if (!(noise.rate_hz > 0.0)) throw UsageError("sensor rate must be positive");
  dt_ = 1.0 / noise.rate_hz;
  const GyroNoise& g = noise.gyro;
  white_std_ = g.white_density * std::sqrt(noise.rate_hz);  // N / sqrt(dt): white rate noise per sample
  walk_std_ = g.rate_random_walk * std::sqrt(dt_);
  double tc = g.bias_correlation_time;
  if (tc <= 0.0 && g.bias_instability > 0.0) {
    // The Allan peak of the process (at 1.89 T) where white noise N^2/tau meets the B floor (as kalman::tune).
    const double floor = noise::bias_instability_avar_per_b2 * g.bias_instability * g.bias_instability;
    tc = g.white_density * g.white_density / floor / 1.8926;
  }
  const double sigma = gauss_markov_sigma_for_bias_instability(g.bias_instability);
  gm_decay_ = tc > 0.0 ? std::exp(-dt_ / tc) : 0.0;
  gm_drive_std_ = sigma * std::sqrt(1.0 - gm_decay_ * gm_decay_);
  gauss_markov_ = sigma * normal_(rng_);  // start in the stationary distribution
  turn_on_ = g.turn_on_bias;
}

ImuSample ImuSimulator::sample(double angle, double rate, double wheel_acceleration) {
  ImuSample s;
  const double truth = rate * deg_per_rad;
  double gyro = truth + turn_on_ + gauss_markov_ + walk_ + white_std_ * normal_(rng_);
  if (noise_.gyro.lsb > 0.0) gyro = std::round(gyro / noise_.gyro.lsb) * noise_.gyro.lsb;
  s.gyro_rate_dps = gyro;
  s.accel_angle_deg = angle * deg_per_rad + noise_.accel.angle_std * normal_(rng_) +
                      noise_.accel.wheel_acceleration_coupling * wheel_acceleration;
  walk_ += walk_std_ * normal_(rng_);
  gauss_markov_ = gm_decay_ * gauss_markov_ + gm_drive_std_ * normal_(rng_);
  return s;
}

}  // namespace imutk::sim
