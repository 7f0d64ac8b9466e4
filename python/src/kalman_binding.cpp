// imutk.tune_kalman / imutk.tune_placements: what `qr-tune --noise` and `qr-tune --placements` compute, as their
// JSON document (kalman/tuning_io.hpp writes it). The noise fit and results.json are read by their owners
// (noise/fit_file.hpp, stats/placement_results_file.hpp), from a file or from the dict imutk.analyse / placement_study
// returned.
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/kalman/placement_tuning.hpp"
#include "imutk/kalman/tuning_io.hpp"
#include "imutk/noise/fit_file.hpp"
#include "imutk/stats/placement_results_file.hpp"
#include "json_value.hpp"

namespace py = pybind11;

namespace imutk::python {
namespace {

struct Tuning {
  double rate_hz = 0.0;
  std::optional<double> accel_bandwidth_hz, bias_correlation_time_s, q_bias;
  double tilt_deg = kalman::TuningOptions{}.tilt_deg;

  [[nodiscard]] kalman::TuningOptions options() const {
    kalman::TuningOptions t;
    t.rate_hz = rate_hz;
    if (accel_bandwidth_hz) t.accel_noise_bandwidth_hz = *accel_bandwidth_hz;
    t.tilt_deg = tilt_deg;
    t.bias_correlation_time_s = bias_correlation_time_s;
    t.q_bias_override = q_bias;
    return t;
  }
};

noise::FitFile read_fit(const py::handle& noise, const char* what, std::string& source) {
  const std::string text = json_text(noise, what, source);
  return noise::read_fit_file(text, source);
}

const noise::NoiseModel& gyro_model(const std::vector<noise::NoiseModel>& models,
                                    const std::optional<std::string>& channel, const std::string& source) {
  if (channel) return noise::find_channel(models, *channel, source);
  if (models.size() == 1) return models.front();
  throw UsageError("'" + source + "' holds " + std::to_string(models.size()) +
                   " channels: choose the gyro with gyro_channel=");
}

py::object tune_kalman(const py::handle& noise_fit, const Tuning& tuning, const std::optional<std::string>& gyro_channel,
                       std::optional<double> angle_std, const std::vector<std::string>& accel_channels) {
  std::string source;
  const noise::FitFile fit = read_fit(noise_fit, "noise", source);
  const auto models = fit.models();
  const auto& gyro = gyro_model(models, gyro_channel, source);
  kalman::AngleMeasurement measurement;
  std::string description = source + " channel " + gyro.channel;
  if (angle_std) {
    measurement.angle_std_deg = *angle_std;
    measurement.angle_std_source = "angle_std " + format_number(*angle_std);
    description += ", angle_std " + format_number(*angle_std) + " deg";
  }
  if (!accel_channels.empty()) {
    if (accel_channels.size() != 2) throw UsageError("accel_channels takes the two axes of the tilt, e.g. ('ay', 'az')");
    measurement.accel_first = noise::find_channel(models, accel_channels[0], source);
    measurement.accel_second = noise::find_channel(models, accel_channels[1], source);
    if (!angle_std) description += ", accelerometers " + accel_channels[0] + "," + accel_channels[1];
  }
  if (!measurement.angle_std_deg && !measurement.accel_first)
    throw UsageError("give angle_std or accel_channels for R_measure");
  kalman::TuningOptions options = tuning.options();
  if (measurement.accel_first && !tuning.accel_bandwidth_hz)  // as qr-tune: from the data when it can
    if (const auto bandwidth =
            kalman::accel_noise_bandwidth_from_data(*measurement.accel_first, fit.context().log_rate_hz))
      options.accel_noise_bandwidth_hz = *bandwidth;
  kalman::TuningFile file;
  file.single.emplace(kalman::tune(gyro, measurement, options));
  if (angle_std && measurement.accel_first) {
    kalman::AngleMeasurement accel_only = measurement;
    accel_only.angle_std_deg.reset();
    file.r_measure_from_accelerometers = kalman::tune(gyro, accel_only, options).constants.r_measure;
  }
  file.source = description + ", " + format_number(tuning.rate_hz) + " Hz loop";
  return to_python(kalman::to_json(file));
}

py::object tune_placements(const py::handle& placements, const py::handle& gyro_noise, const Tuning& tuning,
                           const std::optional<std::string>& gyro_channel) {
  std::string results_source, fit_source;
  const std::string results_text = json_text(placements, "placements", results_source);
  const auto groups = stats::read_placement_results(results_text, results_source).groups;
  const noise::FitFile fit = read_fit(gyro_noise, "gyro_noise", fit_source);
  const auto models = fit.models();
  const auto& gyro = gyro_model(models, gyro_channel, fit_source);
  kalman::TuningFile file;
  file.groups = kalman::tune_placements(groups, gyro, tuning.options());
  file.source = results_source + " (pooled_std per group), gyro " + gyro.channel + " from " + fit_source + ", " +
                format_number(tuning.rate_hz) + " Hz loop";
  return to_python(kalman::to_json(file));
}

}  // namespace

void register_kalman(py::module_& module) {
  module.def(
      "tune_kalman",
      [](const py::object& noise, double rate_hz, const std::optional<std::string>& gyro_channel,
         std::optional<double> angle_std, const std::vector<std::string>& accel_channels,
         std::optional<double> accel_bandwidth, double tilt, std::optional<double> bias_correlation_time,
         std::optional<double> q_bias) {
        return tune_kalman(noise, {rate_hz, accel_bandwidth, bias_correlation_time, q_bias, tilt}, gyro_channel,
                           angle_std, accel_channels);
      },
      py::arg("noise"), py::arg("rate_hz"), py::arg("gyro_channel"), py::arg("angle_std"), py::arg("accel_channels"),
      py::arg("accel_bandwidth"), py::arg("tilt"), py::arg("bias_correlation_time"), py::arg("q_bias"),
      "qr-tune --noise: Q_angle, Q_bias, R_measure from a noise fit (dict or file), as its JSON document.");
  module.def(
      "tune_placements",
      [](const py::object& placements, const py::object& gyro_noise, double rate_hz,
         const std::optional<std::string>& gyro_channel, std::optional<double> accel_bandwidth, double tilt,
         std::optional<double> bias_correlation_time, std::optional<double> q_bias) {
        return tune_placements(placements, gyro_noise, {rate_hz, accel_bandwidth, bias_correlation_time, q_bias, tilt},
                               gyro_channel);
      },
      py::arg("placements"), py::arg("gyro_noise"), py::arg("rate_hz"), py::arg("gyro_channel"),
      py::arg("accel_bandwidth"), py::arg("tilt"), py::arg("bias_correlation_time"), py::arg("q_bias"),
      "qr-tune --placements: one tuning per group of a results.json (dict or file), as its JSON document.");
}

}  // namespace imutk::python
