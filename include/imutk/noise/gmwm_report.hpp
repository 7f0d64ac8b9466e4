#pragma once
// The GMWM's own part of allan-variance --fit --method gmwm outputs: the "gmwm" object of the fit JSON, its lines in
// the table and the wavelet-variance figure (the model's terms themselves go through the Allan fit's outputs).
//   "gmwm": {"criterion": "WVIC", "levels": [{"level", "tau", "variance", "lo", "hi", "edf", "fitted"}],
//            "candidates": [{"terms", "wvic", "objective", "parameters", "converged"}] (ascending WVIC),
//            "processes": {"N": [nu^2 per level], ...},
//            "uncertainty": {"method": "asymptotic" | "bootstrap", "asymptotic_trusted",
//                            "diagnostic": [{"term", "parameter", "relative_sigma", "coefficients", "trusted"}],
//                            with the bootstrap "replicates", "failed", "seed",
//                            "parameters": [{"term", "parameter", "asymptotic", "bootstrap", "replicates",
//                                            "at_limit", "one_sided", "bound"}]}}
//   "at_limit": the replicates that ended on a limit of the fit's range; "one_sided" and "bound": null for a
//   two-sided interval, else "upper" and value >= bound, or "lower" and value <= bound (gmwm_bootstrap.hpp).
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/figure/figure.hpp"
#include "imutk/noise/gmwm_selection.hpp"

namespace imutk::noise {

// The keys of each object of "gmwm" (core/key_table.hpp): to_json builds each object from its table and
// read_fit_file (fit_file.cpp) accepts exactly the table.
namespace gmwm_keys {
using namespace std::string_view_literals;
inline constexpr std::array gmwm{"criterion"sv, "levels"sv, "candidates"sv, "processes"sv, "uncertainty"sv};
inline constexpr std::array level{"level"sv, "tau"sv, "variance"sv, "lo"sv, "hi"sv, "edf"sv, "fitted"sv};
inline constexpr std::array candidate{"terms"sv, "wvic"sv, "objective"sv, "parameters"sv, "converged"sv};
inline constexpr std::array uncertainty{"method"sv, "asymptotic_trusted"sv, "diagnostic"sv, "replicates"sv, "failed"sv,
                                        "seed"sv,   "parameters"sv};
inline constexpr std::array diagnostic{"term"sv, "parameter"sv, "relative_sigma"sv, "coefficients"sv, "trusted"sv};
inline constexpr std::array parameter{"term"sv,       "parameter"sv, "asymptotic"sv, "bootstrap"sv,
                                      "replicates"sv, "at_limit"sv,  "one_sided"sv,  "bound"sv};
}  // namespace gmwm_keys

[[nodiscard]] nlohmann::json to_json(const GmwmSelection& selection);

// "  GMWM: N,K,GM selected by WVIC ... among 95 candidates; next ..." (ends in a newline).
[[nodiscard]] std::string gmwm_lines(const GmwmSelection& selection);

// One panel per channel: the Haar wavelet variance with its bounds, the fitted model and each process separately.
[[nodiscard]] figure::Figure wavelet_variance_figure(const std::vector<std::string>& channels,
                                                     const std::vector<const GmwmSelection*>& selections);

}  // namespace imutk::noise
