#include "imutk/noise/gmwm_report.hpp"

#include <sstream>
#include <string>

#include "imutk/core/key_table.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/noise/gmwm_process.hpp"

namespace imutk::noise {
namespace {

constexpr std::size_t listed_runners_up = 3;

// Each process of the model by itself (N with its LP), per level.
std::vector<std::pair<Term, std::vector<double>>> processes(const GmwmSelection& s) {
  std::vector<std::pair<Term, std::vector<double>>> out;
  for (const auto& [term, values] : s.selected.model.terms) {
    if (info(term).role == FitRole::filter) continue;
    std::vector<double> nu;
    for (const allan::WaveletLevel& l : s.wavelet.levels) nu.push_back(gmwm_variance(s.selected.model, term, l.tau));
    out.emplace_back(term, nu);
  }
  return out;
}

// "value +- sigma units", or "value units (upper limit)" for a parameter on a limit of the fit's range.
std::string with_sigma(const Estimate& e) {
  if (e.limit != RangeLimit::none)
    return format_number(e.value, digits::measured) + " " + e.units + limit_note(e.limit);
  return format_number(e.value, digits::measured) + " +- " + format_number(e.sigma, digits::measured) + " " + e.units;
}

// The JSON's "parameter" of a term's parameter ("sigma", "tau_c") or of a line's amplitude ("amplitude at 0.56 Hz").
std::string parameter_label(const GmwmSelection& s, Term term, std::size_t parameter, int line) {
  if (line < 0) return std::string(info(term).parameters[parameter].label);
  return "amplitude at " +
         format_number(s.selected.model.sinusoids.at(static_cast<std::size_t>(line)).frequency, digits::measured) +
         " Hz";
}

// Which limit the bootstrap's interval of a parameter reaches, null when it is two-sided.
nlohmann::json one_sided(const GmwmParameterSigma& p) {
  if (p.one_sided == RangeLimit::none) return nullptr;
  return p.one_sided == RangeLimit::upper ? "upper" : "lower";
}

// The JSON's "term" of a parameter: the term's name, or SIN for a line's amplitude.
std::string term_name(Term term, int line) {
  return line >= 0 ? std::string(sinusoid_term_name) : std::string(to_string(term));
}

// The bootstrap's entry of each parameter ("parameters" of "uncertainty").
nlohmann::json bootstrap_parameters(const GmwmSelection& s) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const GmwmParameterSigma& p : s.bootstrap->parameters)
    parameters.push_back(json_keys::keyed_sorted<gmwm_keys::parameter>(
        {{"term", term_name(p.term, p.line)},
         {"parameter", parameter_label(s, p.term, p.parameter, p.line)},
         {"asymptotic", p.asymptotic},
         {"bootstrap", p.bootstrap},
         {"replicates", p.replicates},
         {"at_limit", p.at_limit},
         {"one_sided", one_sided(p)},
         {"bound", p.one_sided == RangeLimit::none ? nlohmann::json(nullptr) : nlohmann::json(p.bound)}}));
  return parameters;
}

}  // namespace

nlohmann::json to_json(const GmwmSelection& s) {
  using json_keys::keyed_sorted;
  using nlohmann::json;
  namespace K = gmwm_keys;
  json levels = json::array();
  for (std::size_t j = 0; j < s.wavelet.levels.size(); ++j) {
    const allan::WaveletLevel& l = s.wavelet.levels[j];
    levels.push_back(keyed_sorted<K::level>({{"level", l.level},
                                             {"tau", l.tau},
                                             {"variance", l.variance},
                                             {"lo", l.lo},
                                             {"hi", l.hi},
                                             {"edf", l.edf},
                                             {"fitted", j < s.selected.fitted.size() ? s.selected.fitted[j] : 0.0}}));
  }
  json candidates = json::array();
  for (const GmwmCandidate& c : s.candidates)
    candidates.push_back(keyed_sorted<K::candidate>({{"terms", to_string(c.terms)},
                                                     {"wvic", c.wvic},
                                                     {"objective", c.objective},
                                                     {"parameters", c.parameters},
                                                     {"converged", c.converged}}));
  json by_process = json::object();
  for (const auto& [term, nu] : processes(s)) by_process[std::string(to_string(term))] = nu;
  json diagnostic = json::array();
  for (const GmwmParameterTrust& t : s.trust.parameters)
    diagnostic.push_back(keyed_sorted<K::diagnostic>({{"term", term_name(t.term, t.line)},
                                                      {"parameter", parameter_label(s, t.term, t.parameter, t.line)},
                                                      {"relative_sigma", t.relative_sigma},
                                                      {"coefficients", t.coefficients},
                                                      {"trusted", t.trusted}}));
  json uncertainty = keyed_sorted<K::uncertainty>({{"method", s.bootstrap ? "bootstrap" : "asymptotic"},
                                                   {"asymptotic_trusted", s.trust.trusted},
                                                   {"diagnostic", diagnostic}});
  if (s.bootstrap) {
    json_keys::set<K::uncertainty>(uncertainty, "replicates", s.bootstrap->replicates);
    json_keys::set<K::uncertainty>(uncertainty, "failed", s.bootstrap->failed);
    json_keys::set<K::uncertainty>(uncertainty, "seed", s.bootstrap->seed);
    json_keys::set<K::uncertainty>(uncertainty, "parameters", bootstrap_parameters(s));
  }
  return keyed_sorted<K::gmwm>({{"criterion", "WVIC"},
                                {"levels", levels},
                                {"candidates", candidates},
                                {"processes", by_process},
                                {"uncertainty", uncertainty}});
}

std::string gmwm_lines(const GmwmSelection& s) {
  std::ostringstream out;
  const double best = s.candidates.front().wvic;
  out << "  GMWM on " << s.wavelet.levels.size() << " Haar wavelet-variance levels (tau "
      << format_number(s.wavelet.levels.front().tau, digits::measured) << " to "
      << format_number(s.wavelet.levels.back().tau, digits::measured) << " s): "
      << to_string(s.candidates.front().terms) << " selected by WVIC " << format_number(best, digits::measured)
      << " among " << s.candidates.size() << " candidates";
  for (std::size_t i = 1; i < s.candidates.size() && i <= listed_runners_up; ++i)
    out << (i == 1 ? "; next: " : ", ") << to_string(s.candidates[i].terms) << " +"
        << format_number(s.candidates[i].wvic - best, digits::ratio);
  out << "\n";
  if (s.bootstrap) {
    out << "  GMWM sigmas: parametric bootstrap, " << s.bootstrap->replicates - s.bootstrap->failed << " of "
        << s.bootstrap->replicates << " replicates (seed " << s.bootstrap->seed << "); asymptotic:";
    for (const GmwmParameterSigma& p : s.bootstrap->parameters)
      out << " " << gmwm_parameter_name(s.selected.model, p.term, p.parameter, p.line) << " "
          << format_number(p.asymptotic, digits::measured);
    out << "\n";
    for (const GmwmParameterSigma& p : s.bootstrap->parameters)
      if (p.one_sided != RangeLimit::none)
        out << "  GMWM one-sided: " << gmwm_parameter_name(s.selected.model, p.term, p.parameter, p.line)
            << (p.one_sided == RangeLimit::upper ? " >= " : " <= ") << format_number(p.bound, digits::measured)
            << " (2 sigma; " << p.at_limit << " of " << p.replicates << " replicates on its "
            << (p.one_sided == RangeLimit::upper ? "upper" : "lower") << " limit)\n";
  } else {
    out << "  GMWM sigmas: asymptotic (D' V^-1 D)^-1\n";
  }
  out << "  GMWM asymptotic sigmas " << (s.trust.trusted ? "trusted" : "not trusted")
      << (s.trust.trusted ? ": every parameter has enough coefficients and a small relative sigma"
                          : ": " + s.trust.reason)
      << "\n";
  return out.str();
}

// One function: per channel one panel, its series (data, model, each process, each line) and notes in drawing order.
figure::Figure wavelet_variance_figure(const std::vector<std::string>& channels,
                                       const std::vector<const GmwmSelection*>& selections) {
  figure::Figure f;
  f.height_px = 520;
  for (std::size_t c = 0; c < selections.size(); ++c) {
    const GmwmSelection& s = *selections[c];
    figure::Panel p;
    p.title = "Haar wavelet variance of " + channels[c] + " and the GMWM model " + to_string(s.candidates.front().terms);
    p.x_label = "scale tau [s]";
    p.y_label = "wavelet variance nu^2 [" + s.selected.model.units + "^2]";
    p.log_x = p.log_y = true;
    figure::Series data{"nu^2 with its chi-square bounds", {}, {}, {}, {},
                        figure::Style::points, 0, 0};
    figure::Series fitted{"GMWM model", {}, {}, {}, {}, figure::Style::line, 1, -1};
    for (std::size_t j = 0; j < s.wavelet.levels.size(); ++j) {
      const allan::WaveletLevel& l = s.wavelet.levels[j];
      data.x.push_back(l.tau);
      data.y.push_back(l.variance);
      data.y_lo.push_back(l.lo);
      data.y_hi.push_back(l.hi);
      fitted.x.push_back(l.tau);
      fitted.y.push_back(s.selected.fitted[j]);
    }
    p.series = {data, fitted};
    int color = 2;
    for (const auto& [term, nu] : processes(s)) {
      figure::Series one{std::string(to_string(term)) + (term == Term::N && s.selected.model.has(Term::LP) ? " (with LP)" : ""),
                         {}, {}, {}, {}, figure::Style::dashed, color++, -1};
      for (std::size_t j = 0; j < nu.size(); ++j)
        if (nu[j] > 0.0) {
          one.x.push_back(s.wavelet.levels[j].tau);
          one.y.push_back(nu[j]);
        }
      if (!one.x.empty()) p.series.push_back(one);
    }
    for (std::size_t k = 0; k < s.selected.model.sinusoids.size(); ++k) {
      figure::Series one{gmwm_parameter_name(s.selected.model, Term::N, 0, static_cast<int>(k)),
                         {},
                         {},
                         {},
                         {},
                         figure::Style::dashed,
                         color++,
                         -1};
      for (const allan::WaveletLevel& l : s.wavelet.levels)
        if (const double nu = gmwm_variance(s.selected.model.sinusoids[k], l.tau); nu > 0.0) {
          one.x.push_back(l.tau);
          one.y.push_back(nu);
        }
      if (!one.x.empty()) p.series.push_back(one);
    }
    for (const auto& [term, values] : s.selected.model.terms) {
      std::string note = std::string(to_string(term)) + " ";
      for (std::size_t i = 0; i < values.size(); ++i) note += (i ? ", " : "") + with_sigma(values[i]);
      p.notes.push_back(note);
    }
    for (std::size_t l = 0; l < s.selected.model.sinusoids.size(); ++l)
      p.notes.push_back(gmwm_parameter_name(s.selected.model, Term::N, 0, static_cast<int>(l)) + " amplitude " +
                        with_sigma(s.selected.model.sinusoids[l].amplitude));
    f.panels.push_back(p);
  }
  return f;
}

}  // namespace imutk::noise
