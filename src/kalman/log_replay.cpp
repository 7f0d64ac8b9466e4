#include "imutk/kalman/log_replay.hpp"

#include <cmath>
#include <sstream>

#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/kalman/consistency.hpp"
#include "imutk/kalman/search.hpp"
#include "imutk/kalman/steady_state.hpp"
#include "imutk/kalman/tilt.hpp"
#include "imutk/kalman/tuning_io.hpp"
#include "imutk/kalman/units.hpp"

namespace imutk::kalman {
namespace {

using nlohmann::json;

json error_json(const AngleError& e) {
  return {{"rms", e.rms}, {"mean", e.mean}, {"std", e.std}, {"max_abs", e.max_abs}, {"samples", e.samples}};
}

FilterConstants<double> constants_of(const LogReplayOptions& o) {
  FilterConstants<double> constants;
  if (o.q_angle) constants.q_angle = *o.q_angle;
  if (o.q_bias) constants.q_bias = *o.q_bias;
  if (o.r_measure) constants.r_measure = *o.r_measure;
  return constants;
}

// The consistency of the innovations, or a note that too few samples remain after the skip.
void add_consistency(const ReplayResult& run, std::size_t skip, json& document, std::ostringstream& table) {
  ConsistencyOptions check;
  check.skip = skip;
  try {
    const auto c = check_consistency(run.innovation, run.innovation_variance, check);
    document["consistency"] = {{"nis_mean", c.nis_mean},       {"nis_band", {c.nis_low, c.nis_high}},
                               {"nis_in_band", c.nis_in_band}, {"ljung_box_q", c.ljung_box_q},
                               {"ljung_box_lags", check.lags}, {"ljung_box_p", c.ljung_box_p},
                               {"white", c.white}};
    table << "consistency: NIS mean " << format_number(c.nis_mean, digits::measured) << " (95 % band "
          << format_number(c.nis_low, digits::measured) << " - " << format_number(c.nis_high, digits::measured)
          << (c.nis_in_band ? ", in band" : ", OUT of band") << "), Ljung-Box p "
          << format_number(c.ljung_box_p, digits::ratio) << (c.white ? " (white)" : " (innovations correlated)")
          << "\n";
  } catch (const UsageError&) {
    table << "consistency: too few samples after --skip for the checks\n";
  }
}

// --search: the constants that minimise the replay's RMS error against the truth, recorded in the outputs.
FilterConstants<double> search(const std::vector<double>& gyro, const std::vector<double>& angle,
                               const std::vector<double>& truth, double dt, const FilterConstants<double>& start,
                               const LogReplayOptions& o, std::size_t skip, Precision precision, json& document,
                               std::ostringstream& table) {
  SearchOptions options;
  options.skip = skip;
  options.precision = precision;
  options.progress = o.progress;
  const auto summary = search_constants(gyro, angle, truth, dt, start, options);
  document["search"] = {{"start", {{"Q_angle", summary.start.q_angle}, {"Q_bias", summary.start.q_bias},
                                   {"R_measure", summary.start.r_measure}}},
                        {"start_rms", summary.start_rms},
                        {"best_rms", summary.best_rms},
                        {"evaluations", summary.evaluations},
                        {"converged", summary.converged}};
  table << "search: " << summary.evaluations << " replays, rms " << format_number(summary.start_rms, digits::measured)
        << " -> " << format_number(summary.best_rms, digits::measured)
        << " deg (R_measure held; only Q/R ratios change the gain)\n";
  return summary.best;
}

// The series a replay saves: the three angle estimates and the bias (and the truth) against time.
io::ImuLog replay_series(const io::ImuLog& log, const ReplayResult& run, const std::vector<double>* truth, double dt) {
  io::ImuLog series;
  const std::size_t samples = run.filtered.size();
  series.rate_hz = log.rate_hz;
  series.time_s.resize(samples);
  for (std::size_t i = 0; i < samples; ++i)
    series.time_s[i] = log.time_s.size() == samples ? log.time_s[i] : static_cast<double>(i) * dt;
  series.channels = {{"filtered", "deg", run.filtered}, {"accel_only", "deg", run.accel_only},
                     {"gyro_only", "deg", run.gyro_only}, {"bias", "deg/s", run.bias}};
  if (truth) series.channels.push_back({"truth", "deg", *truth});
  return series;
}

}  // namespace

void check(const LogReplayOptions& o) {
  if (o.gyro_column.empty()) throw UsageError("--replay needs --gyro COL");
  if (o.accel_columns.empty() == o.angle_column.empty())
    throw UsageError("--replay needs either --accel COL,COL (tilt = atan2) or --angle COL");
  if (!o.accel_columns.empty() && o.accel_columns.size() != 2)
    throw UsageError("--accel takes the two axes of the tilt formula, e.g. ay,az");
  if (o.precision != "float" && o.precision != "double") throw UsageError("--precision must be float or double");
  if (o.search && o.truth_column.empty()) throw UsageError("--search needs --truth COL");
  if (!(o.skip_s >= 0.0)) throw UsageError("--skip must not be negative");
  const FilterConstants<double> constants = constants_of(o);
  for (const auto& [value, name] : {std::pair{constants.q_angle, "--q-angle"}, std::pair{constants.q_bias, "--q-bias"},
                                    std::pair{constants.r_measure, "--r-measure"}})
    if (!std::isfinite(value) || value <= 0.0) throw UsageError(std::string(name) + " must be positive");
}

std::vector<std::string> replay_columns(const LogReplayOptions& o) {
  std::vector<std::string> columns{o.gyro_column};
  for (const auto& c : o.accel_columns) columns.push_back(c);
  if (!o.angle_column.empty()) columns.push_back(o.angle_column);
  if (!o.truth_column.empty()) columns.push_back(o.truth_column);
  return columns;
}

// One function: the replay's steps (columns, optional search, run, errors, checks, series) in the order of its report.
LogReplay replay_log(const io::ImuLog& log, const std::string& source, const LogReplayOptions& o) {
  check(o);
  if (log.rate_hz <= 0.0) throw UsageError("'" + source + "' has no time column: give --rate");
  const auto column = [&](const std::string& name) -> const io::Channel& {
    const auto* channel = log.find(name);
    if (!channel) throw InputError(source, 0, 0, "no column '" + name + "'");
    return *channel;
  };
  const double dt = 1.0 / log.rate_hz;
  const auto& gyro_channel = column(o.gyro_column);
  const double to_dps = gyro_channel.units.empty() ? 1.0 : gyro_to_dps(gyro_channel.units);
  std::vector<double> gyro(gyro_channel.samples);
  for (double& g : gyro) g *= to_dps;
  const std::vector<double> angle =
      o.angle_column.empty() ? accel_tilt_deg(column(o.accel_columns[0]).samples, column(o.accel_columns[1]).samples)
                             : column(o.angle_column).samples;
  const std::vector<double>* truth = o.truth_column.empty() ? nullptr : &column(o.truth_column).samples;
  FilterConstants<double> constants = constants_of(o);
  const auto precision = o.precision == "float" ? Precision::float32 : Precision::float64;
  const auto skip = static_cast<std::size_t>(std::llround(o.skip_s * log.rate_hz));
  if (skip >= gyro.size()) throw UsageError("--skip is longer than the log");

  LogReplay out;
  json& document = out.document;
  std::ostringstream table;
  if (o.search) constants = search(gyro, angle, *truth, dt, constants, o, skip, precision, document, table);
  out.run = replay(gyro, angle, dt, constants, precision);
  const auto steady = steady_state(constants, dt);
  document["Q_angle"] = constants.q_angle;
  document["Q_bias"] = constants.q_bias;
  document["R_measure"] = constants.r_measure;
  document["dt"] = dt;
  document["precision"] = o.precision;
  document["units"] = {{"Q_angle", "deg^2/s"}, {"Q_bias", "(deg/s)^2/s"}, {"R_measure", "deg^2"}, {"dt", "s"},
                       {"errors", "deg"}};
  document["steady_state"] = to_json(steady);
  document["samples"] = gyro.size();
  document["skip_samples"] = skip;
  table << "replay of " << source << ": " << gyro.size() << " samples at " << format_number(log.rate_hz) << " Hz, "
        << o.precision << ", Q_angle " << format_number(constants.q_angle) << ", Q_bias "
        << format_number(constants.q_bias) << ", R_measure " << format_number(constants.r_measure) << "\n"
        << "steady state: angle std " << format_number(steady.angle_std, digits::measured) << " deg, gain ["
        << format_number(steady.gain[0], digits::gain) << ", " << format_number(steady.gain[1], digits::gain)
        << "], bandwidth " << format_number(steady.bandwidth_hz, digits::measured) << " Hz\n";
  if (truth) {
    const auto filtered = angle_error(out.run.filtered, *truth, skip);
    const auto accel = angle_error(out.run.accel_only, *truth, skip);
    const auto gyro_only = angle_error(out.run.gyro_only, *truth, skip);
    document["error"] = {{"filtered", error_json(filtered)}, {"accel_only", error_json(accel)},
                         {"gyro_only", error_json(gyro_only)}};
    const auto m = [](double v) { return format_number(v, digits::measured); };
    table << "error vs truth after " << format_number(o.skip_s) << " s (rms / max, deg): filtered " << m(filtered.rms)
          << " / " << m(filtered.max_abs) << ", accelerometer only " << m(accel.rms) << " / " << m(accel.max_abs)
          << ", gyro only " << m(gyro_only.rms) << " / " << m(gyro_only.max_abs) << "\n";
  }
  add_consistency(out.run, skip, document, table);
  out.table = table.str();

  out.series = replay_series(log, out.run, truth, dt);
  out.has_truth = truth != nullptr;
  return out;
}

}  // namespace imutk::kalman
