// qr-tune: firmware-ready Q_angle, Q_bias and R_measure for the TKJ Electronics Kalman library from measured
// noise (a noise fit plus an angle std or accelerometer fits; or one set per placement group), and an offline
// replay of the filter over a log.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/figure/figure.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/io/writer.hpp"
#include "imutk/kalman/log_replay.hpp"
#include "imutk/kalman/placement_tuning.hpp"
#include "imutk/kalman/replay_figure.hpp"
#include "imutk/kalman/tilt.hpp"
#include "imutk/kalman/tuning_io.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/stats/placement_results_file.hpp"
#include "options.hpp"
#include "recording_options.hpp"

namespace {

using nlohmann::json;
namespace kalman = imutk::kalman;
using imutk::cli::qr_tune::Options;

kalman::TuningOptions tuning_options(const Options& o) {
  kalman::TuningOptions t;
  t.rate_hz = *o.rate_hz;
  if (o.accel_bandwidth_hz) t.accel_noise_bandwidth_hz = *o.accel_bandwidth_hz;
  if (o.tilt_deg) {
    t.tilt_deg = *o.tilt_deg;
    t.tilt_source = "--tilt";
  }
  t.bias_correlation_time_s = o.bias_correlation_time_s;
  t.q_bias_override = o.replay_options.q_bias;
  return t;
}

imutk::noise::FitFile read_fit(const std::string& path) {
  return imutk::noise::read_fit_file(imutk::read_file(path), path);
}

const imutk::noise::NoiseModel& gyro_model(const std::vector<imutk::noise::NoiseModel>& models, const Options& o,
                                           const std::string& path) {
  if (!o.gyro_channel.empty()) return imutk::noise::find_channel(models, o.gyro_channel, path);
  if (models.size() == 1) return models.front();
  throw imutk::UsageError("'" + path + "' holds " + std::to_string(models.size()) +
                          " channels: choose the gyro with --gyro-channel");
}

// A poor fit of a channel the constants rest on is exit 3 unless accepted (then warned, and said in the header).
void require_good_fits(const Options& o, const imutk::noise::NoiseFitContext& context, const std::string& path,
                       const std::vector<std::string>& channels) {
  for (const std::string& poor : context.poor_fits(channels)) {
    if (!o.accept_poor_fit)
      throw imutk::InputError(path + ": the noise fit of " + poor +
                              " is poor and the constants would rest on it; give --accept-poor-fit to write them anyway");
    std::fprintf(stderr, "qr-tune: warning: %s: the noise fit of %s is poor; the tuning inherits it (accepted)\n",
                 path.c_str(), poor.c_str());
  }
}

void write_header_file(const Options& o, const std::vector<kalman::HeaderEntry>& entries, const std::string& source,
                       const std::string& gyro_fit, const std::string& accel_fit = "") {
  if (o.header.empty()) return;
  imutk::write_file_atomically(o.header, kalman::firmware_header(entries, {source, "", "KALMAN", gyro_fit, accel_fit}));
}

void emit(const Options& o, const json& document, const std::string& table) {
  if (o.format == "json")
    imutk::cli::write_output(o.output, document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  else
    imutk::cli::write_output(o.output, table);
}

void run_noise(const Options& o) {
  if (!o.rate_hz) throw imutk::UsageError("--noise needs --rate (the filter's loop rate, Hz)");
  const imutk::noise::FitFile fit = read_fit(o.noise);
  const auto models = fit.models();
  const auto& gyro = gyro_model(models, o, o.noise);
  kalman::AngleMeasurement measurement;
  std::string source = o.noise + " channel " + gyro.channel;
  if (o.angle_std) {
    measurement.angle_std_deg = *o.angle_std;
    measurement.angle_std_source = "--angle-std " + imutk::format_number(*o.angle_std);
    source += ", --angle-std " + imutk::format_number(*o.angle_std) + " deg";
  }
  if (!o.accel_channels.empty()) {
    if (o.accel_channels.size() != 2)
      throw imutk::UsageError("--accel-channels takes the two axes of the tilt formula, e.g. ay,az");
    measurement.accel_first = imutk::noise::find_channel(models, o.accel_channels[0], o.noise);
    measurement.accel_second = imutk::noise::find_channel(models, o.accel_channels[1], o.noise);
    if (!o.angle_std) source += ", accelerometers " + o.accel_channels[0] + "," + o.accel_channels[1];
  }
  if (!measurement.angle_std_deg && !measurement.accel_first)
    throw imutk::UsageError("give --angle-std or --accel-channels for R_measure");
  kalman::TuningOptions options = tuning_options(o);
  std::vector<std::string> used{gyro.channel};
  if (measurement.accel_first) used.insert(used.end(), o.accel_channels.begin(), o.accel_channels.end());
  require_good_fits(o, fit.context(), o.noise, used);
  std::string accel_fit;
  if (measurement.accel_first) {
    accel_fit = fit.context().quality(o.accel_channels[0]) + "; " + fit.context().quality(o.accel_channels[1]);
    if (!o.tilt_deg) {
      const auto tilt = kalman::mean_tilt_deg(fit.input.channels, fit.input.channel_means, o.accel_channels[0],
                                              o.accel_channels[1]);
      if (tilt) options.tilt_deg = *tilt;
      options.tilt_source = tilt ? "the log's own: atan2 of the mean " + o.accel_channels[0] + ", " + o.accel_channels[1]
                                 : "default; the noise fit holds no channel means (an older file): give --tilt";
    }
    std::fprintf(stderr, "qr-tune: R_measure at tilt %s deg (%s)\n", imutk::format_number(options.tilt_deg).c_str(),
                 options.tilt_source.c_str());
  }
  if (measurement.accel_first && !o.accel_bandwidth_hz) {
    const auto bandwidth = kalman::accel_noise_bandwidth_from_data(*measurement.accel_first, fit.context().log_rate_hz);
    if (bandwidth) options.accel_noise_bandwidth_hz = *bandwidth;
    std::fprintf(stderr, "qr-tune: warning: no --accel-bandwidth: using %s\n",
                 bandwidth
                     ? (imutk::format_number(*bandwidth) + " Hz from the data (" +
                        (measurement.accel_first->has(imutk::noise::Term::LP) ? "min(rate/2, pi/2 x the fitted low-pass)" : "the log's rate/2") + ")").c_str()
                     : "the MPU-6050 DLPF default 260 Hz (the fit file has no input.rate_hz)");
  }
  kalman::TuningFile file;
  const auto& tuning = file.single.emplace(kalman::tune(gyro, measurement, options));
  std::ostringstream table;
  table << kalman::format_tuning(tuning);
  if (o.angle_std && measurement.accel_first) {
    // Both given: the angle std sets R, the accelerometer propagation is reported beside it as a cross-check.
    kalman::AngleMeasurement accel_only = measurement;
    accel_only.angle_std_deg.reset();
    const auto propagated = kalman::tune(gyro, accel_only, options);
    file.r_measure_from_accelerometers = propagated.constants.r_measure;
    table << "cross-check: R_measure from the accelerometer fits = "
          << imutk::format_number(propagated.constants.r_measure) << " deg^2\n";
  }
  source += ", " + imutk::format_number(*o.rate_hz) + " Hz loop";
  file.source = source;
  write_header_file(o, {{"KALMAN", "", tuning}}, source, fit.context().quality(gyro.channel), accel_fit);
  emit(o, kalman::to_json(file), table.str());
}

void run_placements(const Options& o) {
  if (!o.rate_hz) throw imutk::UsageError("--placements needs --rate (the filter's loop rate, Hz)");
  if (o.gyro_noise.empty()) throw imutk::UsageError("--placements needs --gyro-noise FIT.json for Q_angle and Q_bias");
  const auto groups = imutk::stats::read_placement_results(imutk::read_file(o.placements), o.placements).groups;
  const imutk::noise::FitFile fit = read_fit(o.gyro_noise);
  const auto models = fit.models();
  const auto& gyro = gyro_model(models, o, o.gyro_noise);
  require_good_fits(o, fit.context(), o.gyro_noise, {gyro.channel});
  kalman::TuningFile file;
  file.groups = kalman::tune_placements(groups, gyro, tuning_options(o));
  file.source = o.placements + " (pooled_std per group), gyro " + gyro.channel + " from " + o.gyro_noise + ", " +
                imutk::format_number(*o.rate_hz) + " Hz loop";
  write_header_file(o, kalman::placement_header_entries(file.groups), file.source, fit.context().quality(gyro.channel));
  emit(o, kalman::to_json(file), kalman::format_placement_tunings(file.groups));
}

void run_replay(const Options& o) {
  kalman::check(o.replay_options);
  // The default outputs are named after the log: checked with the others before the log is read.
  const std::string stem = std::filesystem::path(o.replay).stem().string();
  const std::string csv = o.csv.empty() ? stem + "-kalman.csv" : o.csv;
  const std::string plot = o.plot.empty() ? stem + "-kalman.svg" : o.plot;
  imutk::cli::require_output_folders({csv, plot});
  imutk::io::ReadOptions read;
  read.columns = kalman::replay_columns(o.replay_options);
  read.rate_hz = o.rate_hz;  // checked against the time column by the reader (1 %)
  read.progress = imutk::cli::progress_bar(o.quiet);
  imutk::cli::apply_recording_options(o.recording, read);
  kalman::LogReplayOptions options = o.replay_options;
  options.progress = imutk::cli::progress_bar(o.quiet);
  const imutk::io::ImuLog log = imutk::io::read_log(o.replay, read);
  imutk::cli::print_recording_note(log, "qr-tune");
  kalman::LogReplay replay = kalman::replay_log(log, o.replay, options);
  replay.series.source = csv;
  if (csv != "none") {
    imutk::io::write_csv(replay.series, csv);
    replay.document["csv"] = csv;
    replay.table += "wrote " + csv + "\n";
  }
  if (plot != "none") {
    const auto* truth = replay.has_truth ? &replay.series.channels.back().samples : nullptr;
    imutk::figure::save(kalman::replay_figure(replay.series.time_s, replay.run, truth), plot);
    replay.document["plot"] = plot;
    replay.table += "wrote " + plot + "\n";
  }
  emit(o, replay.document, replay.table);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Kalman constants (Q_angle, Q_bias, R_measure) for the TKJ Electronics KalmanFilter library from "
               "measured noise, and an offline replay of the filter.\n"
               "  qr-tune --noise FIT.json --gyro-channel gx --angle-std 0.42 --rate 50 [--accel-channels ay,az]\n"
               "  qr-tune --placements results.json --gyro-noise FIT.json --rate 50\n"
               "  qr-tune --replay LOG --gyro COL --accel COL,COL|--angle COL [--truth COL] [--rate 50]",
               "qr-tune"};
  Options o;
  imutk::cli::qr_tune::add_options(app, o);
  return imutk::cli::run(app, argc, argv, [&] {
    imutk::cli::require_output_folders({o.output, o.header, o.csv, o.plot});
    imutk::cli::qr_tune::check_values(o);
    if (!o.noise.empty()) return run_noise(o);
    if (!o.placements.empty()) return run_placements(o);
    if (!o.replay.empty()) return run_replay(o);
    throw imutk::UsageError("give one of --noise, --placements or --replay (see --help)");
  });
}
