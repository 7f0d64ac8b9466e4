#include "imutk/noise/model.hpp"

#include <numbers>

#include "imutk/core/error.hpp"

namespace imutk::noise {

std::optional<Estimate> NoiseModel::get(Term term, std::size_t parameter) const {
  const auto found = terms.find(term);
  if (found == terms.end() || parameter >= found->second.size()) return std::nullopt;
  return found->second[parameter];
}

void NoiseModel::set(Term term, std::vector<Estimate> parameters) {
  if (parameters.size() != info(term).parameters.size())
    throw UsageError("noise term " + std::string(to_string(term)) + " has " +
                     std::to_string(info(term).parameters.size()) + " parameters, not " +
                     std::to_string(parameters.size()));
  terms[term] = std::move(parameters);
}

double term_variance(Term term, double value, double tau, double second) {
  const TermInfo& entry = info(term);
  if (!entry.variance)
    throw UsageError("the term " + std::string(entry.name) + " (" + std::string(entry.description) +
                     ") has no variance of its own: it shapes " + std::string(to_string(*entry.shapes)));
  const double values[2] = {value, second};
  return entry.variance(values, tau, {});
}

double filter_time_constant(double bandwidth_hz) { return 1.0 / (2.0 * std::numbers::pi * bandwidth_hz); }

VarianceContext variance_context(const NoiseModel& model) {
  VarianceContext context{model.sample_interval, std::nullopt};
  for (const auto& [term, parameters] : model.terms)
    if (info(term).shapes && model.has(*info(term).shapes)) context.filter_time = filter_time_constant(parameters[0].value);
  return context;
}

double allan_variance(const NoiseModel& model, double tau) {
  const VarianceContext context = variance_context(model);
  double sum = 0.0;
  std::vector<double> values;
  for (const auto& [term, parameters] : model.terms) {
    const TermInfo& entry = info(term);
    if (!entry.variance) continue;
    values.clear();
    for (const Estimate& p : parameters) values.push_back(p.value);
    sum += entry.variance(values.data(), tau, context);
  }
  for (const Sinusoid& line : model.sinusoids)
    sum += sinusoid_variance(line.amplitude.value * line.amplitude.value, line.frequency, tau, line.sample_interval);
  return sum;
}

}  // namespace imutk::noise
