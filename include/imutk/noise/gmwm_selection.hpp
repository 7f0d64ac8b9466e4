#pragma once
// Model selection for the GMWM by the Wavelet Variance Information Criterion that Guerrier and co-authors proposed
// with the GMWM (as issue 20 asks; the derivation here is the AIC argument on the GMWM objective): the expected
// prediction error of a candidate's
// wavelet variance, estimated as the GMWM objective plus the optimism 2 tr(Omega Cov(nu_hat, nu(theta_hat))). With
// the efficient Omega = V^-1 the optimism is 2 p (p the candidate's parameters; the trace of the projection
// D (D' V^-1 D)^-1 D' V^-1), so WVIC = objective + 2 p, an AIC on the wavelet moments. Every candidate is weighed
// with the same Omega, that of the largest candidate's fit (so that objectives are comparable); the selected model
// is then refitted with Omega from itself, the two-step estimator of gmwm.hpp, and reported.
// Candidates: every subset of the requested power-law processes (Q, N, K, R; LP as an option of N) with 0 to the
// requested number of AR(1) processes (GM, GM2, GM3).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "imutk/allan/wavelet_variance.hpp"
#include "imutk/core/progress.hpp"
#include "imutk/noise/fit.hpp"
#include "imutk/noise/gmwm.hpp"
#include "imutk/noise/gmwm_bootstrap.hpp"
#include "imutk/noise/gmwm_trust.hpp"

namespace imutk::noise {

// Which sigmas the selected model carries: the asymptotic ones (gmwm.hpp), the parametric bootstrap's
// (gmwm_bootstrap.hpp), or (automatic) the asymptotic ones where gmwm_trust.hpp's diagnostic trusts them and the
// bootstrap's where it does not, as long as the bootstrap's cost, replicates x samples, stays within
// bootstrap_budget_samples (beyond it the asymptotic sigmas stay, with a warning naming the parameters the
// diagnostic does not trust). The coverage study (test/noise/gmwm_bootstrap_study_test.cpp, README) measures it.
enum class GmwmUncertainty { automatic, asymptotic, bootstrap };
[[nodiscard]] GmwmUncertainty parse_gmwm_uncertainty(const std::string& name);  // UsageError for another name

struct GmwmSelectionOptions {
  TermSet terms;                // the largest model (default gmwm_terms(): Q, N, K, R, GM, GM2, GM3, LP)
  bool select = true;           // false: fit `terms` as they are
  double poor_p_value = 1e-3;   // a fit whose chi^2 p-value is below this is "poor"
  // A poor fit is redone without its first level, one at a time while the next first scale is at most
  // max_automatic_tau_min [s] (the sensor's filters shape the shortest scales), and the better one kept; reported as
  // the summary's tau_min and tau_min_reason.
  bool raise_first_level_when_poor = true;
  double max_automatic_tau_min = 1.0;
  // The fit range: only levels with tau_min <= tau <= tau_max [s] (a given tau_min is kept: no automatic raise).
  std::optional<double> tau_min, tau_max;
  GmwmUncertainty uncertainty = GmwmUncertainty::automatic;
  GmwmTrustOptions trust;
  double bootstrap_budget_samples = 1e8;  // below it: 100 replicates of 10^6 samples are about 40 s on 2 cores
  GmwmBootstrapOptions bootstrap;
  allan::WaveletVarianceOptions wavelet;
  GmwmOptions estimate;  // its terms are set per candidate; its lines are in every candidate
  GmwmSelectionOptions();
};

struct GmwmCandidate {
  TermSet terms;
  int parameters = 0;
  double objective = 0.0;
  double wvic = 0.0;
  bool converged = false;
};

struct GmwmSelection {
  allan::WaveletVariance wavelet;          // nu_hat with its bounds
  GmwmFit selected;                        // refitted with its own Omega
  std::vector<GmwmCandidate> candidates;   // ascending WVIC (the selected first); one entry with select = false
  FitResult result;                        // the same model as fit.hpp's result (tables, JSON, Kalibr...)
  GmwmWeights weights;                     // Omega of the selected fit (the bootstrap's)
  std::optional<GmwmBootstrap> bootstrap;  // set when the sigmas are the bootstrap's
  GmwmTrust trust;                         // the diagnostic of the asymptotic sigmas (computed in every mode)
};

// Wavelet variance, candidates, selection and uncertainty of one rate channel (`samples` at `rate_hz`, with the
// gaps `breaks` as haar_wavelet_variance's). Throws as haar_wavelet_variance, gmwm_estimate and gmwm_bootstrap;
// InputError when no candidate can be fitted to so few levels (in the fit range).
[[nodiscard]] GmwmSelection gmwm_select(std::span<const double> samples, double rate_hz, const std::string& channel,
                                        const std::string& units, const GmwmSelectionOptions& options = {},
                                        const ProgressCallback& progress = {},
                                        std::span<const std::size_t> breaks = {});

}  // namespace imutk::noise
