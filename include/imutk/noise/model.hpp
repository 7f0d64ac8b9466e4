#pragma once
// The IEEE Std 952-1997 (Annex C) / IEEE Std 1293 noise model of one inertial channel:
//   sigma^2(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2
// All values are in the channel's own units u (for example deg/s) and seconds:
//   Q [u*s] quantization, N [u*sqrt(s)] angle/velocity random walk (= white-noise density, u/sqrt(Hz)),
//   B [u] bias instability, K [u/sqrt(s)] rate random walk, R [u/s] rate ramp.
// Terms real sensors add (issue 10):
//  - up to two first-order Gauss-Markov processes GM, GM2: sigma [u] (steady-state std), correlation time tau_c [s];
//  - LP: the sensor's own low-pass filter on its white noise N, a first-order filter of bandwidth f_c [Hz]
//    (time constant T = 1/(2 pi f_c)) ahead of sampling at tau0, which makes the first taus fall slower than
//    tau^-1/2 (or even rise). N stays the white-noise density the filter lets through at long taus.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/vocabulary.hpp"

namespace imutk::noise {

using imutk::Estimate;

// The Allan variance of bias instability (flicker FM) over B^2: sigma^2 = (2 ln 2 / pi) B^2, flat in tau (IEEE Std
// 952-1997 Annex C; NIST SP 1065, the Allan variance of flicker FM, 2 ln 2 h_-1, with h_-1 = B^2 / pi). Its square
// root, 0.66428, is the Allan deviation floor per unit B.
inline constexpr double bias_instability_avar_per_b2 = 2.0 * std::numbers::ln2 / std::numbers::pi;

struct GaussMarkov {
  Estimate sigma;
  Estimate correlation_time;  // seconds
};

struct LowPass {
  Estimate bandwidth;            // -3 dB frequency of the first-order filter [Hz]
  double sample_interval = 0.0;  // tau0 of the samples the filter feeds [s]
};

// A periodic disturbance (issue 19): a sinusoid of amplitude Omega_0 [u] at a frequency the spectrum found
// (spectrum.hpp); only its amplitude is fitted to the Allan curve.
struct Sinusoid {
  Estimate amplitude;
  double frequency = 0.0;        // [Hz]
  double sample_interval = 0.0;  // tau0 of the samples [s]
};

// Terms absent from the model (not supported by the data, or not requested) are std::nullopt, never zero.
struct NoiseModel {
  std::string channel;
  std::string units;  // the channel's units u
  std::optional<Estimate> Q, N, B, K, R;
  std::optional<GaussMarkov> gauss_markov;   // the shorter correlation time of the two
  std::optional<GaussMarkov> gauss_markov2;  // the longer one
  std::optional<LowPass> low_pass;           // shapes N; only with N
  std::vector<Sinusoid> sinusoids;           // periodic lines, strongest first
};

// The terms of the model: the power-law terms in the order of increasing slope, then the Gauss-Markov processes and
// the low-pass filter of N (its parameter is the bandwidth; it has no variance of its own).
enum class Term { Q, N, B, K, R, GM, GM2, LP };
inline constexpr std::array<Term, 8> all_terms{Term::Q, Term::N, Term::B,   Term::K,
                                               Term::R, Term::GM, Term::GM2, Term::LP};

// A set of terms. The library default is the IEEE 952 power-law set "Q,N,B,K,R"; real_sensor() adds what real
// sensors have (LP, GM, GM2) and is the command's default.
class TermSet {
 public:
  constexpr TermSet() = default;
  static constexpr TermSet power_law() { return TermSet(0b011111u); }
  static constexpr TermSet real_sensor() { return TermSet(0b11111111u); }
  static constexpr TermSet all() { return TermSet(0b11111111u); }
  static constexpr TermSet none() { return TermSet(0u); }
  [[nodiscard]] constexpr bool contains(Term term) const { return (bits_ >> index(term)) & 1u; }
  constexpr void insert(Term term) { bits_ |= 1u << index(term); }
  constexpr void erase(Term term) { bits_ &= ~(1u << index(term)); }
  [[nodiscard]] constexpr bool empty() const { return bits_ == 0; }
  [[nodiscard]] int size() const;
  constexpr bool operator==(const TermSet&) const = default;

 private:
  constexpr explicit TermSet(unsigned bits) : bits_(bits) {}
  static constexpr unsigned index(Term term) { return static_cast<unsigned>(term); }
  unsigned bits_ = 0b011111u;
};

[[nodiscard]] std::string_view to_string(Term term);  // "Q", "N", "B", "K", "R", "GM", "GM2", "LP"
// Parses "Q,N,B,K,R,GM,GM2,LP" (any subset, any order, case-insensitive); throws UsageError for an unknown name or
// for LP without N.
[[nodiscard]] TermSet parse_terms(std::string_view text);
[[nodiscard]] std::string to_string(TermSet terms);  // "Q,N,B"

// Units of a term's parameter for a channel in units u: Q "u*s", N "u*sqrt(s)", B "u", K "u/sqrt(s)", R "u/s";
// GM, GM2: the sigma's units "u" (its correlation time is in "s"); LP: "Hz".
[[nodiscard]] std::string native_units(Term term, const std::string& channel_units);

// Allan variance [u^2] of one term at tau [s] for the given parameter value(s); gm_tau only for Term::GM/GM2.
// Term::LP has no variance of its own (see filtered_white_variance); it throws UsageError.
// The Gauss-Markov term (autocovariance sigma^2 exp(-|t|/T)) has the exact Allan variance
//   sigma^2 (T/tau)^2 [2 tau/T - 3 + 4 exp(-tau/T) - exp(-2 tau/T)]
// (IEEE Std 952-1997 Annex C.8; derived from AVAR = (4 D(tau) - D(2 tau)) / (2 tau^2) with
// D(s) = E[(theta(t+s) - theta(t))^2]); it tends to K^2 tau/3 with K^2 = 2 sigma^2/T for tau << T and to
// N^2/tau with N^2 = 2 sigma^2 T for tau >> T.
[[nodiscard]] double term_variance(Term term, double value, double tau, double gm_tau = 0.0);

// Allan variance [u^2] of white noise of density n [u*sqrt(s)] through a first-order low-pass of time constant
// time_constant [s], sampled every tau0 [s], at tau = m tau0. The samples are then an AR(1) sequence with
// phi = exp(-tau0/T) and variance s^2 = n^2 (1 - phi) / (tau0 (1 + phi)), so that the long-tau density is n. With
// D(m) = Var(sum of m samples) / s^2 = m + 2 sum_{k<m} (m - k) phi^k, AVAR(m) = s^2 [4 D(m) - D(2m)] / (2 m^2)
// (the structure-function identity behind the Gauss-Markov formula, model.hpp), computed without cancellation.
template <typename T>
T filtered_white_variance(const T& n, const T& time_constant, double tau, double tau0);

// Allan variance [u^2] of a sinusoid of amplitude a at frequency f [Hz] sampled every tau0, at tau = m tau0. IEEE
// Std 952-1997 Annex C gives a^2 (sin^2(pi f tau) / (pi f tau))^2 for the continuous average; the average of m
// samples has the gain sin(pi f tau) / (m sin(pi f tau0)) instead of sin(pi f tau) / (pi f tau), so
//   AVAR = a^2 sin^4(pi f tau) / (m sin(pi f tau0))^2,
// which is the Annex's formula as tau0 -> 0 and exact for sampled data (a line near Nyquist).
template <typename T>
T sinusoid_variance(const T& squared_amplitude, double frequency, double tau, double tau0) {
  const double x = std::numbers::pi * frequency * tau;
  const double s = std::sin(x);
  const double gain = tau0 > 0.0 ? (tau / tau0) * std::sin(std::numbers::pi * frequency * tau0) : x;
  return squared_amplitude * (s * s * s * s / (gain * gain));
}

// The filter's time constant T = 1 / (2 pi f_c) [s].
[[nodiscard]] double low_pass_time_constant(const LowPass& filter);

// The model's Allan variance [u^2] at tau: the sum of its present terms.
[[nodiscard]] double allan_variance(const NoiseModel& model, double tau);

// g(x) = [2x - 3 + 4 e^{-x} - e^{-2x}] / x^2 for x = tau/T, computed without cancellation for small x.
// Templated so that the Ceres fit can differentiate it automatically.
template <typename T>
T gauss_markov_shape(const T& x);

}  // namespace imutk::noise

#include "imutk/noise/detail/gauss_markov_shape.hpp"
