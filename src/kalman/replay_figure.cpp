#include "imutk/kalman/replay_figure.hpp"

#include "imutk/core/error.hpp"

namespace imutk::kalman {
namespace {

constexpr std::size_t kMaxPoints = 4000;

std::vector<double> thin(const std::vector<double>& values, std::size_t stride) {
  std::vector<double> out;
  out.reserve(values.size() / stride + 1);
  for (std::size_t i = 0; i < values.size(); i += stride) out.push_back(values[i]);
  return out;
}

}  // namespace

figure::Figure replay_figure(const std::vector<double>& full_time, const ReplayResult& run,
                             const std::vector<double>* full_truth) {
  const std::size_t n = full_time.size();
  if (n == 0 || run.filtered.size() != n || run.accel_only.size() != n || run.gyro_only.size() != n ||
      run.bias.size() != n || (full_truth && full_truth->size() != n))
    throw UsageError("replay_figure: the time, replay and truth series must have the same, non-zero length");
  const std::size_t stride = (n + kMaxPoints - 1) / kMaxPoints;
  const std::vector<double> time = thin(full_time, stride);
  const std::vector<double> filtered = thin(run.filtered, stride);

  figure::Panel angles;
  angles.title = "Tilt angle: accelerometer only, gyro only and Kalman filter";
  angles.x_label = "time [s]";
  angles.y_label = "angle [deg]";
  angles.series.push_back({"accelerometer", time, thin(run.accel_only, stride), {}, {}, figure::Style::dotted, -1});
  angles.series.push_back({"gyro (integrated)", time, thin(run.gyro_only, stride), {}, {}, figure::Style::dashed, -1});
  angles.series.push_back({"Kalman", time, filtered, {}, {}, figure::Style::line, -1});

  figure::Panel lower;
  lower.x_label = "time [s]";
  if (full_truth) {
    const std::vector<double> truth = thin(*full_truth, stride);
    angles.series.push_back({"truth", time, truth, {}, {}, figure::Style::line, -1});
    lower.title = "Kalman angle error";
    lower.y_label = "error [deg]";
    std::vector<double> error(time.size());
    for (std::size_t i = 0; i < time.size(); ++i) error[i] = filtered[i] - truth[i];
    lower.series.push_back({"Kalman - truth", time, error, {}, {}, figure::Style::line, -1});
  } else {
    lower.title = "Gyro bias estimate";
    lower.y_label = "bias [deg/s]";
    lower.series.push_back({"bias", time, thin(run.bias, stride), {}, {}, figure::Style::line, -1});
  }
  figure::Figure result;
  result.panels.push_back(angles);
  result.panels.push_back(lower);
  return result;
}

}  // namespace imutk::kalman
