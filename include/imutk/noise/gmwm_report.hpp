#pragma once
// The GMWM's own part of allan-variance --fit --method gmwm outputs: the "gmwm" object of the fit JSON, its lines in
// the table and the wavelet-variance figure (the model's terms themselves go through the Allan fit's outputs).
//   "gmwm": {"criterion": "WVIC", "levels": [{"level", "tau", "variance", "lo", "hi", "edf", "fitted"}],
//            "candidates": [{"terms", "wvic", "objective", "parameters", "converged"}] (ascending WVIC),
//            "processes": {"N": [nu^2 per level], ...},
//            "uncertainty": {"method": "asymptotic" | "bootstrap", with the bootstrap "replicates", "failed", "seed",
//                            "parameters": [{"term", "parameter", "asymptotic", "bootstrap", "replicates"}]}}
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "imutk/figure/figure.hpp"
#include "imutk/noise/gmwm_selection.hpp"

namespace imutk::noise {

[[nodiscard]] nlohmann::json to_json(const GmwmSelection& selection);

// "  GMWM: N,K,GM selected by WVIC ... among 95 candidates; next ..." (ends in a newline).
[[nodiscard]] std::string gmwm_lines(const GmwmSelection& selection);

// One panel per channel: the Haar wavelet variance with its bounds, the fitted model and each process separately.
[[nodiscard]] figure::Figure wavelet_variance_figure(const std::vector<std::string>& channels,
                                                     const std::vector<const GmwmSelection*>& selections);

}  // namespace imutk::noise
