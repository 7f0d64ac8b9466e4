// balance-sim: predicts how well the reaction-wheel cube balances with a given plant, controller and sensor
// placements (Monte Carlo over noise seeds and initial tilts), and explains the outcome from the linear model.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/figure/figure.hpp"
#include "imutk/kalman/units.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/sim/controller_choice.hpp"
#include "imutk/sim/gyro_noise_choice.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/sim/prediction_report.hpp"
#include "imutk/sim/sensors.hpp"
#include "imutk/stats/placement_results_file.hpp"

namespace {

using namespace imutk;

// Every flag, with balance-sim's defaults (sim/controller_choice.hpp, sim/monte_carlo.hpp, sim/sensors.hpp).
struct Options {
  std::string plant_path, controller_name = sim::to_string(sim::ControllerChoice{}.kind), noise_path, channel,
              placements_path, format = "table", output = "-", plot_path;
  double max_steps = sim::MonteCarloOptions{}.max_total_steps;
  double rate = sim::ControllerChoice{}.rate_hz, duration = sim::MonteCarloOptions{}.duration,
         max_angle = sim::MonteCarloOptions{}.max_initial_angle_deg, sensor_rate = sim::SensorNoise{}.rate_hz,
         coupling = 0.0, confidence = sim::MonteCarloOptions{}.confidence;
  int runs = sim::MonteCarloOptions{}.runs, threads = 0, delay = sim::ControllerChoice{}.delay_samples;
  std::uint64_t seed = sim::MonteCarloOptions{}.seed;
  std::optional<double> kp, ki, kd, q_angle, q_bias, r_measure;
  std::vector<double> imu_position;  // x, y [m] in the body frame (sim/lever_arm.hpp)
  bool quiet = false, double_filter = false;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--plant", o.plant_path, "plant parameters (JSON, e.g. data/plants/thesis-text.json)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--controller", o.controller_name, sim::controller_names_text())
      ->check(CLI::IsMember(sim::controller_names()))->capture_default_str();
  app.add_option("--rate", o.rate, "control loop rate, Hz")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--noise", o.noise_path, "gyro noise fit (allan-variance --fit JSON); default: thesis Table 3.1")
      ->check(CLI::ExistingFile);
  app.add_option("--channel", o.channel, "channel of the noise fit to use (default: the first rate channel)");
  app.add_option("--placements", o.placements_path,
                 "placement-compare results.json (groups[].pooled_std as accelerometer-angle noise); "
                 "default: the thesis' Table 4.1 levels")
      ->check(CLI::ExistingFile);
  app.add_option("--runs", o.runs, "runs per placement")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--duration", o.duration, "seconds per run")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--seed", o.seed, "base seed")->capture_default_str();
  app.add_option("--format", o.format, "table | json")->check(CLI::IsMember({"table", "json"}))->capture_default_str();
  app.add_option("-o,--output", o.output, "output file ('-' = standard output)")->capture_default_str();
  app.add_option("--plot", o.plot_path, "figure file (.svg, .png, .pdf): success rates and sample trajectories");
  app.add_option("--max-initial-angle", o.max_angle, "initial tilt uniform in +-this, deg")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--sensor-rate", o.sensor_rate, "IMU sample rate, Hz")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--imu-position", o.imu_position,
                 "x,y [m]: the IMU's position in the body frame (origin on the pivot edge, y through the centre of "
                 "mass at upright); its accelerometer then reads the specific force there (lever arm). Default: no "
                 "kinematics, the accelerometer angle is the true tilt plus noise")
      ->delimiter(',')->expected(2);
  app.add_option("--vibration-coupling", o.coupling, "accelerometer angle error per wheel acceleration, deg/(rad/s^2)")
      ->capture_default_str();
  app.add_option("--delay", o.delay, "computation delay, samples")->check(CLI::Range(0, 10))->capture_default_str();
  app.add_option("--kp", o.kp, "proportional gain, V/deg (thesis, pid)");
  app.add_option("--ki", o.ki, "integral gain, V/(deg s) (pid)");
  app.add_option("--kd", o.kd, "derivative gain, V/(deg/s) (pid)");
  app.add_option("--q-angle", o.q_angle, "Kalman Q_angle (default 0.001)");
  app.add_option("--q-bias", o.q_bias, "Kalman Q_bias (default 0.003)");
  app.add_option("--r-measure", o.r_measure, "Kalman R_measure (default 0.03)");
  app.add_option("--confidence", o.confidence, "confidence level of the intervals")
      ->check(cli::confidence_level())->capture_default_str();
  app.add_option("--threads", o.threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  app.add_option("--max-steps", o.max_steps, "refuse predictions of more control/sensor steps than this (all runs)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("--double-filter", o.double_filter, "run the Kalman filter in double instead of the firmware's float");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Predict balance performance of the reaction-wheel cube for sensor placements (CVODE plant, "
               "simulated IMU, the firmware's Kalman filter, thesis/PID/LQR controller)",
               "balance-sim"};
  Options o;
  add_options(app, o);
  cli::add_version(app);

  return cli::run(app, argc, argv, [&]() {
    cli::require_finite({{"--rate", o.rate}, {"--duration", o.duration}, {"--max-initial-angle", o.max_angle},
                         {"--sensor-rate", o.sensor_rate}, {"--vibration-coupling", o.coupling}, {"--kp", o.kp},
                         {"--ki", o.ki}, {"--kd", o.kd}, {"--q-angle", o.q_angle}, {"--q-bias", o.q_bias},
                         {"--r-measure", o.r_measure}});
    cli::require_positive({{"--q-angle", o.q_angle}, {"--q-bias", o.q_bias}, {"--r-measure", o.r_measure}});
    cli::require_output_folders({o.output, o.plot_path});
    const sim::Plant plant(sim::load_plant(o.plant_path));

    sim::SensorNoise sensors;
    sensors.rate_hz = o.sensor_rate;
    sensors.accel.wheel_acceleration_coupling = o.coupling;
    if (!o.imu_position.empty()) {
      cli::require_finite({{"--imu-position x", o.imu_position[0]}, {"--imu-position y", o.imu_position[1]}});
      sensors.position = sim::LeverArm{o.imu_position[0], o.imu_position[1]};
    }
    if (!o.noise_path.empty()) {
      const auto models = noise::read_fit_file(read_file(o.noise_path), o.noise_path).models();
      sensors.gyro = sim::gyro_noise_from_fit(sim::gyro_channel(models, o.channel, o.noise_path, "name one with --channel"), sensors.gyro);
    }
    std::vector<sim::PlacementScenario> placements =
        o.placements_path.empty()
            ? sim::thesis_table_4_1_scenarios(sensors)
            : sim::scenarios_from_placements(
                  stats::read_placement_results(read_file(o.placements_path), o.placements_path).groups, sensors);
    if (placements.empty()) throw InputError(o.placements_path, 0, 0, "no groups");
    kalman::FilterConstants<double> filter;
    if (o.q_angle) filter.q_angle = *o.q_angle;
    if (o.q_bias) filter.q_bias = *o.q_bias;
    if (o.r_measure) filter.r_measure = *o.r_measure;
    for (auto& p : placements) p.filter = filter;

    const sim::ControllerSpec controller =
        sim::make_controller({sim::controller_kind(o.controller_name), o.rate, o.delay, o.kp, o.ki, o.kd}, plant,
                             filter);

    sim::MonteCarloOptions options;
    options.runs = o.runs;
    options.duration = o.duration;
    options.seed = o.seed;
    options.max_initial_angle_deg = o.max_angle;
    options.confidence = o.confidence;
    options.threads = static_cast<std::size_t>(o.threads);  // checked non-negative
    options.double_filter = o.double_filter;
    options.max_total_steps = o.max_steps;
    const sim::BalancePrediction prediction =
        sim::predict_balance(plant, controller, placements, options, cli::progress_bar(o.quiet));

    if (!o.plot_path.empty()) figure::save(sim::prediction_figure(prediction), o.plot_path);
    cli::write_output(o.output, o.format == "json" ? sim::to_json(prediction).dump(2, ' ', false,
                                                                                   nlohmann::json::error_handler_t::replace) +
                                                         "\n"
                                                   : sim::format_table(prediction));
  });
}
