#pragma once
// The Generalized Method of Wavelet Moments (S. Guerrier, J. Skaloud, Y. Stebler and M.-P. Victoria-Feser,
// "Wavelet-variance-based estimation for composite stochastic processes", JASA 108 (2013) 1021-1030) for one model,
// a sum of the processes of gmwm_process.hpp:
//   theta_hat = argmin (nu_hat - nu(theta))' Omega (nu_hat - nu(theta)),
// nu_hat the Haar wavelet variance (allan/wavelet_variance.hpp), nu(theta) the model's exact one, solved with Ceres
// on theta = ln of the parameters (positive by construction). Omega = V^-1, V the estimator's covariance; as the
// residuals are whitened by V's Cholesky factor the objective is chi^2 with levels - parameters degrees of freedom
// when the model holds.
//  - V: first the diagonal 2 nu_hat^4 / eta (the chi-square bounds' own variance), then the Gaussian asymptotic
//    covariance (wavelet_variance.hpp) of the model fitted with it, full across levels: the paper's two-step
//    efficient estimator (any positive definite Omega is consistent; V^-1 is the efficient one).
//  - Sinusoids (a line of the spectrum, its frequency fixed, its amplitude fitted) have no variance of their own, as
//    a drift: V holds the random processes only and leaves out the cross term 2 mean(W_sin W_noise) by which a line
//    adds to the scatter of nu_hat (about 4 nu_sin S_noise,j(f) / M_j); the bootstrap simulates it.
//  - Uncertainty: the asymptotic covariance of the efficient GMWM, (D' V^-1 D)^-1 with D = d nu / d theta (Ceres'
//    covariance of the whitened problem), mapped by the delta method (sigma_p = p sigma_ln), times max(1, reduced
//    chi^2) when the wavelet variance scatters more than V says. The simulation study (test/noise/gmwm_study_test.cpp,
//    bench/gmwm_study.cpp) measures its coverage.
//  - Start values: the model is linear in each process's variance for fixed correlation times, so a non-negative
//    least-squares fit of the power-law terms and a dictionary of AR(1) processes (two correlation times per octave)
//    finds where the AR(1) processes sit; the k strongest groups start the k AR(1) terms (a second start spreads them
//    evenly) and the better solution is kept.
//  - Identifiability: a correlation time lies within [20 tau0, 2 tau_last]; shorter ones are LP's (the low-passed N
//    is the same AR(1)), whose time constant lies within [tau0/20, 20 tau0]. AR(1) terms are named GM, GM2, GM3 by
//    increasing correlation time.
//    A parameter that ends on a limit of its range (a correlation time at 2 tau_last: the log is too short to place
//    it) is reported as that limit (Estimate::limit) without sigma, and the covariance of the others is taken with
//    it held there (bounded_solve.hpp; the Allan fit marks its limits the same way).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "imutk/allan/wavelet_variance.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

// Omega's square root: the whitening matrix W (lower triangular, levels x levels, row-major) with W' W = V^-1.
struct GmwmWeights {
  std::vector<double> whitening;
  std::size_t levels = 0;
};

// W from the diagonal variance 2 nu_hat^4 / eta of each level.
[[nodiscard]] GmwmWeights diagonal_weights(const allan::WaveletVariance& wv);
// W from the Gaussian asymptotic covariance of the wavelet variance under `model`. A drift R counts (a heuristic; the
// README derives what an exact ramp would add and why it is not used) as the random
// walk of the same wavelet variance at the last level: a deterministic ramp would leave the long levels with no
// variance of their own, overweight them, and so prefer a drift to a random walk there. Throws ComputationError when
// the covariance is not positive definite.
[[nodiscard]] GmwmWeights model_weights(const allan::WaveletVariance& wv, const NoiseModel& model);

struct GmwmOptions {
  TermSet terms;             // the model's processes (gmwm_terms() subset; LP needs N)
  std::vector<double> lines;  // a sinusoid (gmwm_process.hpp) at each of these frequencies [Hz], its amplitude fitted
  int max_iterations = 200;  // Ceres iterations per solve
  bool scale_by_reduced_chi2 = true;  // covariance *= max(1, reduced chi^2)
  bool covariance = true;    // false: no sigmas (the selection's candidates need none)
};

struct GmwmFit {
  NoiseModel model;               // the terms of options.terms that did not vanish, value +- 1 sigma (channel's units)
  std::vector<Term> vanished;     // terms whose amplitude ended on its lower bound (1e-8 of nu_hat): left out
  double objective = 0.0;         // the whitened sum of squares (chi^2 when the model holds)
  int levels = 0, parameters = 0;
  bool converged = false;
  int iterations = 0;
  std::string termination;        // Ceres' message of the kept solve
  bool covariance_ok = false;     // false: sigmas are 0, the covariance was singular
  double covariance_scale = 1.0;
  std::vector<double> fitted;     // the model's wavelet variance per level
  // Per parameter of `model` (same terms and order): the independent wavelet coefficients that carry its information
  // (the eta of the levels, weighted by each level's share of its Fisher information; 0 without a covariance or on a
  // limit). gmwm_selection.hpp's automatic uncertainty trusts the asymptotic sigma only where this is large.
  std::map<Term, std::vector<double>> coefficients;
  std::vector<double> line_coefficients;  // the same for each sinusoid's amplitude (model.sinusoids' order)
};

// Fits one model with the given weights; `channel` and `units` name the result. Throws UsageError for an empty or
// non-GMWM term set, InputError when there are fewer levels than parameters + 1.
[[nodiscard]] GmwmFit gmwm_estimate(const allan::WaveletVariance& wv, const GmwmOptions& options,
                                    const GmwmWeights& weights, const std::string& channel = "",
                                    const std::string& units = "");

}  // namespace imutk::noise
