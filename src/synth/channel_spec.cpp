#include "imutk/synth/channel_spec.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "imutk/core/error.hpp"
#include "imutk/core/unit.hpp"

namespace imutk::synth {
namespace {

bool parse_number(std::string_view text, double& value) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

}  // namespace

ChannelSpec parse_channel_spec(std::string_view text) {
  const std::string quoted = "channel spec '" + std::string(text) + "'";
  const auto colon = text.find(':');
  ChannelSpec channel;
  channel.name = std::string(trim(text.substr(0, colon)));
  if (channel.name.empty())
    throw UsageError(quoted + ": expected NAME:key=value,... (e.g. gx:white=0.005,units=deg/s)");
  if (colon == std::string_view::npos) return channel;
  std::string_view rest = text.substr(colon + 1);
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    if (item.empty()) continue;
    const auto equals = item.find('=');
    if (equals == std::string_view::npos) throw UsageError(quoted + ": '" + std::string(item) + "' is not key=value");
    const std::string key(trim(item.substr(0, equals)));
    const std::string_view value_text = trim(item.substr(equals + 1));
    if (key == "units") {
      channel.units = std::string(value_text);
      continue;
    }
    double* target = nullptr;
    if (key == "bias") target = &channel.bias;
    else if (key == "white" || key == "N") target = &channel.white;
    else if (key == "flicker" || key == "B") target = &channel.flicker;
    else if (key == "rw" || key == "random_walk" || key == "K") target = &channel.random_walk;
    else if (key == "quant" || key == "quantization" || key == "Q") target = &channel.quantization;
    else if (key == "ramp" || key == "R") target = &channel.ramp;
    else if (key == "gm_sigma") target = &channel.gauss_markov_sigma;
    else if (key == "gm_tau") target = &channel.gauss_markov_tau;
    else if (key == "gm2_sigma") target = &channel.gauss_markov2_sigma;
    else if (key == "gm2_tau") target = &channel.gauss_markov2_tau;
    else if (key == "white_bw") target = &channel.white_bandwidth_hz;
    else if (key == "lsb") target = &channel.lsb;
    else if (key == "sine") target = &channel.sine;
    else if (key == "sine_hz") target = &channel.sine_hz;
    else
      throw UsageError(quoted + ": unknown key '" + key +
                       "' (known: units, bias, white|N, flicker|B, rw|K, quant|Q, ramp|R, gm_sigma, gm_tau, gm2_sigma, gm2_tau, white_bw, lsb, sine, sine_hz)");
    if (!parse_number(value_text, *target))
      throw UsageError(quoted + ": " + key + "='" + std::string(value_text) + "' is not a finite number");
    if (key != "bias" && key != "ramp" && key != "R" && *target < 0.0)
      throw UsageError(quoted + ": " + key + " must be >= 0");
  }
  return channel;
}

std::vector<std::string> preset_names() { return {"mpu6050-6axis"}; }

std::vector<ChannelSpec> preset_channels(std::string_view name) {
  if (name == "mpu6050-6axis") {
    // InvenSense MPU-6000/6050 product specification rev. 3.4: gyro rate noise 0.005 deg/s/sqrt(Hz), +-250 deg/s
    // range at 131 LSB/(deg/s); accelerometer 400 ug/sqrt(Hz), +-2 g at 16384 LSB/g. The datasheet gives no bias
    // instability or random walk; the values below are typical of published Allan analyses of this part
    // (bias instability ~10 deg/h for the gyro, ~60 ug for the accelerometer). Biases are within the datasheet's
    // zero-rate and zero-g offsets.
    const auto gyro = [](const char* axis, double bias) {
      ChannelSpec channel;
      channel.name = axis;
      channel.units = "deg/s";
      channel.bias = bias;
      channel.white = 0.005;
      channel.flicker = 0.003;
      channel.random_walk = 5e-5;
      channel.lsb = 1.0 / 131.0;
      return channel;
    };
    const auto accel = [](const char* axis, double bias) {
      ChannelSpec channel;
      channel.name = axis;
      channel.units = "m/s^2";
      channel.bias = bias;
      channel.white = 400e-6 * standard_gravity;
      channel.flicker = 60e-6 * standard_gravity;
      channel.random_walk = 2e-5;
      channel.lsb = standard_gravity / 16384.0;
      return channel;
    };
    return {gyro("gx", 0.8), gyro("gy", -1.2), gyro("gz", 0.35),
            accel("ax", 0.15), accel("ay", -0.08), accel("az", standard_gravity + 0.12)};
  }
  std::string known;
  for (const auto& preset : preset_names()) known += (known.empty() ? "" : ", ") + preset;
  throw UsageError("unknown preset '" + std::string(name) + "' (known: " + known + ")");
}

double parse_duration(std::string_view text) {
  const std::string_view trimmed = trim(text);
  std::size_t split = trimmed.size();
  while (split > 0 && std::isalpha(static_cast<unsigned char>(trimmed[split - 1])) != 0) --split;
  const std::string_view number = trimmed.substr(0, split);
  const std::string_view unit = trimmed.substr(split);
  double scale = 0.0;
  if (unit.empty() || unit == "s") scale = 1.0;
  else if (unit == "min") scale = 60.0;
  else if (unit == "h") scale = 3600.0;
  else if (unit == "d") scale = 86400.0;
  double value = 0.0;
  if (scale == 0.0 || !parse_number(number, value) || value <= 0.0)
    throw UsageError("duration '" + std::string(text) + "': expected a positive number of seconds, optionally "
                     "with a unit s, min, h or d (e.g. 43200, 12h, 30min, 10s)");
  return value * scale;
}

}  // namespace imutk::synth
