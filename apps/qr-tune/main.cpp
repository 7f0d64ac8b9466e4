// qr-tune: firmware-ready Q_angle, Q_bias and R_measure for the TKJ Electronics Kalman library from measured
// noise (a noise fit plus an angle std or accelerometer fits; or one set per placement group), and an offline
// replay of the filter over a log.
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "recording_options.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/figure/figure.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/io/writer.hpp"
#include "imutk/kalman/consistency.hpp"
#include "imutk/kalman/replay.hpp"
#include "imutk/kalman/replay_figure.hpp"
#include "imutk/kalman/search.hpp"
#include "imutk/kalman/tilt.hpp"
#include "imutk/kalman/tuning_io.hpp"

namespace {

using nlohmann::json;
namespace kalman = imutk::kalman;

struct Options {
  imutk::cli::RecordingFlags recording;  // --topic, --message, --time-source of the replayed log
  // noise mode
  std::string noise, gyro_channel;
  std::optional<double> angle_std;
  std::vector<std::string> accel_channels;
  // placements mode
  std::string placements, gyro_noise;
  // replay mode
  std::string replay, gyro_column, angle_column, truth_column, csv, plot;
  std::vector<std::string> accel_columns;
  std::optional<double> q_angle, q_bias, r_measure;
  bool search = false;
  double skip_s = 60.0;
  std::string precision = "float";
  // shared
  std::optional<double> rate_hz;
  std::optional<double> accel_bandwidth_hz;  // default: from the data (see run_noise)
  double tilt_deg = 45.0;
  std::optional<double> bias_correlation_time_s;
  std::string header, format = "table", output;
  bool quiet = false;
};

std::string today_utc() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d", &tm);
  return buffer;
}

std::string fmt(double value, int precision = 6) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

kalman::TuningOptions tuning_options(const Options& o) {
  kalman::TuningOptions t;
  t.rate_hz = *o.rate_hz;
  if (o.accel_bandwidth_hz) t.accel_noise_bandwidth_hz = *o.accel_bandwidth_hz;
  t.tilt_deg = o.tilt_deg;
  t.bias_correlation_time_s = o.bias_correlation_time_s;
  t.q_bias_override = o.q_bias;
  return t;
}

std::vector<imutk::noise::NoiseModel> read_fit(const std::string& path) {
  return kalman::parse_noise_fit(imutk::read_file(path), path);
}

const imutk::noise::NoiseModel& gyro_model(const std::vector<imutk::noise::NoiseModel>& models, const Options& o,
                                           const std::string& path) {
  if (!o.gyro_channel.empty()) return kalman::find_channel(models, o.gyro_channel, path);
  if (models.size() == 1) return models.front();
  throw imutk::UsageError("'" + path + "' holds " + std::to_string(models.size()) +
                          " channels: choose the gyro with --gyro-channel");
}

void print_tuning(std::ostream& out, const kalman::KalmanTuning& t) {
  out << "derivation:\n";
  for (const auto& step : t.derivation) {
    out << "  " << step.quantity << " = " << fmt(step.value);
    if (step.sigma > 0.0) out << " +- " << fmt(step.sigma, 3);
    out << " " << step.units << "   [" << step.expression << "]\n";
  }
  const auto& s = t.steady_state;
  const auto& d = t.defaults_comparison;
  out << "Q_angle   = " << fmt(t.constants.q_angle) << " deg^2/s\n"
      << "Q_bias    = " << fmt(t.constants.q_bias) << " (deg/s)^2/s\n"
      << "R_measure = " << fmt(t.constants.r_measure) << " deg^2\n"
      << "dt        = " << fmt(t.dt) << " s\n"
      << "steady state: angle std " << fmt(s.angle_std, 4) << " deg, bias std " << fmt(s.bias_std, 4)
      << " deg/s, gain [" << fmt(s.gain[0], 5) << ", " << fmt(s.gain[1], 5) << "], bandwidth "
      << fmt(s.bandwidth_hz, 4) << " Hz (time constant " << fmt(s.time_constant_s, 4) << " s); start-up errors "
      << "(gyro offset) decay with " << fmt(s.slowest_time_constant_s, 4) << " s\n"
      << "library defaults (0.001, 0.003, 0.03): angle error std " << fmt(d.angle_error_std, 4)
      << " deg on this sensor, " << fmt(d.error_ratio, 3) << " x the tuned filter's\n";
}

void write_header_file(const Options& o, const std::vector<kalman::HeaderEntry>& entries, const std::string& source) {
  if (o.header.empty()) return;
  imutk::write_file_atomically(o.header, kalman::firmware_header(entries, {source, today_utc(), "KALMAN"}));
}

void emit(const Options& o, const json& document, const std::string& table) {
  if (o.format == "json")
    imutk::cli::write_output(o.output, document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  else
    imutk::cli::write_output(o.output, table);
}

void run_noise(const Options& o) {
  if (!o.rate_hz) throw imutk::UsageError("--noise needs --rate (the filter's loop rate, Hz)");
  const auto models = read_fit(o.noise);
  const auto& gyro = gyro_model(models, o, o.noise);
  kalman::AngleMeasurement measurement;
  std::string source = o.noise + " channel " + gyro.channel;
  if (o.angle_std) {
    measurement.angle_std_deg = *o.angle_std;
    measurement.angle_std_source = "--angle-std " + fmt(*o.angle_std);
    source += ", --angle-std " + fmt(*o.angle_std) + " deg";
  }
  if (!o.accel_channels.empty()) {
    if (o.accel_channels.size() != 2)
      throw imutk::UsageError("--accel-channels takes the two axes of the tilt formula, e.g. ay,az");
    measurement.accel_first = kalman::find_channel(models, o.accel_channels[0], o.noise);
    measurement.accel_second = kalman::find_channel(models, o.accel_channels[1], o.noise);
    if (!o.angle_std) source += ", accelerometers " + o.accel_channels[0] + "," + o.accel_channels[1];
  }
  if (!measurement.angle_std_deg && !measurement.accel_first)
    throw imutk::UsageError("give --angle-std or --accel-channels for R_measure");
  Options with_bandwidth = o;
  const kalman::NoiseFitContext context = kalman::parse_noise_fit_context(imutk::read_file(o.noise), o.noise);
  for (const std::string& poor : context.poor_fits)
    std::fprintf(stderr, "qr-tune: warning: %s: the noise fit of %s is poor; the tuning inherits it\n", o.noise.c_str(),
                 poor.c_str());
  if (measurement.accel_first && !o.accel_bandwidth_hz) {
    with_bandwidth.accel_bandwidth_hz = kalman::accel_noise_bandwidth_from_data(*measurement.accel_first, context.log_rate_hz);
    std::fprintf(stderr, "qr-tune: warning: no --accel-bandwidth: using %s\n",
                 with_bandwidth.accel_bandwidth_hz
                     ? (fmt(*with_bandwidth.accel_bandwidth_hz) + " Hz from the data (" +
                        (measurement.accel_first->low_pass ? "min(rate/2, pi/2 x the fitted low-pass)" : "the log's rate/2") + ")").c_str()
                     : "the MPU-6050 DLPF default 260 Hz (the fit file has no input.rate_hz)");
  }
  const auto tuning = kalman::tune(gyro, measurement, tuning_options(with_bandwidth));
  json document = kalman::to_json(tuning);
  std::ostringstream table;
  print_tuning(table, tuning);
  if (o.angle_std && measurement.accel_first) {
    // Both given: the angle std sets R, the accelerometer propagation is reported beside it as a cross-check.
    kalman::AngleMeasurement accel_only = measurement;
    accel_only.angle_std_deg.reset();
    const auto propagated = kalman::tune(gyro, accel_only, tuning_options(with_bandwidth));
    document["R_measure_from_accelerometers"] = propagated.constants.r_measure;
    table << "cross-check: R_measure from the accelerometer fits = " << fmt(propagated.constants.r_measure)
          << " deg^2\n";
  }
  source += ", " + fmt(*o.rate_hz) + " Hz loop";
  document["source"] = source;
  write_header_file(o, {{"KALMAN", "", tuning}}, source);
  emit(o, document, table.str());
}

void run_placements(const Options& o) {
  if (!o.rate_hz) throw imutk::UsageError("--placements needs --rate (the filter's loop rate, Hz)");
  if (o.gyro_noise.empty()) throw imutk::UsageError("--placements needs --gyro-noise FIT.json for Q_angle and Q_bias");
  const auto groups = kalman::parse_placement_results(imutk::read_file(o.placements), o.placements);
  const auto models = read_fit(o.gyro_noise);
  const auto& gyro = gyro_model(models, o, o.gyro_noise);
  json out_groups = json::array();
  std::vector<kalman::HeaderEntry> entries;
  std::ostringstream table;
  table << "group  motor     pooled_std  Q_angle      Q_bias       R_measure    angle_std  defaults_err  ratio\n";
  for (const auto& group : groups) {
    kalman::AngleMeasurement measurement;
    measurement.angle_std_deg = group.pooled_std;
    measurement.angle_std_source = "placement " + group.position + " (" + group.motor + ") pooled_std";
    measurement.angle_std_sigma_deg = group.pooled_std_sigma;
    const auto tuning = kalman::tune(gyro, measurement, tuning_options(o));
    json entry = kalman::to_json(tuning);
    entry["position"] = group.position;
    entry["motor"] = group.motor;
    entry["label"] = group.label;
    entry["pooled_std"] = group.pooled_std;
    out_groups.push_back(entry);
    // The macro prefix from the group's name; a motor level other than the file's first is added as placement-compare
    // names groups ("E (motor disabled)" -> KALMAN_E_MOTOR_DISABLED).
    const bool other_level = !group.motor.empty() && group.motor != groups.front().motor;
    std::string prefix;
    for (const char c : "KALMAN_" + group.position + (other_level ? "_MOTOR_" + group.motor : "")) {
      const bool keep = std::isalnum(static_cast<unsigned char>(c));
      if (keep) prefix += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      else if (!prefix.empty() && prefix.back() != '_') prefix += '_';
    }
    while (!prefix.empty() && prefix.back() == '_') prefix.pop_back();
    entries.push_back({prefix, "Placement " + group.position + ", motor " + group.motor + ": " + group.label +
                                   " (pooled angle std " + fmt(group.pooled_std, 4) + " deg)",
                       tuning});
    char line[256];
    std::snprintf(line, sizeof line, "%-6s %-9s %-11.4f %-12.4g %-12.4g %-12.4g %-10.4f %-13.4f %.2f\n",
                  group.position.c_str(), group.motor.c_str(), group.pooled_std, tuning.constants.q_angle,
                  tuning.constants.q_bias, tuning.constants.r_measure, tuning.steady_state.angle_std,
                  tuning.defaults_comparison.angle_error_std, tuning.defaults_comparison.error_ratio);
    table << line;
  }
  const std::string source = o.placements + " (pooled_std per group), gyro " + gyro.channel + " from " +
                             o.gyro_noise + ", " + fmt(*o.rate_hz) + " Hz loop";
  table << "units: pooled_std, angle_std, defaults_err deg; Q_angle deg^2/s; Q_bias (deg/s)^2/s; R_measure deg^2\n";
  write_header_file(o, entries, source);
  emit(o, json{{"source", source}, {"groups", out_groups}}, table.str());
}

json error_json(const kalman::AngleError& e) {
  return {{"rms", e.rms}, {"mean", e.mean}, {"std", e.std}, {"max_abs", e.max_abs}, {"samples", e.samples}};
}

void run_replay(const Options& o) {
  if (o.gyro_column.empty()) throw imutk::UsageError("--replay needs --gyro COL");
  if (o.accel_columns.empty() == o.angle_column.empty())
    throw imutk::UsageError("--replay needs either --accel COL,COL (tilt = atan2) or --angle COL");
  if (!o.accel_columns.empty() && o.accel_columns.size() != 2)
    throw imutk::UsageError("--accel takes the two axes of the tilt formula, e.g. ay,az");
  if (o.precision != "float" && o.precision != "double")
    throw imutk::UsageError("--precision must be float or double");
  imutk::io::ReadOptions read;
  read.columns.push_back(o.gyro_column);
  for (const auto& c : o.accel_columns) read.columns.push_back(c);
  if (!o.angle_column.empty()) read.columns.push_back(o.angle_column);
  if (!o.truth_column.empty()) read.columns.push_back(o.truth_column);
  read.rate_hz = o.rate_hz;  // checked against the time column by the reader (1 %)
  read.progress = imutk::cli::progress_bar(o.quiet);
  imutk::cli::apply_recording_options(o.recording, read);
  const imutk::io::ImuLog log = imutk::io::read_log(o.replay, read);
  imutk::cli::print_recording_note(log, "qr-tune");
  if (log.rate_hz <= 0.0) throw imutk::UsageError("'" + o.replay + "' has no time column: give --rate");
  const auto column = [&](const std::string& name) -> const imutk::io::Channel& {
    const auto* channel = log.find(name);
    if (!channel) throw imutk::InputError(o.replay, 0, 0, "no column '" + name + "'");
    return *channel;
  };
  const double dt = 1.0 / log.rate_hz;
  const auto& gyro_channel = column(o.gyro_column);
  const double to_dps = gyro_channel.units.empty() ? 1.0 : kalman::gyro_to_dps(gyro_channel.units);
  std::vector<double> gyro(gyro_channel.samples);
  for (double& g : gyro) g *= to_dps;
  const std::vector<double> angle = o.angle_column.empty()
                                        ? kalman::accel_tilt_deg(column(o.accel_columns[0]).samples,
                                                                 column(o.accel_columns[1]).samples)
                                        : column(o.angle_column).samples;
  const std::vector<double>* truth = o.truth_column.empty() ? nullptr : &column(o.truth_column).samples;

  kalman::FilterConstants<double> constants;
  if (o.q_angle) constants.q_angle = *o.q_angle;
  if (o.q_bias) constants.q_bias = *o.q_bias;
  if (o.r_measure) constants.r_measure = *o.r_measure;
  for (const auto& [value, name] : {std::pair{constants.q_angle, "--q-angle"}, std::pair{constants.q_bias, "--q-bias"},
                                    std::pair{constants.r_measure, "--r-measure"}})
    if (!std::isfinite(value) || value <= 0.0) throw imutk::InputError(std::string(name) + " must be positive");
  const auto precision = o.precision == "float" ? kalman::Precision::float32 : kalman::Precision::float64;
  const auto skip = static_cast<std::size_t>(std::llround(o.skip_s * log.rate_hz));
  if (skip >= gyro.size()) throw imutk::UsageError("--skip is longer than the log");

  json document;
  std::ostringstream table;
  if (o.search) {
    if (!truth) throw imutk::UsageError("--search needs --truth COL");
    kalman::SearchOptions search;
    search.skip = skip;
    search.precision = precision;
    search.progress = imutk::cli::progress_bar(o.quiet);
    const auto summary = kalman::search_constants(gyro, angle, *truth, dt, constants, search);
    document["search"] = {{"start", {{"Q_angle", summary.start.q_angle}, {"Q_bias", summary.start.q_bias},
                                     {"R_measure", summary.start.r_measure}}},
                          {"start_rms", summary.start_rms},
                          {"best_rms", summary.best_rms},
                          {"evaluations", summary.evaluations},
                          {"converged", summary.converged}};
    table << "search: " << summary.evaluations << " replays, rms " << fmt(summary.start_rms, 4) << " -> "
          << fmt(summary.best_rms, 4) << " deg (R_measure held; only Q/R ratios change the gain)\n";
    constants = summary.best;
  }
  const auto run = kalman::replay(gyro, angle, dt, constants, precision);
  const auto steady = kalman::steady_state(constants, dt);
  document["Q_angle"] = constants.q_angle;
  document["Q_bias"] = constants.q_bias;
  document["R_measure"] = constants.r_measure;
  document["dt"] = dt;
  document["precision"] = o.precision;
  document["units"] = {{"Q_angle", "deg^2/s"}, {"Q_bias", "(deg/s)^2/s"}, {"R_measure", "deg^2"}, {"dt", "s"},
                       {"errors", "deg"}};
  document["steady_state"] = kalman::to_json(steady);
  document["samples"] = gyro.size();
  document["skip_samples"] = skip;
  table << "replay of " << o.replay << ": " << gyro.size() << " samples at " << fmt(log.rate_hz) << " Hz, "
        << o.precision << ", Q_angle " << fmt(constants.q_angle) << ", Q_bias " << fmt(constants.q_bias)
        << ", R_measure " << fmt(constants.r_measure) << "\n"
        << "steady state: angle std " << fmt(steady.angle_std, 4) << " deg, gain [" << fmt(steady.gain[0], 5) << ", "
        << fmt(steady.gain[1], 5) << "], bandwidth " << fmt(steady.bandwidth_hz, 4) << " Hz\n";
  if (truth) {
    const auto filtered = kalman::angle_error(run.filtered, *truth, skip);
    const auto accel = kalman::angle_error(run.accel_only, *truth, skip);
    const auto gyro_only = kalman::angle_error(run.gyro_only, *truth, skip);
    document["error"] = {{"filtered", error_json(filtered)}, {"accel_only", error_json(accel)},
                         {"gyro_only", error_json(gyro_only)}};
    table << "error vs truth after " << fmt(o.skip_s) << " s (rms / max, deg): filtered " << fmt(filtered.rms, 4)
          << " / " << fmt(filtered.max_abs, 4) << ", accelerometer only " << fmt(accel.rms, 4) << " / "
          << fmt(accel.max_abs, 4) << ", gyro only " << fmt(gyro_only.rms, 4) << " / " << fmt(gyro_only.max_abs, 4)
          << "\n";
  }
  kalman::ConsistencyOptions check;
  check.skip = skip;
  try {
    const auto c = kalman::check_consistency(run.innovation, run.innovation_variance, check);
    document["consistency"] = {{"nis_mean", c.nis_mean},       {"nis_band", {c.nis_low, c.nis_high}},
                               {"nis_in_band", c.nis_in_band}, {"ljung_box_q", c.ljung_box_q},
                               {"ljung_box_lags", check.lags}, {"ljung_box_p", c.ljung_box_p},
                               {"white", c.white}};
    table << "consistency: NIS mean " << fmt(c.nis_mean, 4) << " (95 % band " << fmt(c.nis_low, 4) << " - "
          << fmt(c.nis_high, 4) << (c.nis_in_band ? ", in band" : ", OUT of band") << "), Ljung-Box p "
          << fmt(c.ljung_box_p, 3) << (c.white ? " (white)" : " (innovations correlated)") << "\n";
  } catch (const imutk::UsageError&) {
    table << "consistency: too few samples after --skip for the checks\n";
  }

  const std::string stem = std::filesystem::path(o.replay).stem().string();
  const std::string csv = o.csv.empty() ? stem + "-kalman.csv" : o.csv;
  const std::string plot = o.plot.empty() ? stem + "-kalman.svg" : o.plot;
  imutk::io::ImuLog out;
  out.source = csv;
  out.rate_hz = log.rate_hz;
  out.time_s.resize(gyro.size());
  for (std::size_t i = 0; i < gyro.size(); ++i)
    out.time_s[i] = log.time_s.size() == gyro.size() ? log.time_s[i] : static_cast<double>(i) * dt;
  out.channels = {{"filtered", "deg", run.filtered}, {"accel_only", "deg", run.accel_only},
                  {"gyro_only", "deg", run.gyro_only}, {"bias", "deg/s", run.bias}};
  if (truth) out.channels.push_back({"truth", "deg", *truth});
  if (csv != "none") {
    imutk::io::write_csv(out, csv);
    document["csv"] = csv;
    table << "wrote " << csv << "\n";
  }
  if (plot != "none") {
    imutk::figure::save(kalman::replay_figure(out.time_s, run, truth), plot);
    document["plot"] = plot;
    table << "wrote " << plot << "\n";
  }
  emit(o, document, table.str());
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
  auto* noise = app.add_option("--noise", o.noise, "allan-variance JSON with the gyro (and accelerometer) noise fit");
  auto* placements = app.add_option("--placements", o.placements, "placement-compare results.json: one set per group");
  auto* replay = app.add_option("--replay", o.replay,
                                "log to run the filter over (CSV, .csv.gz/.zst, MAT, ROS bag, MCAP, ULog)");
  noise->excludes(placements)->excludes(replay);
  placements->excludes(replay);
  app.add_option("--gyro-channel", o.gyro_channel, "gyro channel in the noise fit (needed when it holds several)");
  app.add_option("--angle-std", o.angle_std, "stationary accelerometer-angle std [deg] (R_measure = std^2)");
  app.add_option("--accel-channels", o.accel_channels, "the two accelerometer channels of the tilt, atan2(a, b)")
      ->delimiter(',');
  app.add_option("--gyro-noise", o.gyro_noise, "noise fit for the gyro (with --placements)");
  app.add_option("--gyro", o.gyro_column, "gyro column of the replayed log (deg/s, or its units)");
  app.add_option("--accel", o.accel_columns, "two accelerometer columns: tilt = atan2(first, second)")->delimiter(',');
  app.add_option("--angle", o.angle_column, "accelerometer-angle column [deg] (instead of --accel)");
  app.add_option("--truth", o.truth_column, "true angle column [deg], for the error");
  app.add_option("--q-angle", o.q_angle, "Q_angle for the replay [deg^2/s] (default 0.001)");
  app.add_option("--q-bias", o.q_bias, "Q_bias [(deg/s)^2/s]: replay constant, or instead of deriving it");
  app.add_option("--r-measure", o.r_measure, "R_measure for the replay [deg^2] (default 0.03)");
  app.add_flag("--search", o.search, "tune Q_angle/Q_bias on the replay against --truth (R_measure held)");
  app.add_option("--skip", o.skip_s, "transient left out of errors and checks [s]")->capture_default_str();
  app.add_option("--precision", o.precision, "replay arithmetic: float (as the firmware) or double")
      ->capture_default_str();
  app.add_option("--csv", o.csv, "replay CSV (default <log>-kalman.csv; 'none' to skip)");
  app.add_option("--plot", o.plot, "replay figure, .svg/.png/.pdf (default <log>-kalman.svg; 'none' to skip)");
  app.add_option("--rate", o.rate_hz, "filter loop rate [Hz]; for --replay it must match the log's time column");
  app.add_option("--accel-bandwidth", o.accel_bandwidth_hz,
                 "one-sided noise bandwidth of the accelerometer samples [Hz] (default: from the fit's LP term, "
                 "else the log's rate/2; the MPU-6050 DLPF's 260 Hz only when the fit has no rate)");
  app.add_option("--tilt", o.tilt_deg, "operating tilt for the atan2 propagation [deg]")->capture_default_str();
  app.add_option("--bias-correlation-time", o.bias_correlation_time_s,
                 "correlation time [s] of the Gauss-Markov equivalent of B (when the fit has no usable K)");
  app.add_option("--header", o.header, "write a C header with the constants and the setter calls");
  app.add_option("--format", o.format, "table or json")->check(CLI::IsMember({"table", "json"}))->capture_default_str();
  app.add_option("-o,--output", o.output, "output file (default: standard output)");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar");
  imutk::cli::add_recording_options(app, o.recording);
  return imutk::cli::run(app, argc, argv, [&] {
    // CLI11 converts "nan" and "inf" without complaint; no option of this command means anything with them.
    for (const auto& [name, value] : {std::pair{"--angle-std", o.angle_std}, {"--q-angle", o.q_angle},
                                      {"--q-bias", o.q_bias}, {"--r-measure", o.r_measure}, {"--rate", o.rate_hz},
                                      {"--bias-correlation-time", o.bias_correlation_time_s},
                                      {"--skip", std::optional(o.skip_s)},
                                      {"--accel-bandwidth", std::optional(o.accel_bandwidth_hz)},
                                      {"--tilt", std::optional(o.tilt_deg)}})
      if (value && !std::isfinite(*value)) throw imutk::UsageError(std::string(name) + " must be a finite number");
    if (!o.noise.empty()) return run_noise(o);
    if (!o.placements.empty()) return run_placements(o);
    if (!o.replay.empty()) return run_replay(o);
    throw imutk::UsageError("give one of --noise, --placements or --replay (see --help)");
  });
}
