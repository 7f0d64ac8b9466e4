// allan-variance: Allan-family deviations with confidence bounds for every channel of an IMU log.
//
// Layout, so that later options are additive: Options (every flag) -> add_options (CLI11) -> Request (the
// validated, parsed options, built before any file is read) -> read + compute -> one formatter per --format (JSON
// through noise/fit_file's to_json; table and csv from the same per-result loop).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "imutk/allan/batch.hpp"
#include "imutk/allan/curve_text.hpp"
#include "imutk/allan/deviation.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/log_formats.hpp"
#include "imutk/io/option_text.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/io/timing.hpp"
#include "imutk/noise/fit_file.hpp"
#include "noise_fit.hpp"
#include "recording_options.hpp"

namespace {

using imutk::UsageError;
namespace allan = imutk::allan;
namespace io = imutk::io;

struct Options {
  std::string log;
  std::vector<std::string> columns;
  std::string variable;
  std::string time_column;
  std::string time_unit;
  std::optional<double> rate_hz;
  std::string scale;
  std::string units;
  std::string data_type = "rate";
  std::vector<std::string> deviations{"oadev"};
  std::string taus = "octave";
  double confidence = 0.683;
  std::string noise_id = "monotone";
  std::string format = "table";
  std::string output = "-";
  bool quiet = false;
  bool accept_gaps = false;
  bool strict_gaps = false;
  imutk::cli::RecordingFlags recording;  // --topic, --message, --time-source
  imutk::cli::noise_fit::Options noise;  // --fit, --fit-range, --terms, --plot, --kalibr (issue 3)
};

void add_options(CLI::App& app, Options& options) {
  app.add_option("LOG", options.log, "log file: " + imutk::io::log_formats_help() + ", or - for standard input")
      ->required();
  app.add_option("--columns", options.columns, "channels a,b,c (default: every numeric column except time)")
      ->delimiter(',');
  app.add_option("--variable", options.variable, "variable to read from a .mat file");
  app.add_option("--time-column", options.time_column, "time column name (default: found by name; 'none': no time)");
  app.add_option("--time-unit", options.time_unit, "unit of the time column: s, ms, us or ns");
  app.add_option("--rate", options.rate_hz, "sample rate [Hz] (default: from the time column)");
  app.add_option("--scale", options.scale, "F (every channel) or col=F,... (per channel); F may be a ratio, e.g. 1/131");
  app.add_option("--units", options.units, "units after scaling: one for all (deg/s) or col=unit,... (gx=deg/s,ax=g)");
  app.add_option("--data-type", options.data_type, "rate (frequency-type, e.g. gyro deg/s) or angle (phase-type)")
      ->capture_default_str();
  app.add_option("--deviation", options.deviations, "oadev[,adev,mdev,hdev,ohdev,tdev,totdev]")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--taus", options.taus, "octave, decade, all, log:N, or taus in seconds t1,t2,...")
      ->capture_default_str();
  app.add_option("--confidence", options.confidence, "two-sided confidence level of the bounds, in (0, 1)")
      ->check(imutk::cli::confidence_level())
      ->capture_default_str();
  app.add_option("--noise-id", options.noise_id,
                 "noise identification: monotone (below 100 averages alpha may not rise above the last reading "
                 "made with more) or stable32 (Stable32's own rule, for comparison with it)")
      ->check(CLI::IsMember({"monotone", "stable32"}))
      ->capture_default_str();
  app.add_option("--format", options.format, "table, json or csv")
      ->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();
  app.add_option("-o,--output", options.output, "output file, written atomically (default: standard output)");
  app.add_flag("-q,--quiet", options.quiet, "no progress display");
  auto* accept = app.add_flag("--accept-gaps", options.accept_gaps,
                              "analyse only the longest continuous segment (also past backwards time steps)");
  app.add_flag("--strict-gaps", options.strict_gaps,
               "fail on a gap in the time column (default: analyse all the data, no difference across a gap)")
      ->excludes(accept);
  imutk::cli::add_recording_options(app, options.recording);
  imutk::cli::noise_fit::add_options(app, options.noise);
}

// ---- parsing the options (no file is touched) ----

// Everything the run needs, validated before the (possibly long) read.
struct Request {
  io::ReadOptions read;
  allan::DataType data_type = allan::DataType::rate;
  std::vector<allan::Deviation> deviations;
  allan::TauGrid taus;
  allan::DeviationOptions deviation;
  std::optional<imutk::noise::ChannelNoiseOptions> noise;  // with --fit
};

Request make_request(const Options& options) {
  Request request;
  request.read.columns = options.columns;
  request.read.variable = options.variable;
  request.read.time_column = options.time_column;
  if (!options.time_unit.empty()) request.read.time_unit = io::parse_time_unit(options.time_unit);
  imutk::cli::require_finite({{"--rate", options.rate_hz}});
  imutk::cli::require_positive({{"--rate", options.rate_hz}});
  request.read.rate_hz = options.rate_hz;
  io::parse_scale(options.scale, request.read);
  io::parse_units(options.units, request.read);
  request.read.accept_gaps = options.accept_gaps;
  request.read.keep_gaps = !options.strict_gaps;  // gaps are analysed around (allan/segmented.hpp)
  imutk::cli::apply_recording_options(options.recording, request.read);
  request.read.keep_time = false;  // timing is analysed while reading; the column itself is not needed after
  request.data_type = allan::parse_data_type(options.data_type);
  for (const auto& name : options.deviations) {
    const auto deviation = allan::parse_deviation(name);
    if (std::find(request.deviations.begin(), request.deviations.end(), deviation) == request.deviations.end())
      request.deviations.push_back(deviation);
  }
  if (request.deviations.empty()) throw UsageError("--deviation needs at least one name");
  request.taus = allan::TauGrid::parse(options.taus);
  request.deviation.confidence = options.confidence;
  request.deviation.noise_id = allan::parse_noise_id_rule(options.noise_id);
  request.noise = imutk::cli::noise_fit::make_request(options.noise, request.deviations);
  return request;
}

// ---- computing ----

struct Analysis {
  io::ImuLog log;                         // its channels' samples are gone after the deviations (integrated in place)
  imutk::allan::CurveFileInput input;     // described before the samples go
  std::vector<allan::AllanCurve> curves;  // channel-major: every deviation of channel 1, then channel 2, ...
  std::vector<std::optional<imutk::noise::ChannelNoise>> noise;  // per curve, with --fit (adev/oadev curves)
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Analysis analyse(const Options& options, const Request& request, const imutk::ProgressCallback& progress) {
  Analysis analysis;
  auto start = std::chrono::steady_clock::now();
  io::ReadOptions read = request.read;
  read.progress = [&](double fraction, std::string_view) {
    imutk::report_progress(progress, 0.4 * fraction, "reading");
  };
  analysis.log = io::read_log(options.log, read);  // "-" reads standard input
  const double read_s = seconds_since(start);
  imutk::cli::print_recording_note(analysis.log, "allan-variance");
  if (!(analysis.log.rate_hz > 0.0))
    throw UsageError("'" + options.log + "' has no time column to derive the sample rate from: give --rate HZ");

  analysis.input = imutk::allan::describe_input(options.log, analysis.log, read_s, 0.0);  // reads the samples
  start = std::chrono::steady_clock::now();
  std::vector<allan::ChannelInput> channels;
  for (const auto& channel : analysis.log.channels)
    channels.push_back(
        {channel.name, channel.units, channel.samples, analysis.log.rate_hz, request.data_type, analysis.log.breaks});
  allan::BatchOptions batch;
  batch.deviations = request.deviations;
  batch.taus = request.taus;
  batch.deviation = request.deviation;
  const auto on_progress = [&](double fraction, std::string_view stage) {
    imutk::report_progress(progress, 0.4 + 0.6 * fraction, stage);
  };
  // The fit's sample stage, once the samples pass the checks and before they are integrated in place (issue 25).
  std::vector<imutk::noise::SampleNoise> from_samples;
  const auto take_from_samples = [&](const std::vector<allan::ChannelInput>& checked) {
    if (request.noise) from_samples = imutk::noise::channel_sample_noise(checked, *request.noise);
  };
  std::vector<std::vector<double>> samples;
  for (auto& channel : analysis.log.channels) samples.push_back(std::move(channel.samples));
  analysis.curves = allan::compute_all(std::move(channels), std::move(samples), batch, on_progress, take_from_samples);
  if (request.noise) analysis.noise = imutk::noise::curve_noise(analysis.curves, *request.noise, from_samples);
  analysis.input.compute_s = seconds_since(start);
  return analysis;
}

// ---- output ----

std::string format_json(const Options& options, const Analysis& analysis) {
  imutk::noise::FitFile file;
  file.input = analysis.input;
  file.confidence = options.confidence;
  for (std::size_t i = 0; i < analysis.curves.size(); ++i)
    file.results.push_back(imutk::noise::fit_file_result(analysis.curves[i], options.noise_id,
                                                         i < analysis.noise.size() ? analysis.noise[i] : std::nullopt));
  return imutk::noise::to_json(file).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string format_table(const Options& options, const Analysis& analysis) {
  const auto& log = analysis.log;
  std::string out;
  char line[256];
  // The path goes in separately: a fixed buffer would cut a long one.
  std::snprintf(line, sizeof line, ": %zu samples at %.6g Hz (%.6g s), %zu gaps; confidence %.4g, %s noise id\n",
                analysis.input.samples, log.rate_hz, analysis.input.duration_s, log.timing.gaps, options.confidence,
                options.noise_id.c_str());
  out += "# " + options.log + line;
  if (log.timing.gaps > 0)
    out += std::string("# ") + (log.breaks.empty() ? "" : "analysed across ") + io::describe_gaps(log.timing) + "\n";
  if (!log.breaks.empty())  // the figures of test/allan/segmented_coverage_test.cpp (README, "Gaps")
    out += "# bounds across gaps take the segments as independent: for flicker FM they are narrower than the spread "
           "(simulated, 4 gaps: 68.3 % bounds covered 66-73 %, 73-74 % without gaps)\n";
  return out + allan::format_table(analysis.curves) + imutk::noise::curve_noise_table(analysis.noise);
}

std::string format_output(const Options& options, const Analysis& analysis) {
  if (options.format == "json") return format_json(options, analysis);
  if (options.format == "csv") return allan::format_csv(analysis.curves);
  return format_table(options, analysis);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Allan-family deviations (NIST SP 1065) with Greenhall-Riley confidence bounds for each channel of "
               "an IMU log.\nExample: allan-variance log.csv --columns gx,gy,gz --deviation oadev,mdev --format json "
               "-o allan.json",
               "allan-variance"};
  Options options;
  add_options(app, options);
  imutk::cli::add_version(app);
  return imutk::cli::run(app, argc, argv, [&] {
    imutk::cli::require_output_folders({options.output, options.noise.plot, options.noise.kalibr, options.noise.vins});
    const Request request = make_request(options);
    const auto progress = imutk::cli::progress_bar(options.quiet);
    const Analysis analysis = analyse(options, request, progress);
    // The side files first: a refused Kalibr file (exit 3) leaves no output at all.
    imutk::noise::write_curve_noise_files(imutk::cli::noise_fit::files(options.noise), analysis.curves, analysis.noise,
                                          analysis.log.rate_hz);
    imutk::cli::write_output(options.output, format_output(options, analysis));
    imutk::cli::noise_fit::report_quality(options.noise, analysis.noise);
  });
}
