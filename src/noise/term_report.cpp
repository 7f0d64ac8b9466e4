#include "imutk/noise/term_report.hpp"

#include <algorithm>

namespace imutk::noise {

const Estimate* term_estimate(const NoiseModel& model, Term term, std::size_t parameter) {
  const auto found = model.terms.find(term);
  if (found == model.terms.end() || parameter >= found->second.size()) return nullptr;
  return &found->second[parameter];
}

Estimate* term_estimate(NoiseModel& model, Term term, std::size_t parameter) {
  const auto found = model.terms.find(term);
  if (found == model.terms.end() || parameter >= found->second.size()) return nullptr;
  return &found->second[parameter];
}

std::size_t parameter_count(Term term) { return info(term).parameters.size(); }

std::optional<ReportedValue> reported_value(const ChannelNoise& noise, Term term, std::size_t parameter) {
  if (const Estimate* e = term_estimate(noise.fit.model, term, parameter)) {
    if (e->limit != RangeLimit::none) return ReportedValue{TermStatus::at_limit, e->value, e->value, e->value};
    return ReportedValue{TermStatus::kept, e->value, std::max(0.0, e->value - 2.0 * e->sigma), e->value + 2.0 * e->sigma};
  }
  if (parameter != 0) return std::nullopt;
  for (const TermInclusion& t : noise.fit.summary.inclusion)
    if (t.term == term && t.upper) return ReportedValue{TermStatus::unresolved, *t.upper, 0.0, *t.upper};
  if (const auto bound = noise.upper_bounds.find(term); bound != noise.upper_bounds.end())
    return ReportedValue{TermStatus::bounded, bound->second.value, 0.0, bound->second.value};
  return std::nullopt;
}

}  // namespace imutk::noise
