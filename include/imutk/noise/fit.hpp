#pragma once
// Weighted nonlinear least-squares fit of the IEEE 952 noise model (model.hpp) to an Allan variance curve, with
// Ceres. What the fit does, so that its numbers can be judged:
//  - Residuals are taken on ln(AVAR). An AVAR estimate with edf nu is sigma^2 chi2_nu / nu, so ln of it has the exact
//    mean ln sigma^2 + psi(nu/2) + ln(2/nu) and variance psi'(nu/2) (digamma, trigamma). Each point's residual is
//    [ln(dev^2) - psi(nu/2) - ln(2/nu) - ln model(tau)] / sqrt(psi'(nu/2)): unbiased at small edf, and for large edf
//    the weight tends to the familiar var(sigma^2 estimate) = 2 sigma^4 / edf.
//  - Parameters are fitted as logarithms (ln Q, ln N, ...), which keeps them positive; bounds keep a vanishing term
//    finite (at most 1e-8 of the curve at the lower bound). A term the final fit leaves under 1e-4 of the curve at
//    every tau has vanished and is dropped even with eliminate = false (it would make the covariance singular).
//  - Start values come from a non-negative linear least-squares solve (the model is linear in Q^2, N^2, ..., and in
//    the Gauss-Markov sigma^2 for a fixed correlation time, which is scanned on a grid).
//  - Term selection (backward elimination over the candidate set): while more than one term remains, the term whose
//    removal raises chi^2 least is dropped if that rise is below max(chi2_k quantile at `keep_level`, k ln n) for a
//    term of k parameters (GM: 2, LP and power-law terms: 1; removing N removes its filter LP too): a
//    likelihood-ratio test at `keep_level` (3.84 for k = 1 at 95 %), never looser than BIC. The threshold is
//    deliberately not rescaled by a poor fit's reduced chi^2: a model that misses the curve's shape would then shed
//    every term.
//  - Real sensors (issue 10): LP (the sensor's low-pass on N), GM and GM2 describe the bent first taus and the
//    correlated bias bumps that no power-law term does. When the final fit is still poor and
//    `raise_tau_min_when_poor` is set, the lower fit bound is raised one point at a time (up to
//    `max_automatic_tau_min`) until the fit is good, but never past the point where N would leave the model (a
//    line or bump the model lacks must not cost the white noise); the bound and why are reported in the Summary.
//  - Correlation between points: points of an overlapping Allan curve share data, so their estimates are
//    correlated (for white FM the squared second differences at m and 2m correlate 1/2 pointwise: the 2m difference
//    is (d1 + 2 d2 + d3)/2 of the m differences). The fit is a generalised least squares with the correlation model
//    rho_ij = c^|log2(tau_i/tau_j)| (c = octave_correlation, default 0.5): residuals are whitened by the Cholesky
//    factor of that matrix, so chi^2, the elimination test and the covariance all count a dense tau grid as the
//    information it holds, not as independent points. c is an approximation (the true correlation depends on the
//    noise type at each tau); the calibration tests on generated logs check the resulting sigmas.
//  - Uncertainties: Ceres' covariance of the log-parameters (1 sigma), mapped by the delta method (sigma_p = p
//    sigma_ln), multiplied by max(1, reduced chi^2) when the scatter exceeds what the edf predicts.
//  - Periodic lines (issue 19): each frequency in `lines` (found in the channel's spectrum) adds a sinusoid whose
//    amplitude is fitted (model.hpp's sinusoid_variance; the frequency stays the spectrum's: the Allan variance of a
//    sinusoid oscillates in f, so it cannot locate one); a line is dropped or vanishes like a term of one parameter.
//  - Overlapping terms (issue 19): every term set solved is weighed (fit_average.hpp); kept terms' sigmas include
//    the spread of the candidate sets, and a term whose inclusion is uncertain is said so (terms_uncertain).
//  - Problems are reported in the Summary, never hidden: too few points, non-convergence, a covariance that cannot be
//    computed, a term whose sigma exceeds its value, a poor reduced chi^2.
#include <optional>
#include <string>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/noise/model.hpp"

namespace imutk::noise {

struct FitOptions {
  std::optional<double> tau_min, tau_max;  // fit range [s] (inclusive); default: the whole curve
  TermSet terms = TermSet::power_law();     // terms to try
  std::vector<double> lines;                // frequencies [Hz] of periodic lines (spectrum.hpp): a sinusoid each
  bool eliminate = true;                    // drop terms the data does not support (rule above)
  double keep_level = 0.95;                 // likelihood-ratio test level for keeping a term
  bool scale_by_reduced_chi2 = true;        // covariance *= max(1, reduced chi^2)
  double octave_correlation = 0.5;          // correlation of the estimates at taus an octave apart (see above)
  int max_iterations = 200;                 // Ceres iterations per fit
  bool raise_tau_min_when_poor = false;     // automatic lower fit bound (see above)
  double max_automatic_tau_min = 1.0;       // [s]: never drop points beyond this
  double poor_p_value = 1e-3;               // a fit whose chi^2 p-value is below this is "poor"

  // What the command uses by default: every term real sensors need and the automatic lower bound.
  static FitOptions real_sensor();
};

enum class DropReason { not_supported, vanished };

struct DroppedTerm {
  Term term;
  DropReason why = DropReason::not_supported;
  std::string reason;  // readable, with the numbers
};

// A spectral line (FitOptions::lines) the fit did not keep.
struct DroppedLine {
  double frequency = 0.0;  // [Hz]
  DropReason why = DropReason::not_supported;
  std::string reason;
};

// One candidate term set of the model average (fit_average.hpp) and its weight.
struct CandidateModel {
  TermSet terms;
  std::vector<double> lines;  // its sinusoids' frequencies [Hz]
  double chi2 = 0.0;
  int parameters = 0;
  double weight = 0.0;
};

// How strongly the data ask for a term tried: the summed weight of the candidates that have it. A term the
// selected model lacks whose inclusion is at least 0.05 is unresolved, with the interval [0, upper].
struct TermInclusion {
  Term term = Term::Q;
  double weight = 0.0;
  bool in_model = false;
  std::optional<double> upper;  // unresolved terms: the largest value + 2 sigma among the candidates that have it
  std::string reason;           // unresolved terms: why the selection left it out (it is then not in `dropped`)
};

struct FitSummary {
  bool converged = false;          // the final Ceres solve reported convergence
  int iterations = 0;              // of the final solve
  int solves = 0;                  // Ceres solves in all (the elimination refits)
  std::string termination;         // Ceres' termination message of the final solve
  int points = 0;                  // points in the fit range
  int parameters = 0;              // of the final model
  double chi2 = 0.0;               // sum of squared weighted residuals of the final model
  double reduced_chi2 = 0.0;       // chi2 / (points - parameters); 0 when there are no degrees of freedom
  double covariance_scale = 1.0;   // the factor applied to Ceres' covariance (see above)
  double p_value = 1.0;            // of chi^2 on points - parameters degrees of freedom; 1 when there are none
  bool good = true;                // p_value >= poor_p_value: the model describes the curve
  TermSet terms_tried;             // the candidate set (FitOptions::terms)
  std::optional<double> tau_min;   // the lower fit bound used, when the automatic rule raised it
  std::string tau_min_reason;      // why (empty when it was not raised)
  std::vector<DroppedTerm> dropped;  // terms of terms_tried that the final model lacks, and why (unresolved ones: in
                                     // `inclusion`, one label per term)
  std::vector<DroppedLine> dropped_lines;  // lines of FitOptions::lines that the final model lacks
  std::vector<CandidateModel> candidates;  // the model average's term sets of weight >= 1e-3, heaviest first
  std::vector<TermInclusion> inclusion;    // per term tried
  bool terms_uncertain = false;            // some term's inclusion lies between 0.05 and 0.95
  std::vector<std::string> warnings;
};

struct FitResult {
  NoiseModel model;  // present terms with value, 1-sigma and native units; dropped terms are std::nullopt
  FitSummary summary;
};

// Fits the model to an ADEV or OADEV curve computed with bounds (each point's edf is the weight).
// Throws UsageError for another deviation, an empty term set or an empty fit range; InputError when the curve has no
// usable points (dev > 0, edf > 0). A fit that runs but is poor returns normally with warnings in its summary.
FitResult fit(const allan::AllanCurve& curve, const FitOptions& options = {});

}  // namespace imutk::noise
