#include "imutk/kalman/tuning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "imutk/core/angle.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/core/error.hpp"
#include "imutk/kalman/tilt.hpp"

namespace imutk::kalman {
namespace {

// First-order Gauss-Markov bias of variance sigma^2 and correlation time T: its Allan deviation peaks at
// tau = 1.8926 T with value 0.61736 sigma (from sigma_A^2 = (q T^2/tau)[1 - T/(2 tau)(3 - 4e^{-tau/T} + e^{-2 tau/T})],
// q = 2 sigma^2 / T; IEEE Std 952-1997 Annex C). A bias-instability floor sits at sqrt(2 ln 2 / pi) B = 0.66428 B.
constexpr double gm_peak_tau_over_t = 1.8926;
constexpr double gm_peak_adev_over_sigma = 0.61736;
const double flicker_floor_over_b = std::sqrt(noise::bias_instability_avar_per_b2);

void require_positive(double value, const std::string& what) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError(what + " must be finite and positive, got " + format_number(value));
}

noise::Estimate require_term(const std::optional<noise::Estimate>& term, const noise::NoiseModel& model,
                             const char* name, const char* meaning) {
  if (!term)
    throw InputError("noise fit of channel '" + model.channel + "' has no " + name + " (" + meaning + ")");
  require_positive(term->value, std::string("noise fit of channel '") + model.channel + "': " + name);
  if (!std::isfinite(term->sigma) || term->sigma < 0.0)
    throw InputError(std::string("noise fit of channel '") + model.channel + "': " + name + " sigma is invalid");
  return *term;
}

// Q_bias from the gyro fit, by the first usable of: rate random walk K, a fitted Gauss-Markov term, the
// Gauss-Markov equivalent of the bias instability B.
// One function: the three derivations are alternatives tried in order, each short; apart they would hide the order.
void derive_q_bias(const noise::NoiseModel& gyro, double to_dps, double n_dps, const TuningOptions& options,
                   KalmanTuning& out) {
  auto& steps = out.derivation;
  if (options.q_bias_override) {
    require_positive(*options.q_bias_override, "Q_bias");
    out.constants.q_bias = *options.q_bias_override;
    out.q_bias_basis = "given";
    steps.push_back({"Q_bias", "given (--q-bias)", out.constants.q_bias, 0.0, "(deg/s)^2/s"});
    return;
  }
  using noise::Term;
  const std::optional<noise::Estimate> fitted_k = gyro.get(Term::K);
  const bool k_usable = fitted_k && std::isfinite(fitted_k->value) && fitted_k->value > 0.0 &&
                        std::isfinite(fitted_k->sigma) && fitted_k->sigma < fitted_k->value;
  if (k_usable || (fitted_k && !gyro.has(Term::GM) && !gyro.has(Term::B))) {
    const auto& k = require_term(fitted_k, gyro, "K", "rate random walk");
    const double k_dps = k.value * to_dps;
    const double k_sigma = k.sigma * to_dps;
    steps.push_back({"K",
                     "rate random walk from the fit, " + format_number(k.value) + " " + k.units + " x " +
                         format_number(to_dps) + " (deg/s per " + gyro.units + ")",
                     k_dps, k_sigma, "deg/s/sqrt(s)"});
    out.constants.q_bias = k_dps * k_dps;
    out.q_bias_sigma = 2.0 * k_dps * k_sigma;
    out.q_bias_basis = k_usable ? "rate random walk K" : "rate random walk K (not significant: sigma >= value)";
    steps.push_back({"Q_bias", "K^2", out.constants.q_bias, out.q_bias_sigma, "(deg/s)^2/s"});
    return;
  }
  double sigma_dps = 0.0, sigma_sigma = 0.0, correlation_time = 0.0, correlation_sigma = 0.0;
  if (gyro.has(Term::GM) && !options.bias_correlation_time_s) {
    const noise::Estimate gm_sigma = *gyro.get(Term::GM, noise::parameter::amplitude);
    const noise::Estimate gm_time = *gyro.get(Term::GM, noise::parameter::correlation_time);
    require_positive(gm_sigma.value, "noise fit of channel '" + gyro.channel + "': Gauss-Markov sigma");
    require_positive(gm_time.value, "noise fit of channel '" + gyro.channel + "': correlation time");
    sigma_dps = gm_sigma.value * to_dps;
    sigma_sigma = gm_sigma.sigma * to_dps;
    correlation_time = gm_time.value;
    correlation_sigma = gm_time.sigma;
    steps.push_back({"sigma_GM", "fitted Gauss-Markov bias std", sigma_dps, sigma_sigma, "deg/s"});
    steps.push_back({"T_GM", "fitted Gauss-Markov correlation time", correlation_time, correlation_sigma, "s"});
    out.q_bias_basis = "fitted Gauss-Markov bias (no usable K)";
  } else {
    const std::optional<noise::Estimate> fitted_b = gyro.get(Term::B);
    const auto& b = require_term(fitted_b, gyro, "K, Gauss-Markov or B", "a bias term is needed for Q_bias");
    const double b_dps = b.value * to_dps;
    const double b_sigma = b.sigma * to_dps;
    steps.push_back({"B",
                     "bias instability from the fit, x " + format_number(to_dps) + " (deg/s per " + gyro.units + ")",
                     b_dps, b_sigma, "deg/s"});
    sigma_dps = b_dps * flicker_floor_over_b / gm_peak_adev_over_sigma;
    sigma_sigma = b_sigma * flicker_floor_over_b / gm_peak_adev_over_sigma;
    steps.push_back({"sigma_GM", "B sqrt(2 ln2/pi) / 0.61736 (Gauss-Markov whose Allan peak equals the floor)",
                     sigma_dps, sigma_sigma, "deg/s"});
    if (options.bias_correlation_time_s) {
      require_positive(*options.bias_correlation_time_s, "bias correlation time");
      correlation_time = *options.bias_correlation_time_s;
      steps.push_back({"T_GM", "given (--bias-correlation-time)", correlation_time, 0.0, "s"});
    } else {
      const double tau_floor = n_dps * n_dps / (flicker_floor_over_b * flicker_floor_over_b * b_dps * b_dps);
      steps.push_back({"tau_floor", "N^2 / ((2 ln2/pi) B^2): where white noise meets the floor", tau_floor, 0.0, "s"});
      correlation_time = tau_floor / gm_peak_tau_over_t;
      steps.push_back({"T_GM", "tau_floor / 1.8926 (Allan peak of the Gauss-Markov at the floor's start)",
                       correlation_time, 0.0, "s"});
    }
    out.q_bias_basis = "Gauss-Markov equivalent of bias instability B (no usable K)";
  }
  // The library's bias is a random walk; a Gauss-Markov bias looks like one over times shorter than T, driven by
  // white noise of density q = 2 sigma^2 / T.
  out.constants.q_bias = 2.0 * sigma_dps * sigma_dps / correlation_time;
  const double rel = std::hypot(2.0 * sigma_sigma / sigma_dps, correlation_sigma / correlation_time);
  out.q_bias_sigma = out.constants.q_bias * rel;
  steps.push_back({"Q_bias", "2 sigma_GM^2 / T_GM", out.constants.q_bias, out.q_bias_sigma, "(deg/s)^2/s"});
}

void derive_r_measure(const AngleMeasurement& measurement, const TuningOptions& options, KalmanTuning& out) {
  auto& steps = out.derivation;
  if (measurement.angle_std_deg) {
    const double std_deg = *measurement.angle_std_deg;
    require_positive(std_deg, "angle std (" + measurement.angle_std_source + ")");
    steps.push_back({"sigma_angle", "stationary accelerometer-angle std, " + measurement.angle_std_source, std_deg,
                     measurement.angle_std_sigma_deg, "deg"});
    out.constants.r_measure = std_deg * std_deg;
    out.r_measure_sigma = 2.0 * std_deg * measurement.angle_std_sigma_deg;
    out.r_measure_basis = "measured angle std";
    steps.push_back({"R_measure", "sigma_angle^2 (per sample at the loop rate)", out.constants.r_measure,
                     out.r_measure_sigma, "deg^2"});
    return;
  }
  if (!measurement.accel_first || !measurement.accel_second)
    throw UsageError("R_measure needs an angle std or the two accelerometer channels of the tilt formula");
  if (!std::isfinite(options.accel_noise_bandwidth_hz) || options.accel_noise_bandwidth_hz <= 0.0)
    throw UsageError("accelerometer noise bandwidth must be positive");
  const double bandwidth = options.accel_noise_bandwidth_hz;
  double axis_std[2], axis_std_sigma[2];
  const noise::NoiseModel* axes[2] = {&*measurement.accel_first, &*measurement.accel_second};
  for (int i = 0; i < 2; ++i) {
    const auto& axis = *axes[i];
    const double to_g = accel_to_g(axis.units, options.scales);
    const auto& n = require_term(axis.get(noise::Term::N), axis, "N", "velocity random walk");
    const double n_g = n.value * to_g;
    steps.push_back({"N_" + axis.channel,
                     "velocity random walk from the fit, x " + format_number(to_g) + " (g per " + axis.units + ")", n_g,
                     n.sigma * to_g, "g*sqrt(s)"});
    // N^2 is the two-sided white-noise density, so a sample of noise bandwidth B_eq has variance 2 N^2 B_eq.
    axis_std[i] = n_g * std::sqrt(2.0 * bandwidth);
    axis_std_sigma[i] = n.sigma * to_g * std::sqrt(2.0 * bandwidth);
    steps.push_back({"sigma_" + axis.channel, "N sqrt(2 B_eq), B_eq = " + format_number(bandwidth) + " Hz", axis_std[i],
                     axis_std_sigma[i], "g"});
  }
  const double theta = deg_to_rad(options.tilt_deg);
  out.constants.r_measure = tilt_variance_deg2(axis_std[0], axis_std[1], options.tilt_deg);
  const double scale = deg_per_rad * deg_per_rad;
  const double d0 = 2.0 * std::cos(theta) * std::cos(theta) * axis_std[0] * axis_std_sigma[0] * scale;
  const double d1 = 2.0 * std::sin(theta) * std::sin(theta) * axis_std[1] * axis_std_sigma[1] * scale;
  out.r_measure_sigma = std::hypot(d0, d1);
  out.r_measure_basis = "accelerometer white noise through atan2";
  steps.push_back({"R_measure",
                   "(cos^2(theta) sigma_" + axes[0]->channel + "^2 + sin^2(theta) sigma_" + axes[1]->channel +
                       "^2) (180/pi)^2, theta = " + format_number(options.tilt_deg) + " deg" +
                       (bandwidth >= 0.5 * options.rate_hz ? "; samples independent at the loop rate"
                                                           : "; WARNING: bandwidth below the loop's Nyquist, "
                                                             "samples correlated"),
                   out.constants.r_measure, out.r_measure_sigma, "deg^2"});
}

}  // namespace

DefaultsComparison compare_with_defaults(const FilterConstants<double>& tuned, double dt) {
  DefaultsComparison comparison;
  comparison.steady_state = steady_state(comparison.constants, dt);
  comparison.angle_error_std = std::sqrt(error_covariance(comparison.constants, tuned, dt)(0, 0));
  comparison.tuned_angle_error_std = steady_state(tuned, dt).angle_std;
  comparison.error_ratio = comparison.angle_error_std / comparison.tuned_angle_error_std;
  return comparison;
}

KalmanTuning tune(const noise::NoiseModel& gyro, const AngleMeasurement& measurement, const TuningOptions& options) {
  if (!std::isfinite(options.rate_hz) || options.rate_hz <= 0.0) throw UsageError("the loop rate must be positive");
  KalmanTuning out;
  out.dt = 1.0 / options.rate_hz;
  out.gyro_channel = gyro.channel;
  out.derivation.push_back({"dt", "1 / loop rate " + format_number(options.rate_hz) + " Hz", out.dt, 0.0, "s"});

  const double to_dps = gyro_to_dps(gyro.units, options.scales);
  const auto& n = require_term(gyro.get(noise::Term::N), gyro, "N", "angle random walk");
  const double n_dps = n.value * to_dps;
  const double n_sigma = n.sigma * to_dps;
  out.derivation.push_back({"N",
                            "angle random walk from the fit, " + format_number(n.value) + " " + n.units + " x " +
                                format_number(to_dps) + " (deg/s per " + gyro.units + ")",
                            n_dps, n_sigma, "deg/sqrt(s)"});
  out.constants.q_angle = n_dps * n_dps;
  out.q_angle_sigma = 2.0 * n_dps * n_sigma;
  out.derivation.push_back({"Q_angle", "N^2 (the library adds Q_angle dt to P per step)", out.constants.q_angle,
                            out.q_angle_sigma, "deg^2/s"});

  derive_q_bias(gyro, to_dps, n_dps, options, out);
  derive_r_measure(measurement, options, out);

  out.steady_state = steady_state(out.constants, out.dt);
  out.defaults_comparison = compare_with_defaults(out.constants, out.dt);
  return out;
}

std::optional<double> accel_noise_bandwidth_from_data(const noise::NoiseModel& accel, std::optional<double> log_rate_hz) {
  if (!log_rate_hz) return std::nullopt;
  const double nyquist = *log_rate_hz / 2.0;
  if (const auto bandwidth = accel.get(noise::Term::LP)) return std::min(nyquist, std::numbers::pi / 2.0 * bandwidth->value);
  return nyquist;
}

}  // namespace imutk::kalman
