#include "fit_average.hpp"

#include <algorithm>
#include <cmath>

#include "imutk/core/number_format.hpp"
#include "imutk/noise/term_report.hpp"

namespace imutk::noise::detail {
namespace {

constexpr double uncertain_low = 0.05, uncertain_high = 0.95;

// The spread of the candidates' values of one parameter around the selected one: sum_i w_i (v_i - v)^2 over all
// candidates (absent: 0) for an amplitude, over the candidates that have it (renormalised) otherwise.
double spread(const std::vector<WeightedModel>& models, Term term, std::size_t parameter, double selected) {
  const bool amplitude = parameter == 0 && info(term).role != FitRole::filter;
  double sum = 0.0, weight = 0.0;
  for (const WeightedModel& m : models) {
    const Estimate* e = term_estimate(m.model, term, parameter);
    if (!e && !amplitude) continue;
    const double v = e ? e->value : 0.0;
    sum += m.weight * (v - selected) * (v - selected);
    weight += m.weight;
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

// The same for the amplitude of the selected sinusoid at `frequency` (0 in candidates without that line).
double line_spread(const std::vector<WeightedModel>& models, double frequency, double selected) {
  double sum = 0.0, weight = 0.0;
  for (const WeightedModel& m : models) {
    const auto line = std::find_if(m.model.sinusoids.begin(), m.model.sinusoids.end(),
                                   [&](const Sinusoid& s) { return s.frequency == frequency; });
    const double v = line != m.model.sinusoids.end() ? line->amplitude.value : 0.0;
    sum += m.weight * (v - selected) * (v - selected);
    weight += m.weight;
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

}  // namespace

void apply_model_average(const std::vector<WeightedModel>& models, const TermSet& tried, NoiseModel& selected,
                         FitSummary& summary) {
  double total = 0.0;
  for (const WeightedModel& m : models) total += m.weight;
  if (!(total > 0.0)) return;
  std::vector<WeightedModel> normalised = models;
  for (WeightedModel& m : normalised) m.weight /= total;
  std::sort(normalised.begin(), normalised.end(),
            [](const WeightedModel& a, const WeightedModel& b) { return a.weight > b.weight; });
  for (const WeightedModel& m : normalised) summary.candidates.push_back({m.terms, m.lines, m.chi2, m.parameters, m.weight});

  std::string uncertain;
  for (const TermInfo& entry : term_table()) {
    const Term term = entry.id;
    if (!tried.contains(term)) continue;
    TermInclusion inclusion{term, 0.0, term_estimate(selected, term) != nullptr, std::nullopt};
    double upper = 0.0;
    for (const WeightedModel& m : normalised)
      if (const Estimate* e = term_estimate(m.model, term)) {
        inclusion.weight += m.weight;
        upper = std::max(upper, e->value + 2.0 * e->sigma);
      }
    for (std::size_t p = 0; p < parameter_count(term) && inclusion.in_model; ++p) {
      Estimate& e = *term_estimate(selected, term, p);
      if (e.limit != RangeLimit::none) continue;  // a limit stays a limit, without sigma
      e.sigma = std::sqrt(e.sigma * e.sigma + spread(normalised, term, p, e.value));
    }
    if (!inclusion.in_model && inclusion.weight >= uncertain_low && entry.role != FitRole::filter) {
      inclusion.upper = upper;
      // One label per term: an unresolved term is not also "dropped".
      const auto at = std::find_if(summary.dropped.begin(), summary.dropped.end(),
                                   [&](const DroppedTerm& d) { return d.term == term; });
      if (at != summary.dropped.end()) {
        inclusion.reason = at->reason;
        summary.dropped.erase(at);
      }
    }
    if (inclusion.weight > uncertain_low && inclusion.weight < uncertain_high) {
      summary.terms_uncertain = true;
      uncertain += (uncertain.empty() ? "" : ", ") + std::string(to_string(term)) + " " +
                   format_number(inclusion.weight, digits::ratio) + (inclusion.in_model ? " (kept)" : " (unresolved)");
    }
    summary.inclusion.push_back(inclusion);
  }
  // A line's amplitude is averaged as a term's (its frequency is the spectrum's in every candidate).
  for (Sinusoid& line : selected.sinusoids)
    line.amplitude.sigma = std::sqrt(line.amplitude.sigma * line.amplitude.sigma +
                                     line_spread(normalised, line.frequency, line.amplitude.value));
  if (summary.terms_uncertain)
    summary.warnings.push_back("the choice of terms is uncertain (inclusion weights: " + uncertain +
                               "); the sigmas include the spread of the candidate term sets");
}

}  // namespace imutk::noise::detail
