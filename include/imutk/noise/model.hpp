#pragma once
// The IEEE Std 952-1997 (Annex C) / IEEE Std 1293 noise model of one inertial channel:
//   sigma^2(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2
// All values are in the channel's own units u (for example deg/s) and seconds:
//   Q [u*s] quantization, N [u*sqrt(s)] angle/velocity random walk (= white-noise density, u/sqrt(Hz)),
//   B [u] bias instability, K [u/sqrt(s)] rate random walk, R [u/s] rate ramp.
// An optional first-order Gauss-Markov term: sigma [u] (steady-state std), correlation time tau_c [s].
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "imutk/core/vocabulary.hpp"

namespace imutk::noise {

using imutk::Estimate;

struct GaussMarkov {
  Estimate sigma;
  Estimate correlation_time;  // seconds
};

// Terms absent from the model (not supported by the data, or not requested) are std::nullopt, never zero.
struct NoiseModel {
  std::string channel;
  std::string units;  // the channel's units u
  std::optional<Estimate> Q, N, B, K, R;
  std::optional<GaussMarkov> gauss_markov;
};

// The terms of the model, in the order of increasing slope (GM last).
enum class Term { Q, N, B, K, R, GM };
inline constexpr std::array<Term, 6> all_terms{Term::Q, Term::N, Term::B, Term::K, Term::R, Term::GM};

// A set of terms ("Q,N,B,K,R" by default: the Gauss-Markov term is opt-in).
class TermSet {
 public:
  constexpr TermSet() = default;
  static constexpr TermSet power_law() { return TermSet(0b011111u); }
  static constexpr TermSet all() { return TermSet(0b111111u); }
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

[[nodiscard]] std::string_view to_string(Term term);  // "Q", "N", "B", "K", "R", "GM"
// Parses "Q,N,B,K,R,GM" (any subset, any order, case-insensitive); throws UsageError for an unknown name.
[[nodiscard]] TermSet parse_terms(std::string_view text);
[[nodiscard]] std::string to_string(TermSet terms);  // "Q,N,B"

// Units of a term's parameter for a channel in units u: Q "u*s", N "u*sqrt(s)", B "u", K "u/sqrt(s)", R "u/s";
// GM: the sigma's units "u" (its correlation time is in "s").
[[nodiscard]] std::string native_units(Term term, const std::string& channel_units);

// Allan variance [u^2] of one term at tau [s] for the given parameter value(s); gm_tau only for Term::GM.
// The Gauss-Markov term (autocovariance sigma^2 exp(-|t|/T)) has the exact Allan variance
//   sigma^2 (T/tau)^2 [2 tau/T - 3 + 4 exp(-tau/T) - exp(-2 tau/T)]
// (IEEE Std 952-1997 Annex C.8; derived from AVAR = (4 D(tau) - D(2 tau)) / (2 tau^2) with
// D(s) = E[(theta(t+s) - theta(t))^2]); it tends to K^2 tau/3 with K^2 = 2 sigma^2/T for tau << T and to
// N^2/tau with N^2 = 2 sigma^2 T for tau >> T.
[[nodiscard]] double term_variance(Term term, double value, double tau, double gm_tau = 0.0);

// The model's Allan variance [u^2] at tau: the sum of its present terms.
[[nodiscard]] double allan_variance(const NoiseModel& model, double tau);

// g(x) = [2x - 3 + 4 e^{-x} - e^{-2x}] / x^2 for x = tau/T, computed without cancellation for small x.
// Templated so that the Ceres fit can differentiate it automatically.
template <typename T>
T gauss_markov_shape(const T& x);

}  // namespace imutk::noise

#include "imutk/noise/detail/gauss_markov_shape.hpp"
