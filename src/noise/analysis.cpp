#include "imutk/noise/analysis.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "imutk/core/error.hpp"
#include "imutk/core/key_table.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/noise/gmwm_report.hpp"

namespace imutk::noise {

using json_keys::absent;
using json_keys::keyed_sorted;

namespace {

// A value on the limit of the fit's range is that limit, not value +- sigma: the table says so instead.
std::string with_sigma(const Estimate& e) {
  if (e.limit != RangeLimit::none) return format_number(e.value, digits::measured) + limit_note(e.limit);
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
  for (const Estimate& e : convert(Term::B, Estimate{a.value, 0.0, a.units}, noise.units))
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
          << " " << native_units(t.term, noise.units.text()) << " (in term sets of weight "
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

// The spectrum's lines join the lines asked for (FitOptions::lines), for the Allan fit and the GMWM alike.
std::vector<double> modelled_lines(const ChannelNoiseOptions& options, const std::optional<Spectrum>& spectrum) {
  std::vector<double> lines = options.fit.lines;
  if (spectrum && options.model_lines)
    for (const SpectralLine& line : spectrum->lines) lines.push_back(line.frequency);
  return lines;
}

}  // namespace

FitMethod parse_fit_method(const std::string& name) {
  if (name == "allan") return FitMethod::allan;
  if (name == "gmwm") return FitMethod::gmwm;
  throw UsageError("unknown fit method '" + name + "' (expected allan or gmwm)");
}

SampleNoise analyse_samples(std::span<const double> samples, double rate_hz, allan::DataType type,
                            const std::string& channel, const std::string& units, const ChannelNoiseOptions& options,
                            std::span<const std::size_t> breaks) {
  SampleNoise out;
  out.channel = channel;
  if (type == allan::DataType::rate && samples.size() >= minimum_spectrum_samples && rate_hz > 0.0)
    out.spectrum = welch_spectrum(samples, rate_hz, units, options.spectrum);
  if (options.method == FitMethod::gmwm) {
    if (samples.empty() || !(rate_hz > 0.0) || type != allan::DataType::rate)
      throw UsageError("the GMWM needs the rate samples of channel '" + channel + "'");
    GmwmSelectionOptions gmwm = options.gmwm;
    gmwm.estimate.lines = modelled_lines(options, out.spectrum);  // the spectrum's lines, as the Allan fit's
    out.gmwm = gmwm_select(samples, rate_hz, channel, units, gmwm, {}, breaks);
  }
  return out;
}

ChannelNoise analyse(const allan::AllanCurve& curve, const ChannelNoiseOptions& options,
                     std::span<const double> samples, std::span<const std::size_t> breaks) {
  return analyse(curve, options,
                 analyse_samples(samples, curve.rate_hz, curve.data_type, curve.channel, curve.units, options, breaks));
}

ChannelNoise analyse(const allan::AllanCurve& curve, const ChannelNoiseOptions& options, SampleNoise from_samples) {
  ChannelNoise noise;
  noise.channel = curve.channel;
  noise.units = curve.units;
  noise.slope = slope_method(curve, options.slope);
  noise.spectrum = std::move(from_samples.spectrum);
  if (options.method == FitMethod::gmwm) {
    if (!from_samples.gmwm) throw UsageError("the GMWM needs the rate samples of channel '" + curve.channel + "'");
    noise.gmwm = std::move(from_samples.gmwm);
    noise.fit = noise.gmwm->result;
  } else {
    FitOptions fit_options = options.fit;
    fit_options.lines = modelled_lines(options, noise.spectrum);
    noise.fit = fit(curve, fit_options);
  }
  noise.allan_minimum = allan_minimum(curve);
  noise.tau_min = noise.fit.summary.tau_min ? noise.fit.summary.tau_min : options.fit.tau_min;
  // Bounds from the fit range only: below a raised lower bound the sensor's filters shape the curve, and a white-noise
  // bound read there would sit below what the data show at longer taus (issue 19: 0.000332 against a read-off of
  // 0.000415).
  allan::AllanCurve range = curve;
  if (noise.tau_min)
    std::erase_if(range.points, [&](const allan::AllanPoint& p) { return p.tau < *noise.tau_min * (1.0 - 1e-12); });
  for (const TermInfo& entry : term_table())
    if (!entry.kalibr_key.empty() && !noise.fit.model.has(entry.id))
      if (const auto bound = term_upper_bound(range, entry.id)) noise.upper_bounds[entry.id] = *bound;
  // B too, when the model average leaves it no interval (issue 19: every term is reported, by value or bound).
  if (!noise.fit.model.has(Term::B) && noise.fit.summary.terms_tried.contains(Term::B)) {
    bool unresolved = false;
    for (const TermInclusion& t : noise.fit.summary.inclusion) unresolved = unresolved || (t.term == Term::B && t.upper);
    if (!unresolved)
      if (const auto bound = term_upper_bound(curve, Term::B)) noise.upper_bounds[Term::B] = *bound;
  }
  if (options.datasheet) noise.datasheet = compare(*options.datasheet, noise);
  noise.tau_max = options.fit.tau_max;
  return noise;
}

nlohmann::json to_json(const AllanMinimum& minimum, const Unit& kind) {
  namespace K = noise_keys;
  nlohmann::json datasheet = nlohmann::json::object();
  const Estimate as_estimate{minimum.value, 0.0, minimum.units};
  const Estimate lo{minimum.lo, 0.0, minimum.units}, hi{minimum.hi, 0.0, minimum.units};
  const std::vector<Estimate> values = convert(Term::B, as_estimate, kind), los = convert(Term::B, lo, kind),
                              his = convert(Term::B, hi, kind);
  for (std::size_t i = 0; i < values.size(); ++i)
    datasheet[values[i].units] =
        keyed_sorted<K::allan_minimum_value>({{"value", values[i].value}, {"lo", los[i].value}, {"hi", his[i].value}});
  return keyed_sorted<K::allan_minimum>({{"value", minimum.value},
                                         {"tau", minimum.tau},
                                         {"lo", minimum.lo},
                                         {"hi", minimum.hi},
                                         {"units", minimum.units},
                                         {"averages", minimum.averages},
                                         {"rule", minimum.rule},
                                         {"B_equivalent", minimum.value / flicker_floor_factor},
                                         {"datasheet", datasheet}});
}

// On a limit of the fit's range: {"value": the limit, "bound": "lower" | "upper", "units"}, and no sigma.
nlohmann::json to_json(const Estimate& e) {
  const bool on_limit = e.limit != RangeLimit::none;
  return keyed_sorted<noise_keys::estimate>(
      {{"value", e.value},
       {"sigma", on_limit ? absent<nlohmann::json>() : nlohmann::json(e.sigma)},
       {"bound", on_limit ? nlohmann::json(std::string(to_string(e.limit))) : absent<nlohmann::json>()},
       {"units", e.units}});
}

// One function: the noise section of the fit file key by key, so the format reads top to bottom.
nlohmann::json to_json(const ChannelNoise& noise) {
  using nlohmann::json;
  namespace K = noise_keys;
  // A one-parameter term is its estimate; a term of several parameters (or a filter) an object of them by key.
  auto terms = [](const NoiseModel& model, json& out) {
    for (const auto& [term, parameters] : model.terms) {
      const TermInfo& entry = info(term);
      if (entry.parameters.size() == 1 && entry.parameters[0].key.empty()) {
        out[std::string(entry.name)] = to_json(parameters[0]);
        continue;
      }
      json object = json::object();
      for (std::size_t p = 0; p < parameters.size(); ++p)
        object[std::string(entry.parameters[p].key)] = to_json(parameters[p]);
      if (entry.role == FitRole::filter) object[std::string(K::filter_sample_interval)] = model.sample_interval;
      out[std::string(entry.name)] = object;
    }
    if (!model.sinusoids.empty()) {
      json lines = json::array();
      for (const Sinusoid& line : model.sinusoids)
        lines.push_back(keyed_sorted<K::sinusoid>({{"amplitude", to_json(line.amplitude)},
                                                   {"frequency_hz", line.frequency},
                                                   {"sample_interval", line.sample_interval}}));
      out[std::string(sinusoid_term_name)] = lines;
    }
  };
  const FitSummary& s = noise.fit.summary;
  json dropped = json::array();
  for (const DroppedTerm& d : s.dropped)
    dropped.push_back(keyed_sorted<K::dropped>({{"term", std::string(to_string(d.term))},
                                                {"why", d.why == DropReason::vanished ? "vanished" : "not_supported"},
                                                {"reason", d.reason}}));
  json candidates = json::array();
  for (const CandidateModel& c : s.candidates)
    candidates.push_back(keyed_sorted<K::average_candidate>({{"terms", to_string(c.terms)},
                                                             {"lines_hz", c.lines},
                                                             {"weight", c.weight},
                                                             {"chi2", c.chi2},
                                                             {"parameters", c.parameters}}));
  json inclusion = json::object();
  for (const TermInclusion& t : s.inclusion)
    inclusion[std::string(to_string(t.term))] =
        keyed_sorted<K::inclusion>({{"weight", t.weight},
                                    {"in_model", t.in_model},
                                    {"unresolved_upper", t.upper ? json(*t.upper) : absent<json>()},
                                    {"reason", t.reason.empty() ? absent<json>() : json(t.reason)}});
  json dropped_lines = json::array();
  for (const DroppedLine& d : s.dropped_lines)
    dropped_lines.push_back(
        keyed_sorted<K::dropped_line>({{"frequency_hz", d.frequency},
                                       {"why", d.why == DropReason::vanished ? "vanished" : "not_supported"},
                                       {"reason", d.reason}}));
  json fit =
      keyed_sorted<K::fit>({{"reduced_chi2", s.reduced_chi2},
                            {"chi2", s.chi2},
                            {"points", s.points},
                            {"parameters", s.parameters},
                            {"converged", s.converged},
                            {"iterations", s.iterations},
                            {"solves", s.solves},
                            {"termination", s.termination},
                            {"covariance_scale", s.covariance_scale},
                            {"quality", s.good ? "good" : "poor"},
                            {"p_value", s.p_value},
                            {"tau_min_reason", s.tau_min_reason.empty() ? absent<json>() : json(s.tau_min_reason)},
                            {"tau_min", noise.tau_min ? json(*noise.tau_min) : absent<json>()},
                            {"tau_max", noise.tau_max ? json(*noise.tau_max) : absent<json>()},
                            {"model_average", keyed_sorted<K::model_average>({{"terms_uncertain", s.terms_uncertain},
                                                                              {"candidates", candidates},
                                                                              {"inclusion", inclusion}})},
                            {"terms_tried", to_string(s.terms_tried)},
                            {"dropped", dropped},
                            {"dropped_lines", dropped_lines},
                            {"warnings", s.warnings},
                            {"method", noise.gmwm ? "gmwm" : "allan"},
                            {"gmwm", noise.gmwm ? to_json(*noise.gmwm) : absent<json>()}});
  terms(noise.fit.model, fit);

  json readings = json::array();
  for (const SlopeReading& r : noise.slope.readings)
    readings.push_back(keyed_sorted<K::reading>({{"term", std::string(to_string(r.term))},
                                                 {"tau", r.tau},
                                                 {"dev", r.dev},
                                                 {"local_slope", r.local_slope},
                                                 {"read_tau", r.read_tau},
                                                 {"read_dev", r.read_dev}}));
  json slope = keyed_sorted<K::slope>({{"readings", readings}, {"notes", noise.slope.notes}});
  terms(noise.slope.model, slope);

  json converted = json::object();
  const NoiseModel& m = noise.fit.model;
  // Each term's first parameter in datasheet units, its other parameters beside them under their converted keys.
  for (const auto& [term, parameters] : m.terms) {
    json entry = json::object();
    const auto unitless = [](const Estimate& e) {
      json value = to_json(e);
      value.erase("units");
      return value;
    };
    for (const Estimate& e : convert(term, parameters[0], noise.units)) entry[e.units] = unitless(e);
    if (entry.empty()) continue;
    for (std::size_t p = 1; p < parameters.size(); ++p)
      entry[std::string(info(term).parameters[p].converted_key)] = unitless(parameters[p]);
    converted[std::string(to_string(term))] = entry;
  }

  json bounds = json::object();
  for (const auto& [term, b] : noise.upper_bounds)
    bounds[std::string(to_string(term))] =
        keyed_sorted<K::upper_bound>({{"value", b.value}, {"units", b.units}, {"level", b.level}, {"tau", b.tau}});
  json kalibr = absent<json>();
  if (is_gyro(noise.units) || is_accelerometer(noise.units)) {
    const std::string prefix = is_gyro(noise.units) ? "gyroscope" : "accelerometer";
    kalibr = json::object();
    for (const TermInfo& entry : term_table()) {
      if (entry.kalibr_key.empty()) continue;
      const std::string key = prefix + "_" + std::string(entry.kalibr_key);
      if (const auto value = m.get(entry.id))
        kalibr[key] = kalibr_density(value->value, noise.units);
      else if (const auto bound = noise.upper_bounds.find(entry.id); bound != noise.upper_bounds.end())
        kalibr[key + "_upper_bound"] = kalibr_density(bound->second.value, noise.units);
    }
  }
  return keyed_sorted<K::noise>(
      {{"units", noise.units.text()},
       {"kind", std::string(kind_name(noise.units))},
       {"fit", fit},
       {"slope", slope},
       {"converted", converted},
       {"allan_minimum", noise.allan_minimum ? to_json(*noise.allan_minimum, noise.units) : absent<json>()},
       {"upper_bounds", bounds.empty() ? absent<json>() : bounds},
       {"datasheet", noise.datasheet.empty() ? absent<json>() : to_json(noise.datasheet)},
       {"spectrum", noise.spectrum ? to_json(*noise.spectrum) : absent<json>()},
       {"kalibr", kalibr}});
}

std::string format_table(const std::vector<ChannelNoise>& channels) {
  std::ostringstream out;
  for (const ChannelNoise& noise : channels) {
    const FitSummary& s = noise.fit.summary;
    out << "noise model " << noise.channel << " [" << noise.units << "]: " << (noise.gmwm ? "GMWM on " : "fit of ") << s.points
        << (noise.gmwm ? " levels, " : " points, ")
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
    // One row per term the fit or the slope method has (its first parameter), its other parameters on lines below;
    // a filter is one line.
    for (const TermInfo& entry : term_table()) {
      const std::optional<Estimate> fitted = f.get(entry.id), read = sl.get(entry.id);
      if (entry.role == FitRole::filter) {
        if (fitted)
          out << "  " << entry.name << std::string(entry.name.size() < 4 ? 4 - entry.name.size() : 0, ' ') << " "
              << entry.parameters[0].text << " " << with_sigma(*fitted) << " "
              << native_units(entry.id, noise.units.text()) << entry.table_note << "\n";
        continue;
      }
      if (!fitted && !read) continue;
      std::string datasheet;
      if (fitted)
        for (const Estimate& e : convert(entry.id, *fitted, noise.units))
          datasheet += (datasheet.empty() ? "" : ", ") + format_number(e.value, digits::measured) + " " + e.units;
      std::snprintf(line, sizeof line, "  %-4s %-26s %-26s %-18s %s\n", std::string(entry.name).c_str(),
                    fitted ? with_sigma(*fitted).c_str() : "-", read ? with_sigma(*read).c_str() : "-",
                    native_units(entry.id, noise.units.text()).c_str(), datasheet.c_str());
      out << line;
      for (std::size_t p = 1; p < entry.parameters.size(); ++p)
        if (const std::optional<Estimate> more = f.get(entry.id, p))
          out << "  " << entry.name << " " << entry.parameters[p].text << " " << with_sigma(*more) << " "
              << native_units(entry.id, noise.units.text(), p) << "\n";
    }
    for (const Sinusoid& sine : f.sinusoids)
      out << "  SIN  sinusoid at " << format_number(sine.frequency, digits::measured)
          << " Hz (from the spectrum): amplitude " << with_sigma(sine.amplitude) << " " << noise.units << "\n";
    out << allan_minimum_line(noise) << spectrum_lines(noise) << format_datasheet(noise.datasheet);
    for (const DroppedTerm& d : s.dropped) out << "  dropped " << to_string(d.term) << ": " << d.reason << "\n";
    for (const DroppedLine& d : s.dropped_lines)
      out << "  dropped the line at " << format_number(d.frequency, digits::measured) << " Hz: " << d.reason << "\n";
    out << model_average_lines(noise);
    if (noise.gmwm) out << gmwm_lines(*noise.gmwm);
    for (const std::string& w : s.warnings) out << "  warning: " << w << "\n";
  }
  return out.str();
}

}  // namespace imutk::noise
