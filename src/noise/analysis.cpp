#include "imutk/noise/analysis.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "imutk/core/number_format.hpp"

namespace imutk::noise {
namespace {

struct Row {
  Term term;
  const std::optional<Estimate>* fit;
  const std::optional<Estimate>* slope;
};

std::optional<Estimate> gm_sigma(const NoiseModel& model) {
  if (!model.gauss_markov) return std::nullopt;
  return model.gauss_markov->sigma;
}

std::string with_sigma(const Estimate& e) {
  return e.sigma > 0.0 ? format_number(e.value, digits::measured) + " +- " + format_number(e.sigma, digits::measured)
                       : format_number(e.value, digits::measured);
}

// The datasheet's bias stability beside the IEEE 952 B it implies, labelled so that nobody confuses the two.
std::string allan_minimum_line(const ChannelNoise& noise) {
  if (!noise.allan_minimum) return "  Allan minimum: none (no tau with enough averages)\n";
  const AllanMinimum& a = *noise.allan_minimum;
  std::string text = "  Allan minimum (datasheet \"bias stability\") " + format_number(a.value, digits::measured) +
                     " " + a.units + " [" + format_number(a.lo, digits::measured) + ", " +
                     format_number(a.hi, digits::measured) + "] at tau " + format_number(a.tau, digits::measured) +
                     " s";
  for (const Estimate& e : convert(Term::B, Estimate{a.value, 0.0, a.units}, noise.kind))
    text += ", " + format_number(e.value, digits::measured) + " " + e.units;
  text += "; B = minimum/0.664 = " + format_number(a.value / flicker_floor_factor, digits::measured) + " " + a.units +
          "\n    (" + a.rule + ")\n";
  return text;
}

// The spectral view in the table: the PSD with its band at each decade, and every line. (Streams, not "text" +
// string: GCC 12's -Wrestrict misreads that.)
std::string spectrum_lines(const ChannelNoise& noise) {
  if (!noise.spectrum) return "";
  const Spectrum& sp = *noise.spectrum;
  std::ostringstream out;
  out << "  spectrum: Welch PSD [" << sp.units << "], " << sp.segments << " segments of " << sp.segment << " (bins "
      << format_number(sp.resolution_hz, digits::measured) << " Hz, edf " << format_number(sp.edf, digits::ratio)
      << "), " << format_number(100.0 * sp.confidence, digits::ratio) << " % band\n   ";
  for (double decade = 1e-3; decade < sp.rate_hz; decade *= 10.0) {
    const Spectrum::Band* nearest = nullptr;
    for (const Spectrum::Band& b : sp.view)
      if (!nearest || std::abs(std::log(b.frequency / decade)) < std::abs(std::log(nearest->frequency / decade)))
        nearest = &b;
    if (!nearest || std::abs(std::log(nearest->frequency / decade)) > 0.2) continue;
    out << " " << format_number(nearest->frequency, digits::ratio) << " Hz: "
        << format_number(nearest->psd, digits::measured) << " [" << format_number(nearest->lo, digits::ratio) << ", "
        << format_number(nearest->hi, digits::ratio) << "];";
  }
  out << "\n";
  if (sp.lines.empty())
    out << "  lines: none above the local floor (false-alarm probability " << format_number(sp.false_alarm, digits::ratio)
        << " per channel, " << sp.bins_tested << " bins tested)\n";
  for (const SpectralLine& l : sp.lines)
    out << "  line " << format_number(l.frequency, digits::measured) << " Hz: amplitude "
        << format_number(l.amplitude, digits::measured) << " " << noise.units << ", "
        << format_number(l.ratio, digits::ratio) << "x the local floor (p = " << format_number(l.p_value, digits::ratio)
        << ")\n";
  return out.str();
}

// The candidate term sets when the choice among them is uncertain, and the unresolved terms with their intervals.
std::string model_average_lines(const ChannelNoise& noise) {
  const FitSummary& s = noise.fit.summary;
  std::ostringstream out;
  for (const TermInclusion& t : s.inclusion)
    if (t.upper)
      out << "  unresolved " << to_string(t.term) << ": between 0 and " << format_number(*t.upper, digits::measured)
          << " " << native_units(t.term, noise.units) << " (in term sets of weight "
          << format_number(t.weight, digits::ratio) << (t.reason.empty() ? "" : "; the selection left it out, ")
          << t.reason << ")\n";
  if (!s.terms_uncertain) return out.str();
  out << "  term sets (BIC weight):";
  for (std::size_t i = 0; i < s.candidates.size() && i < 4; ++i) {
    out << (i ? "; " : " ") << to_string(s.candidates[i].terms);
    if (!s.candidates[i].lines.empty()) out << " + " << s.candidates[i].lines.size() << " line(s)";
    out << " " << format_number(s.candidates[i].weight, digits::ratio);
  }
  out << "\n";
  return out.str();
}

}  // namespace

ChannelNoise analyse(const allan::AllanCurve& curve, const ChannelNoiseOptions& options,
                     std::span<const double> samples) {
  ChannelNoise noise;
  noise.channel = curve.channel;
  noise.units = curve.units;
  noise.kind = detect_kind(curve.units);
  noise.slope = slope_method(curve, options.slope);
  if (curve.data_type == allan::DataType::rate && samples.size() >= minimum_spectrum_samples && curve.rate_hz > 0.0)
    noise.spectrum = welch_spectrum(samples, curve.rate_hz, curve.units, options.spectrum);
  FitOptions fit_options = options.fit;
  if (noise.spectrum && options.model_lines)
    for (const SpectralLine& line : noise.spectrum->lines) fit_options.lines.push_back(line.frequency);
  noise.fit = fit(curve, fit_options);
  noise.allan_minimum = allan_minimum(curve);
  if (!noise.fit.model.N) noise.N_upper_bound = term_upper_bound(curve, Term::N);
  if (!noise.fit.model.K) noise.K_upper_bound = term_upper_bound(curve, Term::K);
  if (!noise.fit.model.B && noise.fit.summary.terms_tried.contains(Term::B)) {
    bool unresolved = false;
    for (const TermInclusion& t : noise.fit.summary.inclusion) unresolved = unresolved || (t.term == Term::B && t.upper);
    if (!unresolved) noise.B_upper_bound = term_upper_bound(curve, Term::B);
  }
  if (options.datasheet) noise.datasheet = compare(*options.datasheet, noise);
  noise.tau_min = noise.fit.summary.tau_min ? noise.fit.summary.tau_min : options.fit.tau_min;
  noise.tau_max = options.fit.tau_max;
  return noise;
}

nlohmann::json to_json(const AllanMinimum& minimum, ChannelKind kind) {
  nlohmann::json out = {{"value", minimum.value}, {"tau", minimum.tau},        {"lo", minimum.lo},
                        {"hi", minimum.hi},       {"units", minimum.units},    {"averages", minimum.averages},
                        {"rule", minimum.rule},   {"B_equivalent", minimum.value / flicker_floor_factor}};
  nlohmann::json datasheet = nlohmann::json::object();
  const Estimate as_estimate{minimum.value, 0.0, minimum.units};
  const Estimate lo{minimum.lo, 0.0, minimum.units}, hi{minimum.hi, 0.0, minimum.units};
  const std::vector<Estimate> values = convert(Term::B, as_estimate, kind), los = convert(Term::B, lo, kind),
                              his = convert(Term::B, hi, kind);
  for (std::size_t i = 0; i < values.size(); ++i)
    datasheet[values[i].units] = {{"value", values[i].value}, {"lo", los[i].value}, {"hi", his[i].value}};
  out["datasheet"] = datasheet;
  return out;
}

nlohmann::json to_json(const Estimate& e) { return {{"value", e.value}, {"sigma", e.sigma}, {"units", e.units}}; }

// One function: the noise section of the fit file key by key, so the format reads top to bottom.
nlohmann::json to_json(const ChannelNoise& noise) {
  using nlohmann::json;
  auto terms = [](const NoiseModel& model, json& out) {
    if (model.Q) out["Q"] = to_json(*model.Q);
    if (model.N) out["N"] = to_json(*model.N);
    if (model.B) out["B"] = to_json(*model.B);
    if (model.K) out["K"] = to_json(*model.K);
    if (model.R) out["R"] = to_json(*model.R);
    const auto gm = [](const GaussMarkov& g) {
      return json{{"sigma", to_json(g.sigma)}, {"correlation_time", to_json(g.correlation_time)}};
    };
    if (model.gauss_markov) out["GM"] = gm(*model.gauss_markov);
    if (model.gauss_markov2) out["GM2"] = gm(*model.gauss_markov2);
    if (model.low_pass)
      out["LP"] = {{"bandwidth", to_json(model.low_pass->bandwidth)},
                   {"sample_interval", model.low_pass->sample_interval}};
    if (!model.sinusoids.empty()) {
      json lines = json::array();
      for (const Sinusoid& line : model.sinusoids)
        lines.push_back({{"amplitude", to_json(line.amplitude)}, {"frequency_hz", line.frequency}});
      out["SIN"] = lines;
    }
  };
  const FitSummary& s = noise.fit.summary;
  json fit = json::object();
  terms(noise.fit.model, fit);
  fit["reduced_chi2"] = s.reduced_chi2;
  fit["chi2"] = s.chi2;
  fit["points"] = s.points;
  fit["parameters"] = s.parameters;
  fit["converged"] = s.converged;
  fit["iterations"] = s.iterations;
  fit["solves"] = s.solves;
  fit["termination"] = s.termination;
  fit["covariance_scale"] = s.covariance_scale;
  fit["quality"] = s.good ? "good" : "poor";
  fit["p_value"] = s.p_value;
  if (!s.tau_min_reason.empty()) fit["tau_min_reason"] = s.tau_min_reason;
  if (noise.tau_min) fit["tau_min"] = *noise.tau_min;
  if (noise.tau_max) fit["tau_max"] = *noise.tau_max;
  json dropped = json::array();
  for (const DroppedTerm& d : s.dropped)
    dropped.push_back({{"term", std::string(to_string(d.term))},
                       {"why", d.why == DropReason::vanished ? "vanished" : "not_supported"},
                       {"reason", d.reason}});
  json candidates = json::array();
  for (const CandidateModel& c : s.candidates)
    candidates.push_back({{"terms", to_string(c.terms)}, {"lines_hz", c.lines}, {"weight", c.weight},
                          {"chi2", c.chi2}, {"parameters", c.parameters}});
  json inclusion = json::object();
  for (const TermInclusion& t : s.inclusion) {
    json entry = {{"weight", t.weight}, {"in_model", t.in_model}};
    if (t.upper) entry["unresolved_upper"] = *t.upper;
    if (!t.reason.empty()) entry["reason"] = t.reason;
    inclusion[std::string(to_string(t.term))] = entry;
  }
  fit["model_average"] = {{"terms_uncertain", s.terms_uncertain}, {"candidates", candidates}, {"inclusion", inclusion}};
  fit["terms_tried"] = to_string(s.terms_tried);
  fit["dropped"] = dropped;
  json dropped_lines = json::array();
  for (const DroppedLine& d : s.dropped_lines)
    dropped_lines.push_back({{"frequency_hz", d.frequency},
                             {"why", d.why == DropReason::vanished ? "vanished" : "not_supported"},
                             {"reason", d.reason}});
  fit["dropped_lines"] = dropped_lines;
  fit["warnings"] = s.warnings;

  json slope = json::object();
  terms(noise.slope.model, slope);
  json readings = json::array();
  for (const SlopeReading& r : noise.slope.readings)
    readings.push_back({{"term", std::string(to_string(r.term))}, {"tau", r.tau}, {"dev", r.dev},
                        {"local_slope", r.local_slope}, {"read_tau", r.read_tau}, {"read_dev", r.read_dev}});
  slope["readings"] = readings;
  slope["notes"] = noise.slope.notes;

  json converted = json::object();
  const NoiseModel& m = noise.fit.model;
  const Row rows[] = {{Term::Q, &m.Q, nullptr}, {Term::N, &m.N, nullptr}, {Term::B, &m.B, nullptr},
                      {Term::K, &m.K, nullptr}, {Term::R, &m.R, nullptr}};
  for (const Row& row : rows) {
    if (!*row.fit) continue;
    json entry = json::object();
    for (const Estimate& e : convert(row.term, **row.fit, noise.kind))
      entry[e.units] = {{"value", e.value}, {"sigma", e.sigma}};
    if (!entry.empty()) converted[std::string(to_string(row.term))] = entry;
  }
  const auto gm_converted = [&](const std::optional<GaussMarkov>& g, const char* key) {
    if (!g || noise.kind == ChannelKind::unknown) return;
    json entry = json::object();
    for (const Estimate& e : convert(Term::GM, g->sigma, noise.kind))
      entry[e.units] = {{"value", e.value}, {"sigma", e.sigma}};
    entry["correlation_time_s"] = {{"value", g->correlation_time.value}, {"sigma", g->correlation_time.sigma}};
    converted[key] = entry;
  };
  gm_converted(m.gauss_markov, "GM");
  gm_converted(m.gauss_markov2, "GM2");

  json out = {{"units", noise.units}, {"kind", std::string(to_string(noise.kind))},
              {"fit", fit}, {"slope", slope}, {"converted", converted}};
  if (noise.allan_minimum) out["allan_minimum"] = to_json(*noise.allan_minimum, noise.kind);
  json bounds = json::object();
  const auto bound = [&](const std::optional<UpperBound>& b, const char* key) {
    if (b) bounds[key] = {{"value", b->value}, {"units", b->units}, {"level", b->level}, {"tau", b->tau}};
  };
  bound(noise.N_upper_bound, "N");
  bound(noise.B_upper_bound, "B");
  bound(noise.K_upper_bound, "K");
  if (!bounds.empty()) out["upper_bounds"] = bounds;
  if (!noise.datasheet.empty()) out["datasheet"] = to_json(noise.datasheet);
  if (noise.spectrum) out["spectrum"] = to_json(*noise.spectrum);
  if (noise.kind != ChannelKind::unknown) {
    const std::string prefix = is_gyro(noise.kind) ? "gyroscope" : "accelerometer";
    json kalibr = json::object();
    if (m.N) kalibr[prefix + "_noise_density"] = kalibr_noise_density(m.N->value, noise.kind);
    if (m.K) kalibr[prefix + "_random_walk"] = kalibr_random_walk(m.K->value, noise.kind);
    else if (noise.K_upper_bound)
      kalibr[prefix + "_random_walk_upper_bound"] = kalibr_random_walk(noise.K_upper_bound->value, noise.kind);
    out["kalibr"] = kalibr;
  }
  return out;
}

std::string format_table(const std::vector<ChannelNoise>& channels) {
  std::ostringstream out;
  for (const ChannelNoise& noise : channels) {
    const FitSummary& s = noise.fit.summary;
    out << "noise model " << noise.channel << " [" << noise.units << "]: fit of " << s.points << " points, "
        << s.parameters << " parameters, reduced chi^2 " << format_number(s.reduced_chi2, digits::measured)
        << " (p = " << format_number(s.p_value, digits::measured) << "): " << (s.good ? "good fit" : "POOR FIT")
        << "\n";
    if (!s.tau_min_reason.empty()) out << "  fit range: " << s.tau_min_reason << "\n";
    char line[256];
    std::snprintf(line, sizeof line, "  %-4s %-26s %-26s %-18s %s\n", "term", "fit (1 sigma)", "slope method",
                  "native units", "datasheet units (fit)");
    out << line;
    const NoiseModel& f = noise.fit.model;
    const NoiseModel& sl = noise.slope.model;
    const std::optional<Estimate> f_gm = gm_sigma(f), s_gm = gm_sigma(sl);
    const Row rows[] = {{Term::Q, &f.Q, &sl.Q}, {Term::N, &f.N, &sl.N}, {Term::B, &f.B, &sl.B},
                        {Term::K, &f.K, &sl.K}, {Term::R, &f.R, &sl.R}, {Term::GM, &f_gm, &s_gm}};
    for (const Row& row : rows) {
      if (!*row.fit && !*row.slope) continue;
      std::string datasheet;
      if (*row.fit)
        for (const Estimate& e : convert(row.term, **row.fit, noise.kind))
          datasheet += (datasheet.empty() ? "" : ", ") + format_number(e.value, digits::measured) + " " + e.units;
      std::snprintf(line, sizeof line, "  %-4s %-26s %-26s %-18s %s\n", std::string(to_string(row.term)).c_str(),
                    *row.fit ? with_sigma(**row.fit).c_str() : "-", *row.slope ? with_sigma(**row.slope).c_str() : "-",
                    native_units(row.term, noise.units).c_str(), datasheet.c_str());
      out << line;
    }
    if (f.gauss_markov)
      out << "  GM correlation time " << with_sigma(f.gauss_markov->correlation_time) << " s\n";
    if (f.gauss_markov2) {
      std::string datasheet;
      for (const Estimate& e : convert(Term::GM2, f.gauss_markov2->sigma, noise.kind))
        datasheet += (datasheet.empty() ? "" : ", ") + format_number(e.value, digits::measured) + " " + e.units;
      std::snprintf(line, sizeof line, "  %-4s %-26s %-26s %-18s %s\n", "GM2", with_sigma(f.gauss_markov2->sigma).c_str(),
                    "-", noise.units.c_str(), datasheet.c_str());
      out << line << "  GM2 correlation time " << with_sigma(f.gauss_markov2->correlation_time) << " s\n";
    }
    if (f.low_pass)
      out << "  LP   sensor low-pass on N: bandwidth " << with_sigma(f.low_pass->bandwidth) << " Hz (first order)\n";
    for (const Sinusoid& sine : f.sinusoids)
      out << "  SIN  sinusoid at " << format_number(sine.frequency, digits::measured)
          << " Hz (from the spectrum): amplitude " << with_sigma(sine.amplitude) << " " << noise.units << "\n";
    out << allan_minimum_line(noise) << spectrum_lines(noise) << format_datasheet(noise.datasheet);
    for (const DroppedTerm& d : s.dropped) out << "  dropped " << to_string(d.term) << ": " << d.reason << "\n";
    for (const DroppedLine& d : s.dropped_lines)
      out << "  dropped the line at " << format_number(d.frequency, digits::measured) << " Hz: " << d.reason << "\n";
    out << model_average_lines(noise);
    for (const std::string& w : s.warnings) out << "  warning: " << w << "\n";
  }
  return out.str();
}

}  // namespace imutk::noise
