#include "imutk/noise/kalibr.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/core/error.hpp"
#include "imutk/noise/units.hpp"

namespace imutk::noise {
namespace {

// The channel's density from its fitted term, or else its upper bound (with a note); throws when neither exists.
double density(const ChannelNoise& c, Term term, const char* name, std::vector<std::string>& notes) {
  if (const auto value = c.fit.model.get(term)) return kalibr_density(value->value, c.kind);
  const auto found = c.upper_bounds.find(term);
  const UpperBound* bound = found == c.upper_bounds.end() ? nullptr : &found->second;
  if (!bound) throw InputError(c.channel + ": no " + name + " in the fit and no curve to bound it: cannot write a complete imu.yaml");
  notes.push_back(c.channel + ": " + name + " not resolved by the data; written as its one-sided " +
                  format_number(100.0 * bound->level) + " % upper bound " + format_number(bound->value) + " " +
                  bound->units + " (tightest at tau " + format_number(bound->tau) + " s)");
  return kalibr_density(bound->value, c.kind);
}

}  // namespace

KalibrDensities kalibr_densities(const std::vector<ChannelNoise>& channels) {
  KalibrDensities d;
  bool gyro = false, accel = false;
  for (const ChannelNoise& c : channels) {
    if (c.kind == ChannelKind::unknown)
      throw InputError(c.channel + ": units '" + c.units + "' are neither a gyro's (deg/s, rad/s) nor an "
                       "accelerometer's (m/s^2, g): cannot write a Kalibr imu.yaml (give --units)");
    const bool is_g = is_gyro(c.kind);
    (is_g ? gyro : accel) = true;
    double& n = is_g ? d.gyroscope_noise_density : d.accelerometer_noise_density;
    double& k = is_g ? d.gyroscope_random_walk : d.accelerometer_random_walk;
    n = std::max(n, density(c, Term::N, "white noise N", d.notes));
    k = std::max(k, density(c, Term::K, "rate random walk K", d.notes));
  }
  if (!gyro || !accel)
    throw InputError(std::string("Kalibr imu.yaml needs gyro and accelerometer channels; this log has no ") +
                     (gyro ? "accelerometer (units m/s^2 or g)" : "gyro (units deg/s or rad/s)") + " channel");
  return d;
}

double nominal_rate(double measured_hz) {
  for (double step : {1.0, 0.1}) {
    const double rounded = std::round(measured_hz / step) * step;
    if (rounded > 0.0 && std::abs(measured_hz - rounded) <= 1e-6 * measured_hz) return rounded;
  }
  return measured_hz;
}

std::string kalibr_yaml(const KalibrDensities& d, const KalibrOptions& options) {
  if (!(options.update_rate_hz > 0.0) || !std::isfinite(options.update_rate_hz))
    throw UsageError("Kalibr imu.yaml needs a positive update rate");
  YAML::Emitter out;
  out << YAML::Comment("IMU noise model (Kalibr format), fitted by imutk from Allan deviation (IEEE Std 952 model);"
                       " largest value over each sensor's axes, not inflated");
  out << YAML::BeginMap;
  auto field = [&](const char* key, double value, const char* units) {
    out << YAML::Key << key << YAML::Value << YAML::Precision(6) << value << YAML::Comment(units);
  };
  field("accelerometer_noise_density", d.accelerometer_noise_density, "[m/s^2/sqrt(Hz)]");
  field("accelerometer_random_walk", d.accelerometer_random_walk, "[m/s^3/sqrt(Hz)]");
  field("gyroscope_noise_density", d.gyroscope_noise_density, "[rad/s/sqrt(Hz)]");
  field("gyroscope_random_walk", d.gyroscope_random_walk, "[rad/s^2/sqrt(Hz)]");
  out << YAML::Key << "rostopic" << YAML::Value << options.rostopic;
  out << YAML::Key << "update_rate" << YAML::Value << YAML::Precision(10) << nominal_rate(options.update_rate_hz)
      << YAML::Comment("[Hz]");
  out << YAML::EndMap;
  std::string text = out.c_str();
  text += '\n';
  for (const std::string& note : d.notes) text += "# note: " + note + '\n';
  return text;
}

std::string vins_yaml(const KalibrDensities& d) {
  std::string text = "%YAML:1.0\n# IMU noise (VINS-Mono / imu_utils keys), fitted by imutk from Allan deviation\n";
  text += "acc_n: " + format_number(d.accelerometer_noise_density) + "   # [m/s^2/sqrt(Hz)]\n";
  text += "acc_w: " + format_number(d.accelerometer_random_walk) + "   # [m/s^3/sqrt(Hz)]\n";
  text += "gyr_n: " + format_number(d.gyroscope_noise_density) + "   # [rad/s/sqrt(Hz)]\n";
  text += "gyr_w: " + format_number(d.gyroscope_random_walk) + "   # [rad/s^2/sqrt(Hz)]\n";
  for (const std::string& note : d.notes) text += "# note: " + note + '\n';
  return text;
}

void write_kalibr_yaml(const std::filesystem::path& path, const KalibrDensities& densities,
                       const KalibrOptions& options) {
  write_file_atomically(path, kalibr_yaml(densities, options));
}

void write_vins_yaml(const std::filesystem::path& path, const KalibrDensities& densities) {
  write_file_atomically(path, vins_yaml(densities));
}

}  // namespace imutk::noise
