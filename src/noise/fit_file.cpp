#include "imutk/noise/fit_file.hpp"

#include <algorithm>

#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::noise {
namespace {

using Json = nlohmann::ordered_json;
using json_input::Node;

Json result_json(const FitFileResult& result, double confidence) {
  Json out = allan::to_json(allan::CurveFileResult{result.curve, result.noise_id}, confidence);
  if (result.noise) out["noise"] = Json(to_json(*result.noise));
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

}  // namespace

nlohmann::ordered_json to_json(const FitFile& file) {
  Json results = Json::array();
  for (const FitFileResult& result : file.results) results.push_back(result_json(result, file.confidence));
  return {{"schema_version", fit_file_schema_version}, {"input", allan::to_json(file.input)}, {"results", results}};
}

NoiseFitFile read_fit_file(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const Node& root) {
    NoiseFitFile file;
    file.confidence = allan::root_confidence(root, fit_file_schema_version, "noise fit");
    if (const auto input = root.find("input")) file.input = allan::input_from(*input);
    if (file.input.rate_hz > 0.0) file.context.log_rate_hz = file.input.rate_hz;
    const Node results = root.at("results");
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Node result = results[i];
      file.curves.push_back(allan::result_from(result, file.input.rate_hz, {"noise"}));
      file.models.push_back(model(result));
      file.context.channels.push_back(channel_summary(result, result.at("noise")));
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
