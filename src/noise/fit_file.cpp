#include "imutk/noise/fit_file.hpp"

#include <algorithm>

#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/core/number_format.hpp"

namespace imutk::noise {
namespace {

using Json = nlohmann::ordered_json;
using json_input::Node;

// Where a ROS / MCAP / ULog log's samples came from; null for text and MAT files.
Json recording_json(const FitFileInput& input) {
  if (!input.recording) return nullptr;
  const auto& recording = *input.recording;
  return {{"format", recording.format},           {"topic", recording.topic},
          {"message_type", recording.message_type}, {"messages", recording.messages},
          {"time_source", recording.time_source},   {"rate_hz", input.rate_hz},
          {"note", recording.note}};
}

// The first max_listed_gaps gaps (the count is "gaps"): where each is and how long.
Json gap_list_json(const io::TimingReport& timing) {
  Json list = Json::array();
  for (std::size_t i = 0; i < timing.gap_list.size() && i < max_listed_gaps; ++i) {
    const io::Gap& gap = timing.gap_list[i];
    list.push_back({{"sample", gap.sample}, {"at_s", gap.at_s}, {"length_s", gap.length_s},
                    {"missing_samples", gap.missing_samples}});
  }
  return list;
}

Json input_json(const FitFileInput& input) {
  const io::TimingReport& timing = input.timing;
  return {{"path", input.path},
          {"samples", input.samples},
          {"rate_hz", input.rate_hz},
          {"duration_s", input.duration_s},
          {"first_time_s", input.has_times ? Json(input.first_time_s) : Json(nullptr)},
          {"last_time_s", input.has_times ? Json(input.last_time_s) : Json(nullptr)},
          {"gaps", timing.gaps},
          {"total_gap_s", timing.total_gap_s},
          {"gap_list", gap_list_json(timing)},
          {"gaps_analysed_across", input.gaps_analysed_across},
          {"has_time", timing.has_time},
          {"median_step_s", timing.median_step_s},
          {"min_step_s", timing.min_step_s},
          {"max_step_s", timing.max_step_s},
          {"jitter_rms_s", timing.jitter_rms_s},
          {"longest_gap_samples", timing.longest_gap_samples},
          {"longest_gap_s", timing.longest_gap_s},
          {"non_increasing", timing.non_increasing},
          {"segment_first_sample", timing.segment_first_sample},
          {"segment_samples", timing.segment_samples},
          {"channels", input.channels},
          {"channel_means", input.channel_means},
          {"skipped_columns", input.skipped_columns},
          {"recording", recording_json(input)},
          {"read_s", input.read_s},
          {"compute_s", input.compute_s}};
}

Json result_json(const FitFileResult& result, double confidence) {
  const allan::AllanCurve& curve = result.curve;
  Json points = Json::array();
  for (const auto& p : curve.points)
    points.push_back({{"tau", p.tau}, {"m", p.m}, {"n", p.n}, {"dev", p.dev}, {"lo", p.lo}, {"hi", p.hi},
                      {"alpha", p.alpha}, {"edf", p.edf}});
  Json out{{"channel", curve.channel},
           {"units", curve.units},
           {"deviation", allan::to_string(curve.deviation)},
           {"data_type", allan::to_string(curve.data_type)},
           {"confidence", confidence},
           {"noise_id", result.noise_id},
           {"points", points}};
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

// The input section as input_json writes it; keys that files of the previous release lack keep their defaults.
FitFileInput input_from(const Node& input) {
  FitFileInput out;
  io::TimingReport& timing = out.timing;
  const auto count = [&](const char* key) { return static_cast<std::size_t>(input.number_or(key, 0.0)); };
  out.path = input.string_or("path", "");
  out.samples = count("samples");
  out.rate_hz = input.number_or("rate_hz", 0.0);
  out.duration_s = input.number_or("duration_s", 0.0);
  timing.gaps = count("gaps");
  timing.total_gap_s = input.number_or("total_gap_s", 0.0);
  if (const auto list = input.find("gap_list"))
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Node gap = (*list)[i];
      timing.gap_list.push_back({static_cast<std::size_t>(gap.at("sample").number()), gap.at("at_s").number(),
                                 gap.at("length_s").number(),
                                 static_cast<std::size_t>(gap.at("missing_samples").number())});
    }
  if (const auto first = input.find("first_time_s")) {
    out.has_times = true;
    out.first_time_s = first->number();
    out.last_time_s = input.at("last_time_s").number();
  }
  if (const auto across = input.find("gaps_analysed_across")) out.gaps_analysed_across = across->boolean();
  if (const auto has_time = input.find("has_time")) timing.has_time = has_time->boolean();
  timing.median_step_s = input.number_or("median_step_s", 0.0);
  timing.min_step_s = input.number_or("min_step_s", 0.0);
  timing.max_step_s = input.number_or("max_step_s", 0.0);
  timing.jitter_rms_s = input.number_or("jitter_rms_s", 0.0);
  timing.longest_gap_samples = count("longest_gap_samples");
  timing.longest_gap_s = input.number_or("longest_gap_s", 0.0);
  timing.non_increasing = count("non_increasing");
  timing.segment_first_sample = count("segment_first_sample");
  timing.segment_samples = count("segment_samples");
  if (const auto channels = input.find("channels")) out.channels = channels->get<std::vector<std::string>>();
  if (const auto means = input.find("channel_means")) out.channel_means = means->get<std::vector<double>>();
  if (const auto skipped = input.find("skipped_columns"))
    out.skipped_columns = skipped->get<std::vector<std::string>>();
  if (const auto recording = input.find("recording"))
    out.recording = io::RecordingSource{recording->string_or("format", ""), recording->string_or("topic", ""),
                                        recording->string_or("message_type", ""),
                                        static_cast<std::size_t>(recording->number_or("messages", 0.0)),
                                        recording->string_or("time_source", ""), recording->string_or("note", "")};
  out.read_s = input.number_or("read_s", 0.0);
  out.compute_s = input.number_or("compute_s", 0.0);
  return out;
}

// A result's curve as result_json writes it (the rate is the input's: a curve does not carry its own).
allan::AllanCurve curve_from(const Node& result, double rate_hz) {
  allan::AllanCurve curve;
  curve.channel = result.at("channel").string();
  curve.units = result.string_or("units", "");
  curve.rate_hz = rate_hz;
  try {
    if (const auto deviation = result.find("deviation")) curve.deviation = allan::parse_deviation(deviation->string());
    if (const auto data_type = result.find("data_type")) curve.data_type = allan::parse_data_type(data_type->string());
  } catch (const UsageError& error) {
    result.fail(error.what());
  }
  if (const auto points = result.find("points"))
    for (std::size_t i = 0; i < points->size(); ++i) {
      const Node p = (*points)[i];
      curve.points.push_back({p.at("tau").number(), static_cast<long>(p.at("m").number()),
                              static_cast<long>(p.number_or("n", 0.0)), p.at("dev").number(), p.number_or("lo", 0.0),
                              p.number_or("hi", 0.0), static_cast<int>(p.number_or("alpha", 0.0)),
                              p.number_or("edf", 0.0)});
    }
  return curve;
}

}  // namespace

FitFileInput describe_input(const std::string& path, const io::ImuLog& log, double read_s, double compute_s) {
  FitFileInput input;
  input.path = path;
  input.samples = log.samples();
  input.rate_hz = log.rate_hz;
  input.duration_s = log.duration_s();
  input.has_times = log.has_times;
  input.first_time_s = log.first_time_s;
  input.last_time_s = log.last_time_s;
  input.gaps_analysed_across = !log.breaks.empty();
  input.timing = log.timing;
  for (const auto& channel : log.channels) {
    input.channels.push_back(channel.name);
    double sum = 0.0;
    for (double x : channel.samples) sum += x;
    input.channel_means.push_back(channel.samples.empty() ? 0.0 : sum / static_cast<double>(channel.samples.size()));
  }
  input.skipped_columns = log.skipped_columns;
  input.recording = log.recording;
  input.read_s = read_s;
  input.compute_s = compute_s;
  return input;
}

nlohmann::ordered_json to_json(const FitFile& file) {
  Json results = Json::array();
  for (const FitFileResult& result : file.results) results.push_back(result_json(result, file.confidence));
  return {{"schema_version", fit_file_schema_version}, {"input", input_json(file.input)}, {"results", results}};
}

NoiseFitFile read_fit_file(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const Node& root) {
    (void)json_input::schema_version(root, fit_file_schema_version, "noise fit");
    NoiseFitFile file;
    if (const auto input = root.find("input")) file.input = input_from(*input);
    if (file.input.rate_hz > 0.0) file.context.log_rate_hz = file.input.rate_hz;
    const Node results = root.at("results");
    if (!results.value().is_array() || results.value().empty()) results.fail("must be a non-empty array");
    file.confidence = results[0].number_or("confidence", file.confidence);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Node result = results[i];
      file.curves.push_back({curve_from(result, file.input.rate_hz), result.string_or("noise_id", "")});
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
