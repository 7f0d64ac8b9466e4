#pragma once
// The --fit family of allan-variance options (issue 3): their declaration and validation, the files they ask for,
// and the poor-fit warnings on standard error; the analysis itself is noise/curve_noise.hpp. Kept apart from
// main.cpp so that the command's own code only gains a few hooks.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/figure/figure.hpp"
#include "imutk/noise/analysis.hpp"
#include "imutk/noise/curve_noise.hpp"
#include "imutk/noise/datasheet.hpp"
#include "imutk/noise/gmwm_process.hpp"
#include "imutk/noise/kalibr.hpp"

namespace imutk::cli::noise_fit {

struct Options {
  bool fit = false;
  std::string method = "allan";  // allan | gmwm (issue 20)
  std::string fit_range;  // "tmin:tmax", either side may be empty
  std::string gmwm_uncertainty = "automatic";  // automatic | asymptotic | bootstrap (noise/gmwm_selection.hpp)
  bool gmwm_robust = false;                    // the robust wavelet variance (allan/wavelet_variance.hpp)
  std::string terms = noise::to_string(noise::TermSet::real_sensor()) + "," + std::string(noise::sinusoid_term_name);
  bool strict = false;    // a poor fit exits 1
  bool accept_poor_fit = false;  // --kalibr/--vins from a poor fit (else exit 3)
  std::string plot;       // FILE.svg|png|pdf
  std::string kalibr;     // FILE.yaml
  std::string vins;       // FILE.yaml
  std::string datasheet;  // FILE.json of typical figures (noise/datasheet.hpp)
  std::string rostopic = "/imu0";
};

inline void add_options(CLI::App& app, Options& options) {
  app.add_flag("--fit", options.fit,
               "fit the noise model (IEEE 952 Q, N, B, K, R plus the sensor low-pass LP and Gauss-Markov GM, GM2) to each "
               "adev/oadev result, dropping unsupported terms, and read the slope method");
  app.add_option("--method", options.method,
                 "with --fit: allan (the fit to the Allan curve) or gmwm (the GMWM on the wavelet variance, with WVIC "
                 "model selection over Q, N, K, R, LP and up to three Gauss-Markov GM, GM2, GM3; see README)")
      ->check(CLI::IsMember({"allan", "gmwm"}))
      ->capture_default_str();
  app.add_option("--fit-range", options.fit_range, "fit only taus in tmin:tmax seconds (either may be empty)");
  app.add_option("--gmwm-uncertainty", options.gmwm_uncertainty,
                 "with --method gmwm: the sigmas: asymptotic, bootstrap (parametric, 100 replicates) or automatic (the "
                 "bootstrap below 10^6 samples, where the asymptotic ones were measured too narrow; see README)")
      ->check(CLI::IsMember({"automatic", "asymptotic", "bootstrap"}))
      ->capture_default_str();
  app.add_flag("--gmwm-robust", options.gmwm_robust,
               "with --method gmwm: the robust (median-type) wavelet variance, for logs with outliers (see README)");
  app.add_option("--terms", options.terms,
                 "terms to try: any of " + noise::term_names(",") +
                     " (GM, GM2: first-order Gauss-Markov processes; LP: the sensor's first-order low-pass on N) and SIN (a "
                     "sinusoid per line of the channel's spectrum; without SIN the lines are shown, not modelled)")
      ->capture_default_str();
  app.add_flag("--strict", options.strict, "with --fit: exit 1 when a fit is poor (it is always warned about)");
  app.add_flag("--accept-poor-fit", options.accept_poor_fit,
               "with --kalibr/--vins: write the densities even from a poor fit (said beside each value); else exit 3");
  app.add_option("--plot", options.plot, "with --fit: figure of the deviations, fits and terms (.svg, .png or .pdf)");
  app.add_option("--kalibr", options.kalibr, "with --fit: write a Kalibr-style imu.yaml of the noise densities");
  app.add_option("--vins", options.vins, "with --fit: write a VINS-Mono style yaml (acc_n, acc_w, gyr_n, gyr_w)");
  app.add_option("--datasheet", options.datasheet,
                 "with --fit: compare with a datasheet's typical ARW/VRW and bias stability (JSON, see README)");
  app.add_option("--rostopic", options.rostopic, "rostopic written to the --kalibr file")->capture_default_str();
}

inline double parse_seconds(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value > 0.0) || !std::isfinite(value))
    throw UsageError("--fit-range: '" + text + "' is not a positive number of seconds (expected tmin:tmax)");
  return value;
}

// Validates the options against the deviations asked for; returns the analysis options (nullopt without --fit).
inline std::optional<noise::ChannelNoiseOptions> make_request(const Options& options,
                                                          const std::vector<allan::Deviation>& deviations) {
  if (!options.fit) {
    if (!options.plot.empty() || !options.kalibr.empty() || !options.vins.empty() || !options.fit_range.empty() ||
        options.strict || !options.datasheet.empty() || options.accept_poor_fit || options.method != "allan" ||
        options.gmwm_uncertainty != Options{}.gmwm_uncertainty || options.gmwm_robust)
      throw UsageError(
          "--plot, --kalibr, --vins, --datasheet, --strict, --accept-poor-fit, --method, --fit-range, "
          "--gmwm-uncertainty and --gmwm-robust need --fit");
    return std::nullopt;
  }
  noise::ChannelNoiseOptions request;
  if (!options.datasheet.empty()) {
    if (!std::filesystem::is_regular_file(options.datasheet))
      throw UsageError("--datasheet '" + options.datasheet + "': no such file");
    request.datasheet = noise::parse_datasheet(read_file(options.datasheet), options.datasheet);
  }
  request.fit = noise::FitOptions::real_sensor();
  const noise::TermChoice terms = noise::parse_term_choice(options.terms);
  request.fit.terms = terms.terms;
  request.model_lines = terms.sinusoids;
  request.method = noise::parse_fit_method(options.method);
  if (request.method == noise::FitMethod::allan && request.fit.terms.contains(noise::Term::GM3))
    throw UsageError("--terms: GM3 is for --method gmwm (the Allan fit has up to two Gauss-Markov terms)");
  if (request.method == noise::FitMethod::gmwm) {
    const bool default_terms = options.terms == Options{}.terms;
    request.gmwm.terms = default_terms ? noise::gmwm_terms() : request.fit.terms;
    if (request.gmwm.terms.contains(noise::Term::B))
      throw UsageError("--method gmwm: B (flicker) has no GMWM process; leave it out of --terms");
    request.gmwm.uncertainty = noise::parse_gmwm_uncertainty(options.gmwm_uncertainty);
    request.gmwm.wavelet.robust = options.gmwm_robust;
  } else if (options.gmwm_uncertainty != Options{}.gmwm_uncertainty || options.gmwm_robust) {
    throw UsageError("--gmwm-uncertainty and --gmwm-robust are for --method gmwm");
  }
  if (!options.fit_range.empty()) {
    const auto colon = options.fit_range.find(':');
    if (colon == std::string::npos) throw UsageError("--fit-range '" + options.fit_range + "': expected tmin:tmax");
    const std::string low = options.fit_range.substr(0, colon), high = options.fit_range.substr(colon + 1);
    if (!low.empty()) request.fit.tau_min = parse_seconds(low);
    request.fit.raise_tau_min_when_poor = low.empty();  // a bound the user gives is kept
    if (!high.empty()) request.fit.tau_max = parse_seconds(high);
    if (request.fit.tau_min && request.fit.tau_max && *request.fit.tau_min >= *request.fit.tau_max)
      throw UsageError("--fit-range '" + options.fit_range + "': tmin must be below tmax");
    request.gmwm.tau_min = request.fit.tau_min;  // the GMWM keeps the levels in the range
    request.gmwm.tau_max = request.fit.tau_max;
  }
  if (!options.plot.empty()) (void)figure::format_for(options.plot);
  if (!options.kalibr.empty()) noise::check_rostopic(options.rostopic);
  bool allan_type = false;
  for (allan::Deviation d : deviations) allan_type = allan_type || d == allan::Deviation::adev || d == allan::Deviation::oadev;
  if (!allan_type) throw UsageError("--fit needs adev or oadev among --deviation (the IEEE 952 model is the Allan variance)");
  return request;
}

// Every poor fit is said on standard error whatever -o and --quiet; with --strict it then fails the run (exit 1),
// after the outputs are written.
inline void report_quality(const Options& options, const std::vector<std::optional<noise::ChannelNoise>>& analyses) {
  std::string poor;
  for (const auto& a : analyses)
    if (a && !a->fit.summary.good) {
      std::fprintf(stderr, "allan-variance: warning: %s: poor noise fit: reduced chi^2 %.4g (p = %.3g)\n",
                   a->channel.c_str(), a->fit.summary.reduced_chi2, a->fit.summary.p_value);
      poor += (poor.empty() ? "" : ", ") + a->channel;
    }
  if (options.strict && !poor.empty()) throw ComputationError("poor noise fit on " + poor + " (--strict)");
}

// The files --plot, --kalibr and --vins ask for.
inline noise::CurveNoiseFiles files(const Options& options) {
  return {options.plot, options.kalibr, options.vins, options.rostopic, options.accept_poor_fit};
}

}  // namespace imutk::cli::noise_fit
