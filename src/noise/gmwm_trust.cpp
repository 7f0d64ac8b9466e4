#include "imutk/noise/gmwm_trust.hpp"

#include "imutk/core/number_format.hpp"

namespace imutk::noise {

std::string gmwm_parameter_name(const NoiseModel& model, Term term, std::size_t parameter, int line) {
  if (line >= 0)
    return std::string(sinusoid_term_name) + " " +
           format_number(model.sinusoids.at(static_cast<std::size_t>(line)).frequency, digits::measured) + " Hz";
  std::string name(to_string(term));  // appended, not "a" + b: GCC 12's -Wrestrict misreads that
  if (info(term).parameters.size() > 1) name.append(" ").append(info(term).parameters[parameter].label);
  return name;
}

GmwmTrust asymptotic_trust(const GmwmFit& fit, const GmwmTrustOptions& options) {
  GmwmTrust out;
  out.trusted = fit.covariance_ok;
  if (!fit.covariance_ok) out.reason = "the asymptotic covariance is singular";
  const double nyquist = 0.5 / fit.model.sample_interval;
  const auto judge = [&](const Estimate& e, GmwmParameterTrust t) {
    if (e.limit != RangeLimit::none) return;
    t.relative_sigma = e.value > 0.0 ? e.sigma / e.value : 0.0;
    const bool fast_filter = t.line < 0 && t.term == Term::LP && e.value > options.max_filter_nyquist * nyquist;
    t.trusted = fit.covariance_ok && t.coefficients >= options.min_coefficients &&
                t.relative_sigma <= options.max_relative_sigma && !fast_filter;
    if (fit.covariance_ok && !t.trusted)
      out.reason += (out.reason.empty() ? "" : ", ") + gmwm_parameter_name(fit.model, t.term, t.parameter, t.line) +
                    " (" +
                    (fast_filter ? format_number(e.value / nyquist, digits::ratio) + " x Nyquist, above " +
                                       format_number(options.max_filter_nyquist, digits::ratio)
                                 : format_number(t.coefficients, digits::ratio) + " coefficients, sigma/value " +
                                       format_number(t.relative_sigma, digits::ratio)) +
                    ")";
    out.trusted = out.trusted && t.trusted;
    out.parameters.push_back(t);
  };
  for (const auto& [term, values] : fit.model.terms) {
    const auto found = fit.coefficients.find(term);
    for (std::size_t p = 0; p < values.size(); ++p)
      judge(values[p], {term, p, 0.0,
                        found != fit.coefficients.end() && p < found->second.size() ? found->second[p] : 0.0, false});
  }
  for (std::size_t l = 0; l < fit.model.sinusoids.size(); ++l)
    judge(fit.model.sinusoids[l].amplitude,
          {Term::N, 0, 0.0, l < fit.line_coefficients.size() ? fit.line_coefficients[l] : 0.0, false,
           static_cast<int>(l)});
  return out;
}

}  // namespace imutk::noise
