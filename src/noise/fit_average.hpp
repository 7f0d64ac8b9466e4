#pragma once
// Issue 19: honest uncertainties when terms trade off (flicker, Gauss-Markov, random walk with a long correlation
// time). Every term set the selection solved is a candidate; its weight is exp(-BIC/2) normalised, with chi^2
// divided by the overdispersion c = max(1, reduced chi^2 of the largest candidate) (Burnham & Anderson, Model
// Selection and Multimodel Inference, 2nd ed. 2002, secs. 4.2-4.3 and 6.2: QAIC-style weights; BIC because the
// selection is never looser than BIC). The selected model keeps its values; each kept term's sigma grows by the
// spread of the candidates around it,
//   sigma^2 = sigma_selected^2 + sum_i w_i (v_i - v_selected)^2      (v_i = 0 where candidate i lacks the term)
// (Buckland, Burnham & Augustin, Biometrics 53, 1997: the unconditional variance), a correlation time or filter
// bandwidth the same way over the candidates that have the term, a sinusoid's amplitude as a term's (0 in candidates
// without that line). A term's inclusion weight is the sum of the
// weights of the candidates that have it; between 0.05 and 0.95 the choice is uncertain and said so, and a term
// the selected model lacks is then "unresolved" with the interval [0, largest v_i + 2 sigma_i] of the candidates
// that have it.
#include <string>
#include <vector>

#include "imutk/noise/fit.hpp"

namespace imutk::noise::detail {

struct WeightedModel {
  NoiseModel model;   // the candidate's fit, sigmas scaled by its own max(1, reduced chi^2)
  TermSet terms;      // canonical: a single Gauss-Markov process is GM
  std::vector<double> lines;
  double weight = 0.0;
  double chi2 = 0.0;
  int parameters = 0;
};

// Applies the average to the selected model and writes the candidates, inclusion weights, unresolved terms and
// the warning into the summary. `models` holds the candidates of non-negligible weight (renormalised or not).
void apply_model_average(const std::vector<WeightedModel>& models, const TermSet& tried, NoiseModel& selected,
                         FitSummary& summary);

}  // namespace imutk::noise::detail
