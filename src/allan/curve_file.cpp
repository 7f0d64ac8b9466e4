#include "imutk/allan/curve_file.hpp"

#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

using Json = nlohmann::ordered_json;
using json_input::Node;

// Where a ROS / MCAP / ULog log's samples came from; null for text and MAT files.
Json recording_json(const CurveFileInput& input) {
  if (!input.recording) return nullptr;
  const auto& recording = *input.recording;
  return {{"format", recording.format},
          {"topic", recording.topic},
          {"message_type", recording.message_type},
          {"messages", recording.messages},
          {"time_source", recording.time_source},
          {"rate_hz", input.rate_hz},
          {"note", recording.note}};
}

// The first max_listed_gaps gaps (the count is "gaps"): where each is and how long.
Json gap_list_json(const io::TimingReport& timing) {
  Json list = Json::array();
  for (std::size_t i = 0; i < timing.gap_list.size() && i < max_listed_gaps; ++i) {
    const io::Gap& gap = timing.gap_list[i];
    list.push_back({{"sample", gap.sample},
                    {"at_s", gap.at_s},
                    {"length_s", gap.length_s},
                    {"missing_samples", gap.missing_samples}});
  }
  return list;
}

}  // namespace

Json to_json(const CurveFileInput& input) {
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

Json to_json(const CurveFileResult& result, double confidence) {
  const AllanCurve& curve = result.curve;
  Json points = Json::array();
  for (const auto& p : curve.points)
    points.push_back({{"tau", p.tau},
                      {"m", p.m},
                      {"n", p.n},
                      {"dev", p.dev},
                      {"lo", p.lo},
                      {"hi", p.hi},
                      {"alpha", p.alpha},
                      {"edf", p.edf}});
  return {{"channel", curve.channel},
          {"units", curve.units},
          {"deviation", to_string(curve.deviation)},
          {"data_type", to_string(curve.data_type)},
          {"confidence", confidence},
          {"noise_id", result.noise_id},
          {"points", points}};
}

// Kept whole: the input's keys in the order they are written, beside the writer above.
CurveFileInput input_from(const Node& input) {
  input.only_keys({"path",
                   "samples",
                   "rate_hz",
                   "duration_s",
                   "first_time_s",
                   "last_time_s",
                   "gaps",
                   "total_gap_s",
                   "gap_list",
                   "gaps_analysed_across",
                   "has_time",
                   "median_step_s",
                   "min_step_s",
                   "max_step_s",
                   "jitter_rms_s",
                   "longest_gap_samples",
                   "longest_gap_s",
                   "non_increasing",
                   "segment_first_sample",
                   "segment_samples",
                   "channels",
                   "channel_means",
                   "skipped_columns",
                   "recording",
                   "read_s",
                   "compute_s"});
  CurveFileInput out;
  io::TimingReport& timing = out.timing;
  const auto count = [&](const char* key) { return input.has(key) ? input.at(key).count() : std::size_t{0}; };
  out.path = input.string_or("path", "");
  out.samples = count("samples");
  out.rate_hz = input.number_or("rate_hz", 0.0);
  out.duration_s = input.number_or("duration_s", 0.0);
  timing.gaps = count("gaps");
  timing.total_gap_s = input.number_or("total_gap_s", 0.0);
  if (const auto list = input.find("gap_list"))
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Node gap = (*list)[i];
      gap.only_keys({"sample", "at_s", "length_s", "missing_samples"});
      timing.gap_list.push_back({gap.at("sample").count(), gap.at("at_s").number(), gap.at("length_s").number(),
                                 gap.at("missing_samples").count()});
    }
  if (const auto first = input.find("first_time_s")) {
    out.has_times = true;
    out.first_time_s = first->number();
    out.last_time_s = input.at("last_time_s").number();
  }
  out.gaps_analysed_across = input.boolean_or("gaps_analysed_across", false);
  timing.has_time = input.boolean_or("has_time", timing.has_time);
  timing.median_step_s = input.number_or("median_step_s", 0.0);
  timing.min_step_s = input.number_or("min_step_s", 0.0);
  timing.max_step_s = input.number_or("max_step_s", 0.0);
  timing.jitter_rms_s = input.number_or("jitter_rms_s", 0.0);
  timing.longest_gap_samples = count("longest_gap_samples");
  timing.longest_gap_s = input.number_or("longest_gap_s", 0.0);
  timing.non_increasing = count("non_increasing");
  timing.segment_first_sample = count("segment_first_sample");
  timing.segment_samples = count("segment_samples");
  if (const auto channels = input.find("channels")) out.channels = channels->strings();
  if (const auto means = input.find("channel_means")) out.channel_means = means->numbers();
  if (const auto skipped = input.find("skipped_columns")) out.skipped_columns = skipped->strings();
  if (const auto recording = input.find("recording")) {
    recording->only_keys({"format", "topic", "message_type", "messages", "time_source", "rate_hz", "note"});
    out.recording = io::RecordingSource{
        recording->string_or("format", ""),       recording->string_or("topic", ""),
        recording->string_or("message_type", ""), recording->has("messages") ? recording->at("messages").count() : 0,
        recording->string_or("time_source", ""),  recording->string_or("note", "")};
  }
  out.read_s = input.number_or("read_s", 0.0);
  out.compute_s = input.number_or("compute_s", 0.0);
  return out;
}

CurveFileResult result_from(const Node& result, double rate_hz, const std::vector<std::string>& extra) {
  std::vector<std::string> keys = {"channel", "units", "deviation", "data_type", "confidence", "noise_id", "points"};
  keys.insert(keys.end(), extra.begin(), extra.end());
  result.only_keys(keys);
  CurveFileResult out;
  AllanCurve& curve = out.curve;
  curve.channel = result.at("channel").string();
  curve.units = result.string_or("units", "");
  curve.rate_hz = rate_hz;
  try {
    if (const auto deviation = result.find("deviation")) curve.deviation = parse_deviation(deviation->string());
    if (const auto data_type = result.find("data_type")) curve.data_type = parse_data_type(data_type->string());
  } catch (const UsageError& error) {
    result.fail(error.what());
  }
  if (const auto points = result.find("points"))
    for (std::size_t i = 0; i < points->size(); ++i) {
      const Node p = (*points)[i];
      p.only_keys({"tau", "m", "n", "dev", "lo", "hi", "alpha", "edf"});
      curve.points.push_back({p.at("tau").number(), static_cast<long>(p.at("m").count()),
                              p.has("n") ? static_cast<long>(p.at("n").count()) : 0L, p.at("dev").number(),
                              p.number_or("lo", 0.0), p.number_or("hi", 0.0),
                              p.has("alpha") ? static_cast<int>(p.at("alpha").integer()) : 0, p.number_or("edf", 0.0)});
    }
  out.noise_id = result.string_or("noise_id", "");
  return out;
}

double root_confidence(const Node& root, int newest, std::string_view format) {
  (void)json_input::schema_version(root, newest, format);
  root.only_keys({"schema_version", "input", "results"});
  const Node results = root.at("results");
  if (results.size() == 0) results.fail("must be a non-empty array");
  return results[0].number_or("confidence", CurveFile{}.confidence);
}

CurveFileInput describe_input(const std::string& path, const io::ImuLog& log, double read_s, double compute_s) {
  CurveFileInput input;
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

Json to_json(const CurveFile& file) {
  Json results = Json::array();
  for (const CurveFileResult& result : file.results) results.push_back(to_json(result, file.confidence));
  return {{"schema_version", curve_file_schema_version}, {"input", to_json(file.input)}, {"results", results}};
}

CurveFile read_curve_file(std::string_view text, const std::string& source) {
  return json_input::read(text, source, [](const Node& root) {
    CurveFile file;
    file.confidence = root_confidence(root, curve_file_schema_version, "Allan curves");
    if (const auto input = root.find("input")) file.input = input_from(*input);
    const Node results = root.at("results");
    for (std::size_t i = 0; i < results.size(); ++i) {
      if (results[i].has("noise"))
        results[i].at("noise").fail("is a noise fit: read the file as one (noise/fit_file.hpp, qr-tune --noise)");
      file.results.push_back(result_from(results[i], file.input.rate_hz));
    }
    return file;
  });
}

}  // namespace imutk::allan
