#pragma once
// One channel's noise analysis (slope method and fit side by side) and its JSON and table forms, so that commands
// stay thin.
//
// JSON layout of to_json(ChannelNoise) -- the "noise" object of each result of `allan-variance --fit`; other tools
// (qr-tune, balance-sim) read e.g. results[i].noise.fit.N.value:
//   {
//     "units": "deg/s", "kind": "gyro" | "accelerometer" | "unknown",
//     "fit": {
//       "Q" | "N" | "B" | "K" | "R": {"value": v, "sigma": s, "units": "deg/s*sqrt(s)"},  (native units, model.hpp;
//                                  a term the fit dropped or was not asked for is ABSENT, never zero)
//       "GM", "GM2": {"sigma": {"value", "sigma", "units"}, "correlation_time": {"value", "sigma", "units": "s"}},
//       "LP": {"bandwidth": {"value", "sigma", "units": "Hz"}, "sample_interval": s},
//       "SIN": [{"amplitude": {"value", "sigma", "units"}, "frequency_hz": f}]  (the spectrum's lines, modelled),
//       "dropped_lines": [{"frequency_hz", "why", "reason"}],
//       "model_average": {"terms_uncertain": bool, "candidates": [{"terms", "lines_hz", "weight", "chi2",
//                         "parameters"}], "inclusion": {"B": {"weight", "in_model", "unresolved_upper", "reason"}}},
//       "quality": "good" | "poor", "p_value": p, "tau_min_reason": "..." (when the lower bound was raised),
//       "method": "allan" | "gmwm", "gmwm": {...} (gmwm_report.hpp; with --method gmwm),
//       "reduced_chi2": x, "chi2": x, "points": n, "parameters": p, "converged": bool, "iterations": i,
//       "solves": j, "termination": "...", "covariance_scale": c, "tau_min": s, "tau_max": s,
//       "terms_tried": "Q,N,B,K,R", "dropped": [{"term": "R", "why": "not_supported" | "vanished",
//       "reason": "..."}], "warnings": ["..."]
//     },
//     "allan_minimum": {...} (see to_json(AllanMinimum)),
//     "datasheet": [{"quantity", "units", "datasheet", "measured", "lo", "hi", "met"}]  (with --datasheet),
//     "upper_bounds": {"K": {"value", "units", "level": 0.95, "tau"}}  (for N, K or B when the fit lacks it),
//     "slope": {
//       "Q" | "N" | "B" | "K" | "R": {"value", "sigma", "units"}  (present only where that slope appears),
//       "readings": [{"term", "tau", "dev", "local_slope", "read_tau", "read_dev"}], "notes": ["..."]
//     },
//     "converted": {            (the fit's terms in datasheet units, see units.hpp; absent for unknown units)
//       "N": {"deg/sqrt(h)": {"value", "sigma"}, "deg/s/sqrt(Hz)": {...}, "rad/s/sqrt(Hz)": {...}}, ...,
//       "GM": {...sigma in datasheet units..., "correlation_time_s": {"value", "sigma"}}
//     },
//     "spectrum": {...}  (when the samples were given: spectrum.hpp's to_json, Welch PSD bands and lines)
//     "kalibr": {"gyroscope_noise_density": x, "gyroscope_random_walk": y}   (or accelerometer_*; present terms only)
//   }
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/noise/allan_minimum.hpp"
#include "imutk/noise/datasheet.hpp"
#include "imutk/noise/fit.hpp"
#include "imutk/noise/gmwm_selection.hpp"
#include "imutk/noise/slope.hpp"
#include "imutk/noise/spectrum.hpp"
#include "imutk/noise/units.hpp"
#include "imutk/noise/upper_bound.hpp"

namespace imutk::noise {

// Which estimator makes the model (issue 20): the fit to the Allan curve (fit.hpp) or the GMWM on the samples'
// wavelet variance with WVIC selection (gmwm_selection.hpp).
enum class FitMethod { allan, gmwm };
[[nodiscard]] FitMethod parse_fit_method(const std::string& name);  // "allan" | "gmwm"; UsageError otherwise

struct ChannelNoiseOptions {
  FitOptions fit;
  FitMethod method = FitMethod::allan;
  GmwmSelectionOptions gmwm;               // with FitMethod::gmwm
  SlopeOptions slope;
  std::optional<DatasheetSpec> datasheet;  // compare each channel with it
  SpectrumOptions spectrum;                // with the samples: the Welch PSD and its lines
  bool model_lines = true;                 // each line found becomes a sinusoid of the fit (FitOptions::lines)
};

struct ChannelNoise {
  std::string channel;
  Unit units;  // the curve's, hence its kind (gyro, accelerometer) and conversions
  FitResult fit;
  SlopeResult slope;
  std::optional<AllanMinimum> allan_minimum;  // the datasheet's "bias stability"
  // For each term with a Kalibr key (N, K) that the fit lacks, its upper bound from the curve (upper_bound.hpp).
  std::map<Term, UpperBound> upper_bounds;
  std::vector<DatasheetRow> datasheet;  // with ChannelNoiseOptions::datasheet
  std::optional<double> tau_min, tau_max;  // the fit range used
  std::optional<Spectrum> spectrum;        // when the samples were given (and there are enough of them)
  std::optional<GmwmSelection> gmwm;       // FitMethod::gmwm: its wavelet variance and candidates (fit is its model)
};

// What the analysis of one channel reads from its samples: the Welch spectrum (rate samples, at least 64) and, with
// FitMethod::gmwm, the GMWM. Taken apart from the curve's analysis so that a command can take it before the
// deviations integrate the samples in place (issue 25), and then keep no copy of them.
struct SampleNoise {
  std::string channel;
  std::optional<Spectrum> spectrum;
  std::optional<GmwmSelection> gmwm;
};

// The sample stage of one channel (`units` the curve's, e.g. "deg/s"). With FitMethod::gmwm the GMWM on the samples
// with the spectrum's lines, the gaps `breaks` (io::ImuLog::breaks) segmenting its wavelet variance as they segment
// the Allan curve; UsageError when they are not rate samples. Exceptions as welch_spectrum and gmwm_select.
[[nodiscard]] SampleNoise analyse_samples(std::span<const double> samples, double rate_hz, allan::DataType type,
                                          const std::string& channel, const std::string& units,
                                          const ChannelNoiseOptions& options = {},
                                          std::span<const std::size_t> breaks = {});

// Slope method and fit of one ADEV/OADEV curve with what analyse_samples took from the channel's samples: the
// spectrum's lines are modelled by the fit (fit.hpp); with FitMethod::gmwm the model is the GMWM's (UsageError when
// `from_samples` has none). Exceptions as fit() and slope_method().
[[nodiscard]] ChannelNoise analyse(const allan::AllanCurve& curve, const ChannelNoiseOptions& options,
                                   SampleNoise from_samples);

// Both stages on the curve and the channel's samples (none: no spectrum, and no GMWM).
[[nodiscard]] ChannelNoise analyse(const allan::AllanCurve& curve, const ChannelNoiseOptions& options = {},
                                   std::span<const double> samples = {}, std::span<const std::size_t> breaks = {});

// The keys of each object to_json(ChannelNoise) writes, one table per object (core/key_table.hpp): the writers
// (analysis.cpp) build each object from its table and read_fit_file (fit_file.cpp) accepts exactly the table.
// Objects keyed by term take the term table's names (terms.hpp); the spectrum's, the datasheet rows' and the
// GMWM's tables are beside their writers (spectrum.hpp, datasheet.hpp, gmwm_report.hpp).
namespace noise_keys {
using namespace std::string_view_literals;
// results[].noise
inline constexpr std::array noise{"units"sv,         "kind"sv,         "fit"sv,       "slope"sv,    "converted"sv,
                                  "allan_minimum"sv, "upper_bounds"sv, "datasheet"sv, "spectrum"sv, "kalibr"sv};
// noise.fit besides the model's terms
inline constexpr std::array fit{
    "reduced_chi2"sv, "chi2"sv,           "points"sv,        "parameters"sv,       "converged"sv,
    "iterations"sv,   "solves"sv,         "termination"sv,   "covariance_scale"sv, "quality"sv,
    "p_value"sv,      "tau_min_reason"sv, "tau_min"sv,       "tau_max"sv,          "model_average"sv,
    "terms_tried"sv,  "dropped"sv,        "dropped_lines"sv, "warnings"sv,         "method"sv,
    "gmwm"sv};
// a term's estimate (or each parameter of a term of several)
// (on a limit of the fit's range "bound" takes the place of "sigma")
inline constexpr std::array estimate{"value"sv, "sigma"sv, "bound"sv, "units"sv};
// each line under SIN
inline constexpr std::array sinusoid{"amplitude"sv, "frequency_hz"sv, "sample_interval"sv};
// fit.dropped[]
inline constexpr std::array dropped{"term"sv, "why"sv, "reason"sv};
// fit.dropped_lines[]
inline constexpr std::array dropped_line{"frequency_hz"sv, "why"sv, "reason"sv};
// fit.model_average
inline constexpr std::array model_average{"terms_uncertain"sv, "candidates"sv, "inclusion"sv};
// fit.model_average.candidates[]
inline constexpr std::array average_candidate{"terms"sv, "lines_hz"sv, "weight"sv, "chi2"sv, "parameters"sv};
// fit.model_average.inclusion.<term>
inline constexpr std::array inclusion{"weight"sv, "in_model"sv, "unresolved_upper"sv, "reason"sv};
// noise.slope besides the model's terms
inline constexpr std::array slope{"readings"sv, "notes"sv};
// slope.readings[]
inline constexpr std::array reading{"term"sv, "tau"sv, "dev"sv, "local_slope"sv, "read_tau"sv, "read_dev"sv};
// converted.<term>.<units or converted key>
inline constexpr std::array converted_value{"value"sv, "sigma"sv, "bound"sv};
// upper_bounds.<term>
inline constexpr std::array upper_bound{"value"sv, "units"sv, "level"sv, "tau"sv};
// noise.allan_minimum
inline constexpr std::array allan_minimum{"value"sv,    "tau"sv,  "lo"sv,           "hi"sv,       "units"sv,
                                          "averages"sv, "rule"sv, "B_equivalent"sv, "datasheet"sv};
// allan_minimum.datasheet.<units>
inline constexpr std::array allan_minimum_value{"value"sv, "lo"sv, "hi"sv};
// A filter term's (LP) key beside its parameters.
inline constexpr std::string_view filter_sample_interval = "sample_interval";
}  // namespace noise_keys

[[nodiscard]] nlohmann::json to_json(const Estimate& estimate);
// {"value", "tau", "lo", "hi", "units", "averages", "rule", "B_equivalent" (= value / 0.664),
//  "datasheet": {"deg/h" | "ug" | ...: {"value", "lo", "hi"}}}
[[nodiscard]] nlohmann::json to_json(const AllanMinimum& minimum, const Unit& units);
[[nodiscard]] nlohmann::json to_json(const ChannelNoise& noise);

// A readable table of every channel: fit and slope values with sigmas, datasheet units, dropped terms, warnings.
[[nodiscard]] std::string format_table(const std::vector<ChannelNoise>& channels);

}  // namespace imutk::noise
