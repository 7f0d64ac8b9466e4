#pragma once
// The IEEE Std 952-1997 (Annex C) / IEEE Std 1293 noise model of one inertial channel:
//   sigma^2(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2
// plus the terms real sensors add (issue 10): up to two first-order Gauss-Markov processes GM, GM2 and the sensor's
// own low-pass LP on its white noise N. All values are in the channel's own units u (for example deg/s) and
// seconds. What each term is, its parameters and units, is its entry in term_entries.hpp (the table terms.hpp
// reads); the model holds the present terms' values by Term.
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "imutk/core/vocabulary.hpp"
#include "imutk/noise/term_entries.hpp"
#include "imutk/noise/terms.hpp"

namespace imutk::noise {

using imutk::Estimate;

// A periodic disturbance (issue 19): a sinusoid of amplitude Omega_0 [u] at a frequency the spectrum found
// (spectrum.hpp); only its amplitude is fitted to the Allan curve. Not a table entry: a channel has as many as its
// spectrum shows, each with its own frequency.
struct Sinusoid {
  Estimate amplitude;
  double frequency = 0.0;        // [Hz]
  double sample_interval = 0.0;  // tau0 of the samples [s]
};

// Terms absent from the model (not supported by the data, or not requested) are absent, never zero.
struct NoiseModel {
  std::string channel;
  std::string units;  // the channel's units u
  // Each present term's parameters, in its entry's order (terms.hpp: GM: sigma, correlation time; LP: bandwidth).
  std::map<Term, std::vector<Estimate>> terms;
  double sample_interval = 0.0;  // tau0 of the samples a filter term (LP) feeds [s]
  std::vector<Sinusoid> sinusoids;  // periodic lines, strongest first

  [[nodiscard]] bool has(Term term) const { return terms.count(term) != 0; }
  // The term's parameter, std::nullopt when the term is absent.
  [[nodiscard]] std::optional<Estimate> get(Term term, std::size_t parameter = 0) const;
  // Sets the term's parameters; throws UsageError when their count is not the entry's.
  void set(Term term, std::vector<Estimate> parameters);
  void erase(Term term) { terms.erase(term); }
};

// Allan variance [u^2] of one term at tau [s] for the given parameter value(s) (GM, GM2: sigma and correlation
// time). A filter (LP) has no variance of its own (see filtered_white_variance); it throws UsageError.
[[nodiscard]] double term_variance(Term term, double value, double tau, double second = 0.0);

// Allan variance [u^2] of white noise of density n [u*sqrt(s)] through a first-order low-pass of time constant
// time_constant [s], sampled every tau0 [s], at tau = m tau0. The samples are then an AR(1) sequence with
// phi = exp(-tau0/T) and variance s^2 = n^2 (1 - phi) / (tau0 (1 + phi)), so that the long-tau density is n. With
// D(m) = Var(sum of m samples) / s^2 = m + 2 sum_{k<m} (m - k) phi^k, AVAR(m) = s^2 [4 D(m) - D(2m)] / (2 m^2)
// (the structure-function identity behind the Gauss-Markov formula, term_entries.hpp), computed without
// cancellation. Defined in detail/gauss_markov_shape.hpp.
template <typename T>
T filtered_white_variance(const T& n, const T& time_constant, double tau, double tau0);

// Allan variance [u^2] of a sinusoid of squared amplitude a2 at frequency f [Hz] sampled every tau0, at
// tau = m tau0. IEEE Std 952-1997 Annex C gives a^2 (sin^2(pi f tau) / (pi f tau))^2 for the continuous average;
// the average of m samples has the gain sin(pi f tau) / (m sin(pi f tau0)) instead of sin(pi f tau) / (pi f tau), so
//   AVAR = a^2 sin^4(pi f tau) / (m sin(pi f tau0))^2,
// which is the Annex's formula as tau0 -> 0 and exact for sampled data (a line near Nyquist).
template <typename T>
T sinusoid_variance(const T& squared_amplitude, double frequency, double tau, double tau0) {
  const double x = std::numbers::pi * frequency * tau;
  const double s = std::sin(x);
  const double gain = tau0 > 0.0 ? (tau / tau0) * std::sin(std::numbers::pi * frequency * tau0) : x;
  return squared_amplitude * (s * s * s * s / (gain * gain));
}

// A filter's time constant T = 1 / (2 pi f_c) [s] from its bandwidth f_c [Hz].
[[nodiscard]] double filter_time_constant(double bandwidth_hz);

// The inputs the model's terms share: tau0 and the time constant of the model's filter, when it has one.
[[nodiscard]] VarianceContext variance_context(const NoiseModel& model);

// The model's Allan variance [u^2] at tau: the sum of its present terms.
[[nodiscard]] double allan_variance(const NoiseModel& model, double tau);

// g(x) = [2x - 3 + 4 e^{-x} - e^{-2x}] / x^2 for x = tau/T, computed without cancellation for small x.
// Templated so that the Ceres fit can differentiate it automatically.
template <typename T>
T gauss_markov_shape(const T& x);

}  // namespace imutk::noise
