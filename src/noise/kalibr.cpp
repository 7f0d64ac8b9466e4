#include "imutk/noise/kalibr.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/noise/units.hpp"

namespace imutk::noise {
namespace {

std::string quality(const ChannelNoise& c) {
  const FitSummary& s = c.fit.summary;
  return std::string(s.good ? "good" : "POOR") + " fit (reduced chi^2 " + format_number(s.reduced_chi2, digits::measured) +
         ", p = " + format_number(s.p_value, digits::measured) + ")";
}

// Kalibr's unit of a density: the native units' rad/s (gyro) or m/s^2 (accelerometer) per sqrt(Hz), per s more for
// a random walk.
std::string kalibr_units(const TermInfo& entry, bool gyro) {
  const bool walk = entry.parameters[0].units == UnitRule::u_per_sqrt_s;
  if (gyro) return walk ? "rad/s^2/sqrt(Hz)" : "rad/s/sqrt(Hz)";
  return walk ? "m/s^3/sqrt(Hz)" : "m/s^2/sqrt(Hz)";
}

// One axis's density of the term: its fitted value, else its upper bound (with a note); throws when neither exists.
Density axis_density(const ChannelNoise& c, const TermInfo& entry, std::vector<std::string>& notes) {
  Density d;
  d.channel = c.channel;
  const std::string name = file_comment_text(c.channel);
  if (const auto value = c.fit.model.get(entry.id)) {
    d.value = kalibr_density(value->value, c.units);
    d.evidence = "from the fit of " + name + ", " + quality(c);
    // On a limit of the fit's range the value is that limit, not a measurement: said where the user copies it.
    if (value->limit != RangeLimit::none) {
      d.evidence += "; ON THE FIT'S " + std::string(to_string(value->limit)) + " LIMIT, not a measured value";
      notes.push_back(name + ": " + std::string(entry.name) + " ended on the " + to_string(value->limit) +
                      " limit of the fit's range; written as that limit, which the data do not confirm");
    }
    return d;
  }
  const auto found = c.upper_bounds.find(entry.id);
  if (found == c.upper_bounds.end())
    throw InputError(c.channel + ": no " + std::string(entry.description) + " " + std::string(entry.name) +
                     " in the fit and no curve to bound it: cannot write a complete imu.yaml");
  const UpperBound& bound = found->second;
  d.value = kalibr_density(bound.value, c.units);
  d.source = DensitySource::bound;
  d.evidence = "one-sided " + format_number(100.0 * bound.level) + " % upper bound from the curve of " + name + " (" +
               std::string(entry.name) + " not resolved by its " + quality(c) + ")";
  notes.push_back(name + ": " + std::string(entry.description) + " " + std::string(entry.name) +
                  " not resolved by the data; written as its one-sided " + format_number(100.0 * bound.level) +
                  " % upper bound " + format_number(bound.value) + " " + bound.units + " (tightest at tau " +
                  format_number(bound.tau) + " s)");
  return d;
}

// The code point of the well-formed UTF-8 sequence of `length` bytes at text[i]; nullopt when it is malformed,
// overlong or a surrogate.
std::optional<char32_t> decode_utf8(std::string_view text, std::size_t i, std::size_t length) {
  if (length == 0 || i + length > text.size()) return std::nullopt;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  char32_t code = length == 2 ? byte(0) & 0x1Fu : length == 3 ? byte(0) & 0x0Fu : byte(0) & 0x07u;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0u) != 0x80u) return std::nullopt;
    code = (code << 6) | (byte(k) & 0x3Fu);
  }
  const char32_t smallest = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
  if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return std::nullopt;
  return code;
}

}  // namespace

std::string file_comment_text(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      out += lead < 0x20 || lead == 0x7F ? '_' : static_cast<char>(lead);
      ++i;
      continue;
    }
    const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
    const std::optional<char32_t> code = decode_utf8(text, i, length);
    if (!code) {  // a malformed byte: one '_' each
      out += '_';
      ++i;
      continue;
    }
    // C1 controls (U+0085 is a YAML line break), the Unicode line and paragraph separators, a byte-order mark.
    const bool refused = *code <= 0x9F || *code == 0x2028 || *code == 0x2029 || *code == 0xFEFF;
    if (refused) out += '_';
    else out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

const Density& KalibrDensities::at(std::string_view key) const {
  for (const Density& d : values)
    if (d.key == key) return d;
  throw UsageError("no density '" + std::string(key) + "' in the Kalibr file");
}

// One function: the checks, then per sensor the refusal of poor fits and each density's largest axis, in file order.
KalibrDensities kalibr_densities(const std::vector<ChannelNoise>& channels, bool accept_poor_fit) {
  bool gyro = false, accel = false;
  for (const ChannelNoise& c : channels) {
    if (!is_gyro(c.units) && !is_accelerometer(c.units))
      throw InputError(c.channel + ": units '" + c.units.text() +
                       "' are neither a gyro's (deg/s, rad/s) nor an "
                       "accelerometer's (m/s^2, g): cannot write a Kalibr imu.yaml (give --units)");
    (is_gyro(c.units) ? gyro : accel) = true;
  }
  if (!gyro || !accel)
    throw InputError(std::string("Kalibr imu.yaml needs gyro and accelerometer channels; this log has no ") +
                     (gyro ? "accelerometer (units m/s^2 or g)" : "gyro (units deg/s or rad/s)") + " channel");
  KalibrDensities d;
  for (const bool sensor_is_gyro : {false, true}) {  // Kalibr's order: accelerometer first
    const std::string sensor = sensor_is_gyro ? "gyroscope" : "accelerometer";
    std::string poor;
    for (const ChannelNoise& c : channels)
      if (is_gyro(c.units) == sensor_is_gyro && !c.fit.summary.good)
        poor += (poor.empty() ? "" : ", ") + c.channel + " (reduced chi^2 " +
                format_number(c.fit.summary.reduced_chi2, digits::measured) + ")";
    if (!poor.empty() && !accept_poor_fit)
      throw InputError("poor noise fit on " + poor + ": the " + sensor +
                       " densities of the Kalibr/VINS file would rest on it; give --accept-poor-fit to write them "
                       "anyway (the file then says so)");
    for (const TermInfo& entry : term_table()) {
      if (entry.kalibr_key.empty()) continue;
      std::optional<Density> best;
      for (const ChannelNoise& c : channels) {
        if (is_gyro(c.units) != sensor_is_gyro) continue;
        Density candidate = axis_density(c, entry, d.notes);
        if (!best || candidate.value > best->value) best = std::move(candidate);
      }
      best->key = sensor + "_" + std::string(entry.kalibr_key);
      best->vins_key = std::string(sensor_is_gyro ? "gyr_" : "acc_") + std::string(entry.vins_key);
      best->units = kalibr_units(entry, sensor_is_gyro);
      best->poor_fit = !poor.empty();
      best->evidence = "largest over the " + sensor + " axes, " + best->evidence;
      if (best->poor_fit)
        best->evidence = "POOR FIT ACCEPTED (--accept-poor-fit) on " + file_comment_text(poor) + "; " + best->evidence;
      d.values.push_back(std::move(*best));
    }
  }
  return d;
}

double nominal_rate(double measured_hz) {
  for (double step : {1.0, 0.1}) {
    const double rounded = std::round(measured_hz / step) * step;
    if (rounded > 0.0 && std::abs(measured_hz - rounded) <= 1e-6 * measured_hz) return rounded;
  }
  return measured_hz;
}

void check_rostopic(const std::string& topic) {
  const bool valid = !topic.empty() && topic.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                               "0123456789_/~") == std::string::npos;
  if (!valid)
    throw UsageError("--rostopic '" + file_comment_text(topic) +
                     "' is no ROS topic name (letters, digits, '_', '/' and '~' only)");
}

std::string kalibr_yaml(const KalibrDensities& d, const KalibrOptions& options) {
  if (!(options.update_rate_hz > 0.0) || !std::isfinite(options.update_rate_hz))
    throw UsageError("Kalibr imu.yaml needs a positive update rate");
  check_rostopic(options.rostopic);
  YAML::Emitter out;
  out << YAML::Comment("IMU noise model (Kalibr format), fitted by imutk from Allan deviation (IEEE Std 952 model);"
                       " largest value over each sensor's axes, not inflated; beside each: where it came from and the"
                       " axis's fit quality");
  out << YAML::BeginMap;
  for (const Density& v : d.values)
    out << YAML::Key << v.key << YAML::Value << YAML::Precision(6) << v.value
        << YAML::Comment("[" + v.units + "] " + v.evidence);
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
  for (const Density& v : d.values)
    text += v.vins_key + ": " + format_number(v.value) + "   # [" + v.units + "] " + v.evidence + "\n";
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
