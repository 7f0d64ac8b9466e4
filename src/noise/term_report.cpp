#include "imutk/noise/term_report.hpp"

#include <algorithm>

namespace imutk::noise {
Estimate* term_estimate(NoiseModel& m, Term term, std::size_t parameter) {
  const auto opt = [](std::optional<Estimate>& e) { return e ? &*e : nullptr; };
  const auto gm = [&](std::optional<GaussMarkov>& g) -> Estimate* {
    if (!g) return nullptr;
    return parameter == 1 ? &g->correlation_time : &g->sigma;
  };
  switch (term) {
    case Term::Q: return opt(m.Q);
    case Term::N: return opt(m.N);
    case Term::B: return opt(m.B);
    case Term::K: return opt(m.K);
    case Term::R: return opt(m.R);
    case Term::GM: return gm(m.gauss_markov);
    case Term::GM2: return gm(m.gauss_markov2);
    case Term::LP: return m.low_pass ? &m.low_pass->bandwidth : nullptr;
  }
  return nullptr;
}

const Estimate* term_estimate(const NoiseModel& model, Term term, std::size_t parameter) {
  return term_estimate(const_cast<NoiseModel&>(model), term, parameter);
}

std::size_t parameter_count(Term term) { return term == Term::GM || term == Term::GM2 ? 2 : 1; }

std::optional<ReportedValue> reported_value(const ChannelNoise& noise, Term term, std::size_t parameter) {
  if (const Estimate* e = term_estimate(noise.fit.model, term, parameter))
    return ReportedValue{TermStatus::kept, e->value, std::max(0.0, e->value - 2.0 * e->sigma), e->value + 2.0 * e->sigma};
  for (const TermInclusion& t : noise.fit.summary.inclusion)
    if (t.term == term && t.upper && parameter == 0) return ReportedValue{TermStatus::unresolved, *t.upper, 0.0, *t.upper};
  const std::optional<UpperBound>& bound =
      term == Term::N   ? noise.N_upper_bound
      : term == Term::K ? noise.K_upper_bound
      : term == Term::B ? noise.B_upper_bound
                        : std::nullopt;
  if (bound && parameter == 0) return ReportedValue{TermStatus::bounded, bound->value, 0.0, bound->value};
  return std::nullopt;
}

}  // namespace imutk::noise
