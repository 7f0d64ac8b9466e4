#pragma once
// The noise terms of the model and what every module needs to know about each: its name, parameters with their
// units, Allan variance, datasheet units, Kalibr/VINS key, slope-method line and its role in the fit. Each term is
// one entry of term_entries.hpp; everything here reads that table, so no module switches over the terms.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imutk::noise {

// The ids of the entries, in the table's order: the power-law terms in the order of increasing slope, then the
// Gauss-Markov processes and the low-pass filter of N. A new term is an id here and its entry in term_entries.hpp.
// GM3 (issue 20) is last so that the Allan fit's order and default set stay as they were; it is the GMWM's third
// AR(1) process (noise/gmwm.hpp) and not in real_sensor().
enum class Term : std::uint8_t { Q, N, B, K, R, GM, GM2, LP, GM3 };
inline constexpr std::size_t term_count = 9;

// Units of a parameter for a channel in units u.
enum class UnitRule { u_s, u_sqrt_s, u, u_per_sqrt_s, u_per_s, seconds, hertz };
[[nodiscard]] std::string units_text(UnitRule rule, const std::string& u);  // "u*s", "u*sqrt(s)", ..., "s", "Hz"

// How the fit bounds a term and finds its start values (fit_model.cpp): a power law (its amplitude only), a
// correlated process (amplitude and correlation time, scanned on a grid), or a filter on another term.
enum class FitRole { power_law, correlated, filter };

// A datasheet unit of a term's first parameter: the channel value times the kind's primary (deg/s, m/s^2) or
// secondary (rad/s, ug) scale, times a then b (applied in that order, units.hpp).
enum class Scale { primary, secondary };
struct DatasheetUnit {
  Scale scale = Scale::primary;
  double a = 1.0, b = 1.0;
  std::string_view units;
};

struct ParameterInfo {
  std::string_view key;    // JSON key inside the term's object; empty for a one-parameter term written as itself
  std::string_view label;  // short label in figures ("tau_c") and the table ("correlation time")
  std::string_view text;
  UnitRule units = UnitRule::u;
  std::string_view converted_key;  // key of the parameter beside the datasheet units ("correlation_time_s")
};

// The Allan variance's inputs beside a term's own parameters: the sample interval and, when the model has a
// filter (LP), its time constant, which shapes the term it filters.
struct VarianceContext {
  double tau0 = 0.0;
  std::optional<double> filter_time;
};

struct SlopeLine {
  double slope = 0.0;     // of the log-log Allan deviation
  double read_tau = 1.0;  // where the value is read on the line [s]: dev(read_tau) = value
};

struct TermInfo {
  Term id = Term::Q;
  std::string_view name;         // in --terms, JSON keys and tables: "N"
  std::string_view legacy_name;  // also accepted when reading a fit file ("gauss_markov"); empty for none
  std::string_view description;  // "the white noise"
  std::string_view label;        // figure legend of its asymptote
  std::vector<ParameterInfo> parameters;  // the first is the amplitude (or, for a filter, its bandwidth)
  FitRole role = FitRole::power_law;
  std::optional<Term> shapes;    // a filter: has no variance of its own, needs that term and leaves with it
  std::optional<Term> filtered_by;  // the filter that shapes this term, when the model has it
  bool power_law_set = false;    // in TermSet::power_law(), the IEEE 952 set
  std::optional<SlopeLine> slope_line;  // the slope method reads it on this line
  bool slope_at_minimum = false;        // ... or at the curve's flat minimum (B)
  std::vector<DatasheetUnit> gyro_units, accel_units;  // units.hpp's convert
  std::string_view kalibr_key;   // Kalibr imu.yaml suffix ("noise_density"), empty when Kalibr has none
  std::string_view vins_key;     // VINS-Mono key suffix ("n" for gyr_n/acc_n)
  std::string_view table_note;   // after a filter's line in the noise table (" (first order)")
  // The term's Allan variance [u^2] at tau from its parameter values (parameters' order); nullptr for a filter.
  double (*variance)(const double* values, double tau, const VarianceContext& context) = nullptr;
};

// The table, in Term order (term_entries.hpp), and one entry of it.
[[nodiscard]] const std::array<TermInfo, term_count>& term_table();
[[nodiscard]] const TermInfo& info(Term term);
[[nodiscard]] std::string_view to_string(Term term);  // its name
[[nodiscard]] std::optional<Term> term_named(std::string_view name);  // exact name or legacy name

// Units of a term's parameter for a channel in units u: Q "u*s", N "u*sqrt(s)", B "u", K "u/sqrt(s)", R "u/s";
// GM, GM2: the sigma's units "u" (its correlation time is in "s"); LP: "Hz".
[[nodiscard]] std::string native_units(Term term, const std::string& channel_units, std::size_t parameter = 0);

// Indices of a correlated term's parameters.
namespace parameter {
inline constexpr std::size_t amplitude = 0, correlation_time = 1;
}

// A set of terms. The library default is the IEEE 952 power-law set "Q,N,B,K,R"; real_sensor() adds what real
// sensors have (LP, GM, GM2) and is the command's default; all() adds GMWM's GM3.
class TermSet {
 public:
  TermSet();  // power_law()
  static TermSet power_law();
  static TermSet real_sensor() {
    TermSet set = all();
    set.erase(Term::GM3);
    return set;
  }
  static constexpr TermSet all() { return TermSet((1u << term_count) - 1u); }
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
  unsigned bits_ = 0u;
};

// Parses a comma-separated list of term names (any subset, any order, case-insensitive); throws UsageError for an
// unknown name or for a filter without the term it shapes.
[[nodiscard]] TermSet parse_terms(std::string_view text);
[[nodiscard]] std::string to_string(TermSet terms);  // "Q,N,B"
[[nodiscard]] std::string term_names(std::string_view separator);  // every name: "Q, N, B, K, R, GM, GM2, LP"

// SIN in a --terms list: the spectrum's lines become sinusoids of the fit (model.hpp's Sinusoid). Not a table entry,
// since a channel has as many as its spectrum shows, each with its own frequency; a list without SIN models none.
inline constexpr std::string_view sinusoid_term_name = "SIN";
struct TermChoice {
  TermSet terms;
  bool sinusoids = false;
};
// parse_terms' list that may also name SIN; throws UsageError as it does, and for SIN alone.
[[nodiscard]] TermChoice parse_term_choice(std::string_view text);

}  // namespace imutk::noise
