#pragma once
// The noise terms, one entry each (terms.hpp says what an entry holds). An entry is a type with
//   id            its Term,
//   info()        its table row (name, parameters and units, datasheet units, Kalibr/VINS key, slope line, fit role),
//   variance()    its Allan variance from its parameter values, and
//   fit_variance  the same from the fit's log-parameters (theta = ln of each parameter; a filter's theta is ln of
//                 its time constant), templated so that Ceres can differentiate it automatically.
// The two forms are written each as the model and the fit have always computed them, so results stay bit-identical.
// A new term (a sinusoid, a GMWM process) is a struct here, its id in terms.hpp and its place in TermEntries.
// Sources: IEEE Std 952-1997 Annex C (power-law terms and their Allan variances), NIST SP 1065 (flicker FM).
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include "imutk/core/error.hpp"
#include "imutk/noise/detail/gauss_markov_shape.hpp"
#include "imutk/noise/terms.hpp"

namespace imutk::noise {

// The Allan variance of bias instability (flicker FM) over B^2: sigma^2 = (2 ln 2 / pi) B^2, flat in tau (IEEE Std
// 952-1997 Annex C; NIST SP 1065, the Allan variance of flicker FM, 2 ln 2 h_-1, with h_-1 = B^2 / pi). Its square
// root, 0.66428, is the Allan deviation floor per unit B.
inline constexpr double bias_instability_avar_per_b2 = 2.0 * std::numbers::ln2 / std::numbers::pi;

// The fit's inputs beside the term's own log-parameters.
template <typename T>
struct FitVarianceContext {
  double tau0 = 0.0;
  const T* filter_theta = nullptr;  // ln of the filter's time constant, when the model has one
};

namespace entries {

inline constexpr double sqrt_hour = 60.0;  // sqrt(3600 s)
inline constexpr double seconds_per_hour = 3600.0;

// Q [u*s]: sigma^2 = 3 Q^2 / tau^2.
struct Quantization {
  static constexpr Term id = Term::Q;
  static TermInfo info() {
    return {id, "Q", "", "quantization", "Q (quantization, -1)", {{"", "", "", UnitRule::u_s, ""}},
            FitRole::power_law, std::nullopt, std::nullopt, true, SlopeLine{-1.0, std::sqrt(3.0)}, false,
            {{Scale::primary, 1.0, 1.0, "deg"}, {Scale::secondary, 1.0, 1.0, "rad"}},
            {{Scale::primary, 1.0, 1.0, "m/s"}}, "", "", "", &variance};
  }
  static double variance(const double* v, double tau, const VarianceContext&) {
    const double v2 = v[0] * v[0];
    return 3.0 * v2 / (tau * tau);
  }
  template <typename T>
  static T fit_variance(const T* theta, double tau, const FitVarianceContext<T>&) {
    using std::exp;
    return 3.0 * exp(2.0 * theta[0]) / (tau * tau);
  }
};

// N [u*sqrt(s)], the angle/velocity random walk (= white-noise density, u/sqrt(Hz)): sigma^2 = N^2 / tau, or
// through the sensor's low-pass LP when the model has it (filtered_white_variance, model.hpp).
struct WhiteNoise {
  static constexpr Term id = Term::N;
  static TermInfo info() {
    return {id, "N", "", "the white noise", "N (white, -1/2; low-passed with LP)", {{"", "", "", UnitRule::u_sqrt_s, ""}},
            FitRole::power_law, std::nullopt, Term::LP, true, SlopeLine{-0.5, 1.0}, false,
            {{Scale::primary, sqrt_hour, 1.0, "deg/sqrt(h)"}, {Scale::primary, 1.0, 1.0, "deg/s/sqrt(Hz)"},
             {Scale::secondary, 1.0, 1.0, "rad/s/sqrt(Hz)"}},
            {{Scale::primary, sqrt_hour, 1.0, "m/s/sqrt(h)"}, {Scale::primary, 1.0, 1.0, "m/s^2/sqrt(Hz)"},
             {Scale::secondary, 1.0, 1.0, "ug/sqrt(Hz)"}},
            "noise_density", "n", "", &variance};
  }
  static double variance(const double* v, double tau, const VarianceContext& c) {
    if (c.filter_time) return filtered_white_variance(v[0], *c.filter_time, tau, c.tau0);
    return v[0] * v[0] / tau;
  }
  template <typename T>
  static T fit_variance(const T* theta, double tau, const FitVarianceContext<T>& c) {
    using std::exp;
    if (c.filter_theta) return filtered_white_variance(exp(theta[0]), exp(*c.filter_theta), tau, c.tau0);
    return exp(2.0 * theta[0]) / tau;
  }
};

// B [u], bias instability (flicker): sigma^2 = (2 ln 2 / pi) B^2.
struct BiasInstability {
  static constexpr Term id = Term::B;
  static TermInfo info() {
    return {id, "B", "", "bias instability", "B (bias instability, 0)", {{"", "", "", UnitRule::u, ""}},
            FitRole::power_law, std::nullopt, std::nullopt, true, std::nullopt, true, bias_units_gyro(),
            bias_units_accel(), "", "", "", &variance};
  }
  static double variance(const double* v, double, const VarianceContext&) {
    return bias_instability_avar_per_b2 * (v[0] * v[0]);
  }
  template <typename T>
  static T fit_variance(const T* theta, double, const FitVarianceContext<T>&) {
    using std::exp;
    return bias_instability_avar_per_b2 * exp(2.0 * theta[0]);
  }
  // A bias in datasheet units; the Gauss-Markov sigmas share them.
  static std::vector<DatasheetUnit> bias_units_gyro() {
    return {{Scale::primary, seconds_per_hour, 1.0, "deg/h"}, {Scale::primary, 1.0, 1.0, "deg/s"},
            {Scale::secondary, 1.0, 1.0, "rad/s"}};
  }
  static std::vector<DatasheetUnit> bias_units_accel() {
    return {{Scale::secondary, 1.0, 1.0, "ug"}, {Scale::primary, 1.0, 1.0, "m/s^2"}, {Scale::secondary, 1e-3, 1.0, "mg"}};
  }
};

// K [u/sqrt(s)], rate random walk: sigma^2 = K^2 tau / 3.
struct RateRandomWalk {
  static constexpr Term id = Term::K;
  static TermInfo info() {
    constexpr double hour_1_5 = seconds_per_hour * sqrt_hour;
    return {id, "K", "", "rate random walk", "K (rate random walk, +1/2)", {{"", "", "", UnitRule::u_per_sqrt_s, ""}},
            FitRole::power_law, std::nullopt, std::nullopt, true, SlopeLine{0.5, 3.0}, false,
            {{Scale::primary, hour_1_5, 1.0, "deg/h/sqrt(h)"}, {Scale::primary, 1.0, 1.0, "deg/s^2/sqrt(Hz)"},
             {Scale::secondary, 1.0, 1.0, "rad/s^2/sqrt(Hz)"}},
            {{Scale::primary, hour_1_5, 1.0, "m/s/h/sqrt(h)"}, {Scale::primary, 1.0, 1.0, "m/s^3/sqrt(Hz)"},
             {Scale::secondary, 1.0, 1.0, "ug/sqrt(s)"}},
            "random_walk", "w", "", &variance};
  }
  static double variance(const double* v, double tau, const VarianceContext&) { return v[0] * v[0] * tau / 3.0; }
  template <typename T>
  static T fit_variance(const T* theta, double tau, const FitVarianceContext<T>&) {
    using std::exp;
    return exp(2.0 * theta[0]) * (tau / 3.0);
  }
};

// R [u/s], rate ramp: sigma^2 = R^2 tau^2 / 2.
struct RateRamp {
  static constexpr Term id = Term::R;
  static TermInfo info() {
    return {id, "R", "", "rate ramp", "R (ramp, +1)", {{"", "", "", UnitRule::u_per_s, ""}},
            FitRole::power_law, std::nullopt, std::nullopt, true, SlopeLine{1.0, std::sqrt(2.0)}, false,
            {{Scale::primary, seconds_per_hour, seconds_per_hour, "deg/h^2"}, {Scale::primary, 1.0, 1.0, "deg/s^2"},
             {Scale::secondary, 1.0, 1.0, "rad/s^2"}},
            {{Scale::primary, 1.0, 1.0, "m/s^3"}, {Scale::secondary, 1.0, 1.0, "ug/s"}}, "", "", "", &variance};
  }
  static double variance(const double* v, double tau, const VarianceContext&) {
    return v[0] * v[0] * tau * tau / 2.0;
  }
  template <typename T>
  static T fit_variance(const T* theta, double tau, const FitVarianceContext<T>&) {
    using std::exp;
    return exp(2.0 * theta[0]) * (tau * tau / 2.0);
  }
};

// A first-order Gauss-Markov process (autocovariance sigma^2 exp(-|t|/T)): sigma [u], correlation time T [s], with
// the exact Allan variance sigma^2 (T/tau)^2 [2 tau/T - 3 + 4 exp(-tau/T) - exp(-2 tau/T)] (IEEE Std 952-1997
// Annex C.8); it tends to K^2 tau/3 with K^2 = 2 sigma^2/T for tau << T and to N^2/tau with N^2 = 2 sigma^2 T for
// tau >> T. Three of them (GM the shortest correlation time, GM2 the next, GM3 the longest; GM3 only in the GMWM).
template <Term Id>
struct GaussMarkovProcess {
  static constexpr Term id = Id;
  static TermInfo info() {
    const bool first = Id == Term::GM, second = Id == Term::GM2;
    return {id, first ? "GM" : second ? "GM2" : "GM3", first ? "gauss_markov" : "", "a first-order Gauss-Markov process",
            first ? "Gauss-Markov" : second ? "Gauss-Markov 2" : "Gauss-Markov 3",
            {{"sigma", "sigma", "", UnitRule::u, ""},
             {"correlation_time", "tau_c", "correlation time", UnitRule::seconds, "correlation_time_s"}},
            FitRole::correlated, std::nullopt, std::nullopt, false, std::nullopt, false,
            BiasInstability::bias_units_gyro(), BiasInstability::bias_units_accel(), "", "", "", &variance};
  }
  static double variance(const double* v, double tau, const VarianceContext&) {
    if (!(v[1] > 0.0)) throw UsageError("Gauss-Markov correlation time must be positive");
    return v[0] * v[0] * gauss_markov_shape(tau / v[1]);
  }
  template <typename T>
  static T fit_variance(const T* theta, double tau, const FitVarianceContext<T>&) {
    using std::exp;
    return exp(2.0 * theta[0]) * gauss_markov_shape(tau * exp(-theta[1]));
  }
};

// LP: the sensor's own first-order low-pass filter on its white noise N, of bandwidth f_c [Hz] (time constant
// T = 1/(2 pi f_c)) ahead of sampling at tau0: the first taus fall slower than tau^-1/2 (or even rise). N stays the
// white-noise density the filter lets through at long taus. No variance of its own.
struct LowPassFilter {
  static constexpr Term id = Term::LP;
  static TermInfo info() {
    return {id, "LP", "", "the sensor's low-pass filter", "",
            {{"bandwidth", "bandwidth", "sensor low-pass on N: bandwidth", UnitRule::hertz, ""}}, FitRole::filter,
            Term::N, std::nullopt, false, std::nullopt, false, {}, {}, "", "", " (first order)", nullptr};
  }
  template <typename T>
  static T fit_variance(const T*, double, const FitVarianceContext<T>&) {
    return T(0.0);
  }
};

}  // namespace entries

// Every entry, in Term order.
using TermEntries =
    std::tuple<entries::Quantization, entries::WhiteNoise, entries::BiasInstability, entries::RateRandomWalk,
               entries::RateRamp, entries::GaussMarkovProcess<Term::GM>, entries::GaussMarkovProcess<Term::GM2>,
               entries::LowPassFilter, entries::GaussMarkovProcess<Term::GM3>>;
static_assert(std::tuple_size_v<TermEntries> == term_count);

// The term's Allan variance from the fit's log-parameters (the entry's fit_variance).
template <typename T>
T fit_variance(Term term, const T* theta, double tau, const FitVarianceContext<T>& context) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    T out(0.0);
    (void)((static_cast<std::size_t>(term) == I
                ? (out = std::tuple_element_t<I, TermEntries>::fit_variance(theta, tau, context), true)
                : false) ||
           ...);
    return out;
  }(std::make_index_sequence<term_count>{});
}

}  // namespace imutk::noise
