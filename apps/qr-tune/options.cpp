#include "options.hpp"

#include "cli.hpp"
#include "imutk/io/log_formats.hpp"

namespace imutk::cli::qr_tune {

void add_options(CLI::App& app, Options& o) {
  auto* noise = app.add_option("--noise", o.noise, "allan-variance JSON with the gyro (and accelerometer) noise fit");
  auto* placements = app.add_option("--placements", o.placements, "placement-compare results.json: one set per group");
  auto* replay = app.add_option("--replay", o.replay, "log to run the filter over: " + io::log_formats_help());
  noise->excludes(placements)->excludes(replay);
  placements->excludes(replay);
  app.add_option("--gyro-channel", o.gyro_channel, "gyro channel in the noise fit (needed when it holds several)");
  app.add_option("--angle-std", o.angle_std, "stationary accelerometer-angle std [deg] (R_measure = std^2)");
  app.add_option("--accel-channels", o.accel_channels, "the two accelerometer channels of the tilt, atan2(a, b)")
      ->delimiter(',');
  app.add_option("--gyro-noise", o.gyro_noise, "noise fit for the gyro (with --placements)");
  app.add_option("--gyro", o.replay_options.gyro_column, "gyro column of the replayed log (deg/s, or its units)");
  app.add_option("--accel", o.replay_options.accel_columns, "two accelerometer columns: tilt = atan2(first, second)")->delimiter(',');
  app.add_option("--angle", o.replay_options.angle_column, "accelerometer-angle column [deg] (instead of --accel)");
  app.add_option("--truth", o.replay_options.truth_column, "true angle column [deg], for the error");
  app.add_option("--q-angle", o.replay_options.q_angle, "Q_angle for the replay [deg^2/s] (default 0.001)");
  app.add_option("--q-bias", o.replay_options.q_bias, "Q_bias [(deg/s)^2/s]: replay constant, or instead of deriving it");
  app.add_option("--r-measure", o.replay_options.r_measure, "R_measure for the replay [deg^2] (default 0.03)");
  app.add_flag("--search", o.replay_options.search, "tune Q_angle/Q_bias on the replay against --truth (R_measure held)");
  app.add_option("--skip", o.replay_options.skip_s, "transient left out of errors and checks [s]")->capture_default_str();
  app.add_option("--precision", o.replay_options.precision, "replay arithmetic: float (as the firmware) or double")
      ->capture_default_str();
  app.add_option("--csv", o.csv, "replay CSV (default <log>-kalman.csv; 'none' to skip)");
  app.add_option("--plot", o.plot, "replay figure, .svg/.png/.pdf (default <log>-kalman.svg; 'none' to skip)");
  app.add_option("--rate", o.rate_hz, "filter loop rate [Hz]; for --replay it must match the log's time column");
  app.add_option("--accel-bandwidth", o.accel_bandwidth_hz,
                 "one-sided noise bandwidth of the accelerometer samples [Hz] (default: from the fit's LP term, "
                 "else the log's rate/2; the MPU-6050 DLPF's 260 Hz only when the fit has no rate)");
  app.add_option("--tilt", o.tilt_deg,
                 "operating tilt for the atan2 propagation [deg] (default: the log's own, atan2 of the mean "
                 "accelerometer channels in the noise fit)");
  app.add_option("--bias-correlation-time", o.bias_correlation_time_s,
                 "correlation time [s] of the Gauss-Markov equivalent of B (when the fit has no usable K)");
  app.add_flag("--accept-poor-fit", o.accept_poor_fit,
               "write constants from a poor noise fit (said in the header beside each); else exit 3");
  app.add_option("--header", o.header, "write a C header with the constants and the setter calls");
  app.add_option("--format", o.format, "table or json")->check(CLI::IsMember({"table", "json"}))->capture_default_str();
  app.add_option("-o,--output", o.output, "output file (default: standard output)");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar");
  add_version(app);
  add_recording_options(app, o.recording);
}

void check_values(const Options& o) {
  require_finite({{"--angle-std", o.angle_std}, {"--q-angle", o.replay_options.q_angle},
                  {"--q-bias", o.replay_options.q_bias}, {"--r-measure", o.replay_options.r_measure},
                  {"--rate", o.rate_hz}, {"--bias-correlation-time", o.bias_correlation_time_s},
                  {"--skip", o.replay_options.skip_s}, {"--accel-bandwidth", o.accel_bandwidth_hz},
                  {"--tilt", o.tilt_deg}});
  require_positive({{"--angle-std", o.angle_std}, {"--q-angle", o.replay_options.q_angle},
                    {"--q-bias", o.replay_options.q_bias}, {"--r-measure", o.replay_options.r_measure},
                    {"--rate", o.rate_hz}, {"--bias-correlation-time", o.bias_correlation_time_s},
                    {"--accel-bandwidth", o.accel_bandwidth_hz}});
}

}  // namespace imutk::cli::qr_tune
