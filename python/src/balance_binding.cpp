// imutk.simulate_balance: what `balance-sim --format json` computes (sim/prediction_report.hpp writes the document),
// with the gyro noise from a noise fit and the placements from a results.json (dicts or files) or the thesis'
// Table 4.1 levels. The GIL is released while the Monte Carlo runs on `threads` workers (0: every core).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "imutk/core/error.hpp"
#include "imutk/kalman/units.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/sim/controller_choice.hpp"
#include "imutk/sim/gyro_noise_choice.hpp"
#include "imutk/sim/monte_carlo.hpp"
#include "imutk/sim/plant_parameters.hpp"
#include "imutk/sim/prediction_report.hpp"
#include "imutk/sim/sensors.hpp"
#include "imutk/stats/placement_results_file.hpp"
#include "json_value.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

struct Setup {
  std::string plant, controller;
  double rate_hz = 0.0, duration_s = 0.0, sensor_rate_hz = 0.0, max_initial_angle_deg = 0.0, confidence = 0.0;
  int runs = 0, delay = 0;
  std::uint64_t seed = 0;
  std::size_t threads = 0;
  double max_steps = 0.0;
  bool double_filter = false;
  std::optional<double> kp, ki, kd, q_angle, q_bias, r_measure;
};

// The Monte Carlo itself, with no Python object touched (it runs without the GIL).
nlohmann::json predict(const Setup& setup, std::vector<sim::PlacementScenario>& scenarios) {
  const sim::Plant plant(sim::load_plant(setup.plant));
  kalman::FilterConstants<double> filter;
  if (setup.q_angle) filter.q_angle = *setup.q_angle;
  if (setup.q_bias) filter.q_bias = *setup.q_bias;
  if (setup.r_measure) filter.r_measure = *setup.r_measure;
  for (auto& scenario : scenarios) scenario.filter = filter;
  const sim::ControllerSpec controller = sim::make_controller(
      {sim::controller_kind(setup.controller), setup.rate_hz, setup.delay, setup.kp, setup.ki, setup.kd}, plant, filter);
  sim::MonteCarloOptions options;
  options.runs = setup.runs;
  options.duration = setup.duration_s;
  options.seed = setup.seed;
  options.max_initial_angle_deg = setup.max_initial_angle_deg;
  options.confidence = setup.confidence;
  options.threads = setup.threads;
  options.double_filter = setup.double_filter;
  options.max_total_steps = setup.max_steps;
  return sim::to_json(sim::predict_balance(plant, controller, scenarios, options));
}

py::object simulate_balance(const Setup& setup, const py::object& noise_fit, const std::optional<std::string>& channel,
                            const py::object& placements) {
  sim::SensorNoise sensors;
  sensors.rate_hz = setup.sensor_rate_hz;
  if (!noise_fit.is_none()) {
    std::string source;
    const std::string text = json_text(noise_fit, "noise", source);
    const auto models = noise::read_fit_file(text, source).models();
    sensors.gyro = sim::gyro_noise_from_fit(sim::gyro_channel(models, channel.value_or(""), source, "name one with channel="), sensors.gyro);
  }
  std::vector<sim::PlacementScenario> scenarios;
  if (placements.is_none()) {
    scenarios = sim::thesis_table_4_1_scenarios(sensors);
  } else {
    std::string source;
    const std::string text = json_text(placements, "placements", source);
    scenarios = sim::scenarios_from_placements(stats::read_placement_results(text, source).groups, sensors);
    if (scenarios.empty()) throw InputError(source, 0, 0, "no groups");
  }
  nlohmann::json document;
  {
    py::gil_scoped_release release;
    document = predict(setup, scenarios);
  }
  return to_python(document);
}

}  // namespace

void register_balance(py::module_& module) {
  module.def(
      "simulate_balance",
      [](const std::string& plant, const std::string& controller, double rate_hz, int delay, int runs,
         double duration_s, std::uint64_t seed, const py::object& noise, const std::optional<std::string>& channel,
         const py::object& placements, double sensor_rate_hz, double max_initial_angle_deg, double confidence,
         std::size_t threads, double max_steps, bool double_filter, std::optional<double> kp, std::optional<double> ki,
         std::optional<double> kd, std::optional<double> q_angle, std::optional<double> q_bias,
         std::optional<double> r_measure) {
        return simulate_balance({plant, controller, rate_hz, duration_s, sensor_rate_hz, max_initial_angle_deg,
                                 confidence, runs, delay, seed, threads, max_steps, double_filter, kp, ki, kd, q_angle,
                                 q_bias, r_measure},
                                noise, channel, placements);
      },
      py::arg("plant"), py::arg("controller"), py::arg("rate_hz"), py::arg("delay"), py::arg("runs"),
      py::arg("duration_s"), py::arg("seed"), py::arg("noise"), py::arg("channel"), py::arg("placements"),
      py::arg("sensor_rate_hz"), py::arg("max_initial_angle_deg"), py::arg("confidence"), py::arg("threads"),
      py::arg("max_steps"), py::arg("double_filter"), py::arg("kp"), py::arg("ki"), py::arg("kd"), py::arg("q_angle"),
      py::arg("q_bias"), py::arg("r_measure"),
      "balance-sim: the Monte Carlo balance prediction per placement, as its JSON document.");
}

}  // namespace imutk::python
