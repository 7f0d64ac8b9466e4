#pragma once
// The processes of the GMWM (noise/gmwm.hpp) and their exact Haar wavelet variance nu^2(tau_j) at the scale
// tau_j = m tau0, m = 2^(j-1), for samples taken every tau0 (S. Guerrier, J. Skaloud, Y. Stebler and
// M.-P. Victoria-Feser, JASA 108 (2013), with their WN, QN, RW, DR and AR(1); written here in the noise table's
// terms and units so that the results are today's N, Q, K, R, GM...):
//   N  white noise, density N [u sqrt(s)] (sample variance N^2/tau0):          nu^2 = N^2 / (2 tau)
//   Q  quantization, Q [u s] (rate = difference of white angle noise / tau0):  nu^2 = 3 Q^2 / (2 tau^2)
//   K  random walk, K [u/sqrt(s)] (increment variance gamma^2 = K^2 tau0):     nu^2 = gamma^2 (4 m^2 + 2) / (24 m)
//   R  drift (a ramp), R [u/s]:                                                 nu^2 = R^2 tau^2 / 4
//   GM, GM2, GM3  AR(1) = the first-order Gauss-Markov process sampled: sigma [u] and correlation time T [s],
//      phi = exp(-tau0/T): nu^2 = s^2 [4 D(m) - D(2m)] / (4 m^2), D(m) = Var(sum of m samples)/s^2 (model.hpp),
//   LP the sensor's first-order low-pass on N (time constant T): N becomes an AR(1) whose long-tau density is N.
//   SIN a sinusoid (model.hpp's Sinusoid: amplitude A [u] at a frequency f the spectrum found, one per line),
//      sampled every tau0: the mean of m samples of A sin(2 pi f t + phase) has the gain sin(pi f tau) / (m sin(pi f
//      tau0)), two adjacent means differ by 2 sin(pi f tau) times that, and the Haar coefficient is half the
//      difference, so over the phase  nu^2 = A^2 sin^4(pi f tau) / (2 m^2 sin^2(pi f tau0))
//      (half IEEE 952 Annex C's Allan variance in its sampled form; A^2 sin^4(pi f tau) / (2 (pi f tau)^2) as
//      tau0 -> 0).
// Every one is half its Allan variance (allan/wavelet_variance.hpp), and each has a spectrum for the covariance of
// the wavelet variance: S(f) per cycle per sample, f in (0, 1/2] (a drift and a sinusoid have none: they are not
// random; gmwm.hpp says how V treats them).
// B (flicker) has no finite-parameter process and is not a GMWM term.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

// The GMWM's terms: Q, N, K, R, GM, GM2, GM3 and LP (the set the command tries with --method gmwm).
[[nodiscard]] TermSet gmwm_terms();

// The wavelet variance [u^2] of an AR(1) of variance s2 and a = tau0/T at m = tau/tau0 (D from model.hpp's identity,
// without cancellation in 1 - phi).
template <typename T>
T ar1_wavelet_variance(const T& s2, const T& a, double m) {
  using std::exp;
  using std::expm1;
  const T phi = exp(-a);
  const T u = -expm1(-a);  // 1 - phi
  const auto d = [&](double mm) {
    return mm + 2.0 * phi * (detail::shifted_exponential(T(mm) * a) - mm * detail::shifted_exponential(a)) / (u * u);
  };
  return s2 * (4.0 * d(m) - d(2.0 * m)) / (4.0 * m * m);
}

// The wavelet variance [u^2] of a sinusoid of amplitude exp(ln_amplitude) at `frequency` [Hz] (above).
template <typename T>
T sinusoid_wavelet_variance(const T& ln_amplitude, double frequency, double tau, double tau0) {
  using std::exp;
  return 0.5 * sinusoid_variance(T(exp(2.0 * ln_amplitude)), frequency, tau, tau0);
}

// One term's wavelet variance at tau from theta = ln of its parameters (GM: ln sigma, ln T); `filter_theta` is ln of
// LP's time constant when the model has it (it shapes N). A filter has none of its own (0). B throws UsageError.
template <typename T>
T gmwm_term_variance(Term term, const T* theta, double tau, double tau0, const T* filter_theta) {
  using std::exp;
  using std::expm1;
  const double m = tau / tau0;
  switch (term) {
    case Term::Q: return 1.5 * exp(2.0 * theta[0]) / (tau * tau);
    case Term::N: {
      if (!filter_theta) return 0.5 * exp(2.0 * theta[0]) / tau;
      const T a = tau0 * exp(-*filter_theta);
      const T u = -expm1(-a);
      return ar1_wavelet_variance(T(exp(2.0 * theta[0]) * u / (tau0 * (2.0 - u))), a, m);
    }
    case Term::K: return exp(2.0 * theta[0]) * tau0 * (4.0 * m * m + 2.0) / (24.0 * m);
    case Term::R: return 0.25 * exp(2.0 * theta[0]) * (tau * tau);
    case Term::GM:
    case Term::GM2:
    case Term::GM3: return ar1_wavelet_variance(T(exp(2.0 * theta[0])), T(tau0 * exp(-theta[1])), m);
    case Term::LP: return T(0.0);
    case Term::B: break;
  }
  throw UsageError("the GMWM has no process for " + std::string(to_string(term)) + " (flicker is not one)");
}

// The model's terms by value (NoiseModel, LP as its bandwidth): each term's wavelet variance at each tau, and the
// model's spectrum at f [cycles per sample]. Throws UsageError for a term that is not a GMWM term.
[[nodiscard]] double gmwm_variance(const NoiseModel& model, Term term, double tau);
[[nodiscard]] double gmwm_spectrum(const NoiseModel& model, double f);
[[nodiscard]] double gmwm_variance(const Sinusoid& line, double tau);  // at the line's own sample interval

// n samples of the model (every tau0 = model.sample_interval), each process simulated exactly in discrete time so
// that its wavelet variance is the one above: AR(1) terms and the low-passed N start stationary, K and R at 0, each
// sinusoid at a phase drawn from the seed. The
// parametric bootstrap (gmwm_bootstrap.hpp) draws its logs from it. The same seed gives the same samples everywhere
// (synth/normal.hpp's ziggurat). Throws UsageError for a term that is not a GMWM term or a tau0 that is not positive.
[[nodiscard]] std::vector<double> gmwm_simulate(const NoiseModel& model, std::size_t n, std::uint64_t seed);

}  // namespace imutk::noise
