#include "imutk/noise/fit_file.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/core/key_table.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/noise/gmwm_report.hpp"
#include "imutk/noise/terms.hpp"

namespace imutk::noise {
namespace {

using Json = nlohmann::ordered_json;
using json_input::Node;

Json result_json(const FitFileResult& result, double confidence) {
  Json out = allan::to_json(allan::CurveFileResult{result.curve, result.noise_id}, confidence);
  if (result.noise) out["noise"] = result.noise->json;
  return out;
}

// Every estimate in the file (noise coefficients, Gauss-Markov sigma and time, low-pass bandwidth) and its sigma is
// a magnitude: a negative one is refused here, where the file can be named, not by the command that uses it.
Estimate estimate(const Node& node) {
  Estimate e;
  const Node value = node.at("value");
  e.value = value.number();
  if (e.value < 0.0) value.fail("must not be negative (a noise magnitude), got " + value.value().dump());
  if (const auto sigma = node.find("sigma")) {
    e.sigma = sigma->number();
    if (e.sigma < 0.0) sigma->fail("must not be negative, got " + sigma->value().dump());
  }
  if (const auto units = node.find("units")) e.units = units->string();
  if (const auto bound = node.find("bound")) {
    const std::string side = bound->string();
    if (side != "lower" && side != "upper") bound->fail("must be \"lower\" or \"upper\", got " + bound->value().dump());
    e.limit = side == "lower" ? RangeLimit::lower : RangeLimit::upper;
  }
  return e;
}

// The fit's terms by their entries: a one-parameter term is its estimate, one of several an object of them by key
// (a filter also carries the sample interval it was fitted at); an entry's legacy name is read too ("gauss_markov").
NoiseModel model(const Node& result) {
  NoiseModel model;
  model.channel = result.at("channel").string();
  const Node noise = result.at("noise");
  // The channel's units: results[].units, else the noise object's own.
  model.units = result.has("units") ? result.at("units").string() : noise.at("units").string();
  const Node fit = noise.at("fit");
  if (!fit.value().is_object()) fit.fail("must be an object");
  for (const TermInfo& entry : term_table()) {
    std::optional<Node> term;
    for (std::string_view key : {entry.name, entry.legacy_name})
      if (!term && !key.empty()) term = fit.find(std::string(key).c_str());
    if (!term) continue;
    std::vector<Estimate> parameters;
    for (const ParameterInfo& p : entry.parameters)
      parameters.push_back(estimate(p.key.empty() ? *term : term->at(std::string(p.key).c_str())));
    if (entry.role == FitRole::filter) model.sample_interval = term->number_or("sample_interval", 0.0);
    model.set(entry.id, std::move(parameters));
  }
  // The sinusoids (SIN: not a table entry, one object per line; files of the previous release lack sample_interval,
  // which then leaves the continuous-average form of its variance).
  if (const auto lines = fit.find(std::string(sinusoid_term_name).c_str()))
    for (std::size_t i = 0; i < lines->size(); ++i) {
      const Node line = (*lines)[i];
      const double frequency = line.at("frequency_hz").number();
      if (!(frequency > 0.0)) line.at("frequency_hz").fail("must be a positive frequency");
      const double interval = line.number_or("sample_interval", 0.0);
      if (interval < 0.0) line.at("sample_interval").fail("must not be negative");
      model.sinusoids.push_back({estimate(line.at("amplitude")), frequency, interval});
    }
  return model;
}

Term term_from(const Node& node) {
  const std::string name = node.string();
  if (const auto term = term_named(name)) return *term;
  node.fail("is no noise term: '" + name + "'");
}

std::optional<UpperBound> upper_bound(const Node& bounds, const char* key) {
  const auto bound = bounds.find(key);
  if (!bound) return std::nullopt;
  return UpperBound{bound->at("value").number(), bound->at("tau").number(), bound->number_or("level", 0.95),
                    bound->string_or("units", "")};
}

FitFileChannel channel_summary(const Node& result, const Node& noise) {
  FitFileChannel out;
  out.channel = result.at("channel").string();
  const Node fit = noise.at("fit");
  if (const auto quality = fit.find("quality")) {
    const std::string text = quality->string();
    if (text != "good" && text != "poor") quality->fail("must be \"good\" or \"poor\"");
    out.good = text == "good";
  }
  out.p_value = fit.number_or("p_value", 1.0);
  out.reduced_chi2 = fit.number_or("reduced_chi2", 0.0);
  if (const auto tried = fit.find("terms_tried")) {
    try {
      out.terms_tried = parse_terms(tried->string());
    } catch (const UsageError& error) {
      tried->fail(error.what());
    }
  }
  if (const auto dropped = fit.find("dropped"))
    for (std::size_t i = 0; i < dropped->size(); ++i) {
      const Node d = (*dropped)[i];
      DroppedTerm term{term_from(d.at("term")), DropReason::not_supported, d.string_or("reason", "")};
      const std::string why = d.string_or("why", "not_supported");
      if (why != "not_supported" && why != "vanished") d.at("why").fail("must be \"not_supported\" or \"vanished\"");
      if (why == "vanished") term.why = DropReason::vanished;
      out.dropped.push_back(std::move(term));
    }
  if (const auto bounds = noise.find("upper_bounds"))
    for (const TermInfo& entry : term_table())
      if (const auto bound = upper_bound(*bounds, std::string(entry.name).c_str())) out.upper_bounds[entry.id] = *bound;
  if (const auto minimum = noise.find("allan_minimum"))
    out.allan_minimum = AllanMinimum{minimum->at("value").number(), minimum->at("tau").number(),
                                     minimum->at("lo").number(),    minimum->at("hi").number(),
                                     minimum->number_or("averages", 0.0), minimum->string_or("units", ""),
                                     minimum->string_or("rule", "")};
  return out;
}

// The keys of results[].noise: each object's table is its writer's (analysis.hpp's noise_keys, spectrum.hpp's
// spectrum_keys, datasheet.hpp's datasheet_keys; the GMWM's below), so that a misspelt key at any depth is refused
// with its path rather than ignored. Objects keyed by term take the term table's names.
using Keys = std::vector<std::string>;
namespace K = noise_keys;

template <std::size_t N>
Keys keys(const json_keys::KeyTable<N>& table) {
  return {table.begin(), table.end()};
}

// The GMWM object (results[].noise.fit.gmwm), written by gmwm_report.cpp's to_json(GmwmSelection). Its tables stay
// here while issue 20 reworks that writer; a key it adds is added here.
template <class Check>
void each(const Node& array, Check check) {
  for (std::size_t i = 0; i < array.size(); ++i) check(array[i]);
}

// Objects keyed by term: only the table's names, each value checked by `check`.
template <class Check>
void check_by_term(const Node& node, Check check) {
  Keys names;
  for (const TermInfo& entry : term_table()) names.emplace_back(entry.name);
  node.only_keys(names);
  for (const auto& [name, value] : node.members()) check(value);
}

void check_estimate(const Node& node) { node.only_keys(K::estimate); }

void check_term(const TermInfo& entry, const Node& term) {
  if (entry.parameters.size() == 1 && entry.parameters[0].key.empty()) {
    check_estimate(term);
    return;
  }
  Keys keys;
  for (const ParameterInfo& p : entry.parameters) keys.emplace_back(p.key);
  if (entry.role == FitRole::filter) keys.emplace_back(K::filter_sample_interval);
  term.only_keys(keys);
  for (const ParameterInfo& p : entry.parameters)
    if (const auto parameter = term.find(p.key)) check_estimate(*parameter);
}

// A model's terms (fit and slope) by name or legacy name, the sinusoids under SIN, beside the owner's `keys`.
void check_model(const Node& model, Keys keys) {
  for (const TermInfo& entry : term_table())
    for (std::string_view name : {entry.name, entry.legacy_name})
      if (!name.empty()) keys.emplace_back(name);
  keys.emplace_back(sinusoid_term_name);
  model.only_keys(keys);
  for (const TermInfo& entry : term_table())
    for (std::string_view name : {entry.name, entry.legacy_name})
      if (!name.empty())
        if (const auto term = model.find(name)) check_term(entry, *term);
  if (const auto lines = model.find(sinusoid_term_name))
    each(*lines, [](const Node& line) {
      line.only_keys(K::sinusoid);
      check_estimate(line.at("amplitude"));
    });
}

void check_gmwm(const Node& gmwm) {
  gmwm.only_keys(gmwm_keys::gmwm);
  if (const auto levels = gmwm.find("levels")) each(*levels, [](const Node& l) { l.only_keys(gmwm_keys::level); });
  if (const auto candidates = gmwm.find("candidates"))
    each(*candidates, [](const Node& c) { c.only_keys(gmwm_keys::candidate); });
  if (const auto processes = gmwm.find("processes")) check_by_term(*processes, [](const Node&) {});
  if (const auto uncertainty = gmwm.find("uncertainty")) {
    uncertainty->only_keys(gmwm_keys::uncertainty);
    if (const auto parameters = uncertainty->find("parameters"))
      each(*parameters, [](const Node& p) { p.only_keys(gmwm_keys::parameter); });
    if (const auto diagnostic = uncertainty->find("diagnostic"))
      each(*diagnostic, [](const Node& d) { d.only_keys(gmwm_keys::diagnostic); });
  }
}

void check_fit(const Node& fit) {
  check_model(fit, keys(K::fit));
  if (const auto dropped = fit.find("dropped")) each(*dropped, [](const Node& d) { d.only_keys(K::dropped); });
  if (const auto lines = fit.find("dropped_lines")) each(*lines, [](const Node& d) { d.only_keys(K::dropped_line); });
  if (const auto average = fit.find("model_average")) {
    average->only_keys(K::model_average);
    if (const auto candidates = average->find("candidates"))
      each(*candidates, [](const Node& c) { c.only_keys(K::average_candidate); });
    if (const auto inclusion = average->find("inclusion"))
      check_by_term(*inclusion, [](const Node& t) { t.only_keys(K::inclusion); });
  }
  if (const auto gmwm = fit.find("gmwm")) check_gmwm(*gmwm);
}

// converted: per term its first parameter under each datasheet unit, its other parameters under their converted keys.
void check_converted(const Node& converted) {
  check_by_term(converted, [](const Node&) {});
  for (const TermInfo& term : term_table()) {
    const auto entry = converted.find(term.name);
    if (!entry) continue;
    Keys keys;
    for (const auto* units : {&term.gyro_units, &term.accel_units})
      for (const DatasheetUnit& unit : *units) keys.emplace_back(unit.units);
    for (std::size_t p = 1; p < term.parameters.size(); ++p) keys.emplace_back(term.parameters[p].converted_key);
    entry->only_keys(keys);
    for (const auto& [key, value] : entry->members()) value.only_keys(K::converted_value);
  }
}

void check_allan_minimum(const Node& minimum) {
  minimum.only_keys(K::allan_minimum);
  if (const auto datasheet = minimum.find("datasheet")) {
    Keys keys;
    for (const auto* units : {&info(Term::B).gyro_units, &info(Term::B).accel_units})
      for (const DatasheetUnit& unit : *units) keys.emplace_back(unit.units);
    datasheet->only_keys(keys);
    for (const auto& [key, value] : datasheet->members()) value.only_keys(K::allan_minimum_value);
  }
}

void check_spectrum(const Node& spectrum) {
  spectrum.only_keys(spectrum_keys::spectrum);
  if (const auto bands = spectrum.find("bands")) bands->only_keys(spectrum_keys::bands);
  if (const auto lines = spectrum.find("lines")) each(*lines, [](const Node& l) { l.only_keys(spectrum_keys::line); });
}

void check_kalibr(const Node& kalibr) {
  Keys keys;
  for (std::string_view prefix : {"gyroscope_", "accelerometer_"})
    for (const TermInfo& entry : term_table())
      if (!entry.kalibr_key.empty()) {
        keys.push_back(std::string(prefix) + std::string(entry.kalibr_key));
        keys.push_back(keys.back() + "_upper_bound");
      }
  kalibr.only_keys(keys);
}

void check_noise(const Node& noise) {
  noise.only_keys(K::noise);
  check_fit(noise.at("fit"));
  if (const auto slope = noise.find("slope")) {
    check_model(*slope, keys(K::slope));
    if (const auto readings = slope->find("readings")) each(*readings, [](const Node& r) { r.only_keys(K::reading); });
  }
  if (const auto converted = noise.find("converted")) check_converted(*converted);
  if (const auto minimum = noise.find("allan_minimum")) check_allan_minimum(*minimum);
  if (const auto bounds = noise.find("upper_bounds"))
    check_by_term(*bounds, [](const Node& b) { b.only_keys(K::upper_bound); });
  if (const auto datasheet = noise.find("datasheet"))
    each(*datasheet, [](const Node& r) { r.only_keys(datasheet_keys::row); });
  if (const auto spectrum = noise.find("spectrum")) check_spectrum(*spectrum);
  if (const auto kalibr = noise.find("kalibr")) check_kalibr(*kalibr);
}

}  // namespace

FitFileNoise fit_file_noise(const ChannelNoise& noise) {
  FitFileNoise out{noise.fit.model, {}, Json(to_json(noise))};
  out.model.channel = noise.channel;
  out.model.units = noise.units.text();
  const FitSummary& s = noise.fit.summary;
  out.fit = {noise.channel, s.good,    s.p_value,          s.reduced_chi2,
             s.terms_tried, s.dropped, noise.upper_bounds, noise.allan_minimum};
  return out;
}

FitFileResult fit_file_result(const allan::AllanCurve& curve, const std::string& noise_id,
                              const std::optional<ChannelNoise>& noise) {
  FitFileResult result{curve, noise_id, std::nullopt};
  if (noise) result.noise = fit_file_noise(*noise);
  return result;
}

std::vector<NoiseModel> FitFile::models() const {
  std::vector<NoiseModel> out;
  for (const FitFileResult& result : results)
    if (result.noise) out.push_back(result.noise->model);
  return out;
}

NoiseFitContext FitFile::context() const {
  NoiseFitContext out;
  if (input.rate_hz > 0.0) out.log_rate_hz = input.rate_hz;
  for (const FitFileResult& result : results)
    if (result.noise) out.channels.push_back(result.noise->fit);
  return out;
}

nlohmann::ordered_json to_json(const FitFile& file) {
  Json results = Json::array();
  for (const FitFileResult& result : file.results) results.push_back(result_json(result, file.confidence));
  return {{"schema_version", fit_file_schema_version}, {"input", allan::to_json(file.input)}, {"results", results}};
}

FitFile read_fit_file(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const Node& root) {
    FitFile file;
    file.confidence = allan::root_confidence(root, fit_file_schema_version, "noise fit");
    if (const auto input = root.find("input")) file.input = allan::input_from(*input);
    const Node results = root.at("results");
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Node result = results[i];
      allan::CurveFileResult curve = allan::result_from(result, file.input.rate_hz, {"noise"});
      const Node noise = result.at("noise");
      FitFileNoise fit{model(result), channel_summary(result, noise), noise.value()};
      check_noise(noise);
      file.results.push_back({std::move(curve.curve), std::move(curve.noise_id), std::move(fit)});
    }
    return file;
  });
}

std::vector<std::string> NoiseFitContext::poor_fits(const std::vector<std::string>& names) const {
  std::vector<std::string> out;
  for (const FitFileChannel& channel : channels) {
    if (channel.good) continue;
    if (!names.empty() && std::find(names.begin(), names.end(), channel.channel) == names.end()) continue;
    out.push_back(channel.channel + " (reduced chi^2 " + format_number(channel.reduced_chi2) + ")");
  }
  return out;
}

std::string NoiseFitContext::quality(const std::string& channel) const {
  for (const FitFileChannel& c : channels)
    if (c.channel == channel)
      return channel + ": " + (c.good ? "good" : "POOR") + " fit (reduced chi^2 " +
             format_number(c.reduced_chi2, digits::measured) + ", p = " + format_number(c.p_value, digits::measured) + ")";
  return channel + ": fit quality not stated";
}

const NoiseModel& find_channel(const std::vector<NoiseModel>& models, const std::string& channel,
                               const std::string& source) {
  std::string present;
  for (const auto& model : models) {
    if (model.channel == channel) return model;
    present += (present.empty() ? "" : ", ") + model.channel;
  }
  throw InputError(source, 0, 0, "no channel '" + channel + "' in the noise fit (it has: " + present + ")");
}

}  // namespace imutk::noise
