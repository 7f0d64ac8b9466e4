#include "imutk/noise/model.hpp"

#include <bit>
#include <cctype>
#include <cmath>
#include <numbers>

#include "imutk/core/error.hpp"

namespace imutk::noise {

int TermSet::size() const { return std::popcount(bits_); }

std::string_view to_string(Term term) {
  switch (term) {
    case Term::Q: return "Q";
    case Term::N: return "N";
    case Term::B: return "B";
    case Term::K: return "K";
    case Term::R: return "R";
    case Term::GM: return "GM";
    case Term::GM2: return "GM2";
    case Term::LP: return "LP";
  }
  return "?";
}

TermSet parse_terms(std::string_view text) {
  TermSet terms = TermSet::none();
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    std::string name;
    for (char c : text.substr(start, end - start))
      if (!std::isspace(static_cast<unsigned char>(c))) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    bool known = false;
    for (Term term : all_terms)
      if (name == to_string(term)) {
        terms.insert(term);
        known = true;
      }
    if (!known) throw UsageError("unknown noise term '" + name + "' (expected a list of Q, N, B, K, R, GM, GM2, LP)");
    start = end + 1;
  }
  if (terms.contains(Term::LP) && !terms.contains(Term::N))
    throw UsageError("noise term LP (the sensor's low-pass filter) shapes the white noise N: it needs N");
  return terms;
}

std::string to_string(TermSet terms) {
  std::string text;
  for (Term term : all_terms)
    if (terms.contains(term)) {
      if (!text.empty()) text += ',';
      text += to_string(term);
    }
  return text;
}

std::string native_units(Term term, const std::string& u) {
  switch (term) {
    case Term::Q: return u + "*s";
    case Term::N: return u + "*sqrt(s)";
    case Term::B: return u;
    case Term::K: return u + "/sqrt(s)";
    case Term::R: return u + "/s";
    case Term::GM:
    case Term::GM2: return u;
    case Term::LP: return "Hz";
  }
  return u;
}

// The IEEE 952 Annex C coefficients of each power-law term's Allan variance.
double term_variance(Term term, double value, double tau, double gm_tau) {
  const double v2 = value * value;
  switch (term) {
    case Term::Q: return 3.0 * v2 / (tau * tau);
    case Term::N: return v2 / tau;
    case Term::B: return bias_instability_avar_per_b2 * v2;
    case Term::K: return v2 * tau / 3.0;
    case Term::R: return v2 * tau * tau / 2.0;
    case Term::GM:
    case Term::GM2:
      if (!(gm_tau > 0.0)) throw UsageError("Gauss-Markov correlation time must be positive");
      return v2 * gauss_markov_shape(tau / gm_tau);
    case Term::LP: throw UsageError("the low-pass term LP has no variance of its own: it shapes N");
  }
  return 0.0;
}

double low_pass_time_constant(const LowPass& filter) { return 1.0 / (2.0 * std::numbers::pi * filter.bandwidth.value); }

double allan_variance(const NoiseModel& model, double tau) {
  double sum = 0.0;
  if (model.Q) sum += term_variance(Term::Q, model.Q->value, tau);
  if (model.N && model.low_pass)
    sum += filtered_white_variance(model.N->value, low_pass_time_constant(*model.low_pass), tau,
                                   model.low_pass->sample_interval);
  else if (model.N)
    sum += term_variance(Term::N, model.N->value, tau);
  if (model.B) sum += term_variance(Term::B, model.B->value, tau);
  if (model.K) sum += term_variance(Term::K, model.K->value, tau);
  if (model.R) sum += term_variance(Term::R, model.R->value, tau);
  if (model.gauss_markov)
    sum += term_variance(Term::GM, model.gauss_markov->sigma.value, tau, model.gauss_markov->correlation_time.value);
  if (model.gauss_markov2)
    sum += term_variance(Term::GM2, model.gauss_markov2->sigma.value, tau, model.gauss_markov2->correlation_time.value);
  for (const Sinusoid& line : model.sinusoids)
    sum += sinusoid_variance(line.amplitude.value * line.amplitude.value, line.frequency, tau, line.sample_interval);
  return sum;
}

}  // namespace imutk::noise
