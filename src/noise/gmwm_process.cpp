#include "imutk/noise/gmwm_process.hpp"

#include <numbers>
#include <random>

#include "imutk/synth/normal.hpp"

namespace imutk::noise {
namespace {

// theta of a present term: ln of its parameters (LP: ln of its time constant).
std::vector<double> log_parameters(const NoiseModel& model, Term term) {
  std::vector<double> theta;
  for (const Estimate& e : model.terms.at(term)) theta.push_back(std::log(e.value));
  if (term == Term::LP) theta[0] = std::log(filter_time_constant(model.terms.at(term)[0].value));
  return theta;
}

double ar1_spectrum(double variance, double phi, double f) {
  return variance * (1.0 - phi * phi) / (1.0 - 2.0 * phi * std::cos(2.0 * std::numbers::pi * f) + phi * phi);
}

}  // namespace

TermSet gmwm_terms() {
  TermSet set = TermSet::all();
  set.erase(Term::B);
  return set;
}

double gmwm_variance(const NoiseModel& model, Term term, double tau) {
  if (!model.has(term)) return 0.0;
  const std::vector<double> theta = log_parameters(model, term);
  std::vector<double> filter;
  if (term == Term::N && model.has(Term::LP)) filter = log_parameters(model, Term::LP);
  return gmwm_term_variance(term, theta.data(), tau, model.sample_interval, filter.empty() ? nullptr : filter.data());
}

double gmwm_variance(const Sinusoid& line, double tau) {
  return sinusoid_wavelet_variance(std::log(line.amplitude.value), line.frequency, tau, line.sample_interval);
}

double gmwm_spectrum(const NoiseModel& model, double f) {
  const double tau0 = model.sample_interval;
  double s = 0.0;
  for (const auto& [term, values] : model.terms) {
    const double v = values[0].value;
    switch (term) {
      case Term::Q: {
        const double g = 2.0 * std::sin(std::numbers::pi * f) * v / tau0;
        s += g * g;
        break;
      }
      case Term::N:
        if (model.has(Term::LP)) {
          const double phi = std::exp(-tau0 / filter_time_constant(model.terms.at(Term::LP)[0].value));
          s += ar1_spectrum(v * v * (1.0 - phi) / (tau0 * (1.0 + phi)), phi, f);
        } else {
          s += v * v / tau0;
        }
        break;
      case Term::K: {
        const double g = 2.0 * std::sin(std::numbers::pi * f);
        s += v * v * tau0 / (g * g);
        break;
      }
      case Term::GM:
      case Term::GM2:
      case Term::GM3: s += ar1_spectrum(v * v, std::exp(-tau0 / values[1].value), f); break;
      case Term::R:
      case Term::LP: break;
      case Term::B: throw UsageError("the GMWM has no process for B (flicker is not one)");
    }
  }
  return s;
}

// Kept whole: one switch over the terms, each simulated in discrete time with the one generator, then the lines.
std::vector<double> gmwm_simulate(const NoiseModel& model, std::size_t n, std::uint64_t seed) {
  const double tau0 = model.sample_interval;
  if (!(tau0 > 0.0)) throw UsageError("GMWM simulation: the model has no sample interval");
  std::mt19937_64 random(seed);
  const synth::ZigguratNormal normal;
  std::vector<double> out(n, 0.0);
  const auto add_ar1 = [&](double variance, double phi) {
    const double innovation = std::sqrt(variance * (1.0 - phi * phi));
    double x = std::sqrt(variance) * normal(random);
    for (double& y : out) {
      y += x;
      x = phi * x + innovation * normal(random);
    }
  };
  for (const auto& [term, values] : model.terms) {
    const double v = values[0].value;
    switch (term) {
      case Term::Q: {
        double previous = normal(random);  // the rate is the difference of white angle noise
        for (double& y : out) {
          const double next = normal(random);
          y += v / tau0 * (next - previous);
          previous = next;
        }
        break;
      }
      case Term::N:
        if (model.has(Term::LP)) {
          const double phi = std::exp(-tau0 / filter_time_constant(model.terms.at(Term::LP)[0].value));
          add_ar1(v * v * (1.0 - phi) / (tau0 * (1.0 + phi)), phi);
        } else {
          for (double& y : out) y += v / std::sqrt(tau0) * normal(random);
        }
        break;
      case Term::K: {
        double walk = 0.0;
        for (double& y : out) {
          walk += v * std::sqrt(tau0) * normal(random);
          y += walk;
        }
        break;
      }
      case Term::R:
        for (std::size_t t = 0; t < n; ++t) out[t] += v * tau0 * static_cast<double>(t);
        break;
      case Term::GM:
      case Term::GM2:
      case Term::GM3:
        add_ar1(v * v, std::exp(-tau0 / values[1].value));
        break;
      case Term::LP:
        break;
      case Term::B:
        throw UsageError("the GMWM has no process for B (flicker is not one)");
    }
  }
  std::uniform_real_distribution<double> uniform(0.0, 2.0 * std::numbers::pi);
  for (const Sinusoid& line : model.sinusoids) {
    const double phase = uniform(random), step = 2.0 * std::numbers::pi * line.frequency * tau0;
    for (std::size_t t = 0; t < n; ++t)
      out[t] += line.amplitude.value * std::sin(step * static_cast<double>(t) + phase);
  }
  return out;
}

}  // namespace imutk::noise
