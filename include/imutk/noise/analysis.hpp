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
#include <nlohmann/json.hpp>

#include <map>
#include <span>
#include <string>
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

// Slope method and fit of one ADEV/OADEV curve; exceptions as fit() and slope_method(). With the curve's rate
// samples (at least 64), also the channel's Welch spectrum, whose lines the fit then models (fit.hpp). With
// FitMethod::gmwm the model is the GMWM's on the samples (UsageError without them; its lines are not modelled) with
// the gaps `breaks` (io::ImuLog::breaks) segmenting its wavelet variance as they segment the Allan curve.
ChannelNoise analyse(const allan::AllanCurve& curve, const ChannelNoiseOptions& options = {},
                     std::span<const double> samples = {}, std::span<const std::size_t> breaks = {});

[[nodiscard]] nlohmann::json to_json(const Estimate& estimate);
// {"value", "tau", "lo", "hi", "units", "averages", "rule", "B_equivalent" (= value / 0.664),
//  "datasheet": {"deg/h" | "ug" | ...: {"value", "lo", "hi"}}}
[[nodiscard]] nlohmann::json to_json(const AllanMinimum& minimum, const Unit& units);
[[nodiscard]] nlohmann::json to_json(const ChannelNoise& noise);

// A readable table of every channel: fit and slope values with sigmas, datasheet units, dropped terms, warnings.
[[nodiscard]] std::string format_table(const std::vector<ChannelNoise>& channels);

}  // namespace imutk::noise
