#pragma once
// What a channel's analysis states about one term, in one form for every reader (the coverage study, the table):
// a kept term's value with its 2-sigma interval, an unresolved term's interval, or a dropped term's upper bound.
#include <cstddef>
#include <optional>

#include "imutk/noise/analysis.hpp"

namespace imutk::noise {

// at_limit: kept, but the parameter ended on a limit of the fit's range (Estimate::limit), so no interval is stated.
enum class TermStatus { kept, unresolved, bounded, at_limit };

struct ReportedValue {
  TermStatus status = TermStatus::kept;
  double value = 0.0;  // the estimate (a bound: the bound itself)
  double lo = 0.0, hi = 0.0;  // the interval the output states: value -+ 2 sigma, the unresolved interval, [0, bound]
                              // (at_limit: lo = hi = the limit)
};

// A term's fitted parameter in the model (parameter 1: a Gauss-Markov correlation time; LP: its bandwidth);
// nullptr when the model lacks it.
[[nodiscard]] const Estimate* term_estimate(const NoiseModel& model, Term term, std::size_t parameter = 0);
[[nodiscard]] Estimate* term_estimate(NoiseModel& model, Term term, std::size_t parameter = 0);
[[nodiscard]] std::size_t parameter_count(Term term);  // GM, GM2: 2; the others 1

// `parameter` 1 is a Gauss-Markov term's correlation time; LP's parameter is its bandwidth. nullopt when the
// output says nothing about the term.
[[nodiscard]] std::optional<ReportedValue> reported_value(const ChannelNoise& noise, Term term,
                                                          std::size_t parameter = 0);

}  // namespace imutk::noise
