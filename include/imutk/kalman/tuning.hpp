#pragma once
// From measured noise to the library's three constants, with every step and its units recorded.
//   Q_angle   = N^2                       [deg^2/s]      gyro white rate noise (angle random walk) N [deg/sqrt(s)]
//   Q_bias    = K^2                       [(deg/s)^2/s]  gyro rate random walk K [deg/s/sqrt(s)]; or, with no
//               usable K, the driving noise 2 sigma^2 / T of a first-order Gauss-Markov bias (fitted, or the
//               equivalent of the bias instability B, see q_bias_basis)
//   R_measure = var(accelerometer angle)  [deg^2]        per sample at the loop rate: measured directly (a
//               stationary angle std), or propagated from the accelerometers' white noise N_a [g sqrt(s)] over the
//               sensor's noise bandwidth (variance 2 N_a^2 B_eq per axis) through atan2 (see tilt.hpp)
// The library adds Q dt per step to P, so these continuous-time densities are what it expects.
#include <optional>
#include <string>
#include <vector>

#include "imutk/kalman/angle_filter.hpp"
#include "imutk/kalman/steady_state.hpp"
#include "imutk/kalman/units.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::kalman {

struct DerivationStep {
  std::string quantity;    // "N", "Q_angle", "R_measure", ...
  std::string expression;  // how it was obtained, e.g. "N_fit * 1 (deg/s per deg/s)"
  double value = 0.0;
  double sigma = 0.0;      // 1-sigma uncertainty; 0 when unknown
  std::string units;
};

// What the accelerometer angle's variance comes from: a measured stationary angle std, or two accelerometer fits.
struct AngleMeasurement {
  std::optional<double> angle_std_deg;
  double angle_std_sigma_deg = 0.0;   // 1-sigma uncertainty of that std, 0 when unknown
  std::string angle_std_source;       // e.g. "--angle-std", "placement A pooled_std"
  std::optional<noise::NoiseModel> accel_first, accel_second;  // tilt = atan2(first, second)
};

struct TuningOptions {
  double rate_hz = 50.0;                   // filter loop rate; dt = 1 / rate
  SensorScales scales;
  double accel_noise_bandwidth_hz = 260.0;  // one-sided noise bandwidth of the accelerometer samples (MPU DLPF)
  double tilt_deg = 45.0;                  // operating tilt for the atan2 propagation (the cube on its edge)
  std::string tilt_source = "default: the cube on its edge";  // where tilt_deg came from, said in the derivation
  // Correlation time of the Gauss-Markov equivalent of B; default: the Allan peak of that process (1.89 T) put
  // where the gyro's white noise meets its bias-instability floor, T = N^2 / (0.4413 B^2) / 1.8926.
  std::optional<double> bias_correlation_time_s;
  // Use a given Q_bias instead of deriving it (the gyro fit then needs only N).
  std::optional<double> q_bias_override;
};

struct DefaultsComparison {
  FilterConstants<double> constants;  // the library's defaults
  SteadyState steady_state;           // what the default filter believes about itself
  double angle_error_std = 0.0;       // its true angle error std on a sensor with the tuned noise [deg]
  double tuned_angle_error_std = 0.0; // the tuned filter's (its steady-state angle std) [deg]
  double error_ratio = 0.0;           // default / tuned
};

struct KalmanTuning {
  FilterConstants<double> constants;
  double dt = 0.0;
  double q_angle_sigma = 0.0, q_bias_sigma = 0.0, r_measure_sigma = 0.0;  // propagated 1-sigma
  std::string q_bias_basis;     // "rate random walk K", "fitted Gauss-Markov", "Gauss-Markov equivalent of B", ...
  std::string r_measure_basis;  // "measured angle std" or "accelerometer white noise through atan2"
  std::string gyro_channel;
  std::vector<DerivationStep> derivation;
  SteadyState steady_state;
  DefaultsComparison defaults_comparison;
};

// The accelerometer's one-sided noise bandwidth [Hz] from the data: pi/2 times the fitted low-pass bandwidth (the
// equivalent noise bandwidth of a first-order filter) when the fit has LP, capped at the log's Nyquist rate/2;
// else rate/2. nullopt without a log rate.
[[nodiscard]] std::optional<double> accel_noise_bandwidth_from_data(const noise::NoiseModel& accel,
                                                                    std::optional<double> log_rate_hz);

// Throws InputError for a fit without N, non-positive or non-finite noise values or angle std, unknown units;
// UsageError for a non-positive rate or bandwidth, or a measurement that gives neither an angle std nor two axes.
KalmanTuning tune(const noise::NoiseModel& gyro, const AngleMeasurement& measurement,
                  const TuningOptions& options = {});

// The defaults comparison for given constants (used by tune, and by replays with hand-set constants).
DefaultsComparison compare_with_defaults(const FilterConstants<double>& tuned, double dt);

}  // namespace imutk::kalman
