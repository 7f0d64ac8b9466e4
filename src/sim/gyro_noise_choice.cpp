#include "imutk/sim/gyro_noise_choice.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/kalman/units.hpp"
#include "imutk/noise/fit_file.hpp"

namespace imutk::sim {
namespace {

GyroNoiseChoice from_terms(const std::string& text) {
  GyroNoise noise;
  noise.white_density = noise.bias_instability = noise.rate_random_walk = 0.0;
  std::istringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto equals = item.find('=');
    const std::string key = item.substr(0, equals);
    double value = 0.0;
    try {
      std::size_t used = 0;
      value = std::stod(item.substr(equals + 1), &used);
      if (equals == std::string::npos || used != item.size() - equals - 1) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("gyro noise: '" + item + "' is not TERM=number (N, B or K in deg/s units)");
    }
    if (!std::isfinite(value) || value < 0.0) throw UsageError("gyro noise: " + key + " must be >= 0");
    if (key == "N") noise.white_density = value;
    else if (key == "B") noise.bias_instability = value;
    else if (key == "K") noise.rate_random_walk = value;
    else throw UsageError("gyro noise: unknown term '" + key + "' (N, B, K)");
  }
  if (!(noise.white_density > 0.0)) throw UsageError("gyro noise: N (white rate noise, deg/sqrt(s)) must be given > 0");
  return {noise, "given explicitly"};
}

}  // namespace

GyroNoiseChoice choose_gyro_noise(const std::string& text, const std::filesystem::path& base) {
  if (text.find('=') != std::string::npos) return from_terms(text);
  std::filesystem::path path = text;
  std::string channel;
  if (!std::filesystem::is_regular_file(base / path)) {
    const auto colon = text.rfind(':');
    if (colon != std::string::npos) {
      path = text.substr(0, colon);
      channel = text.substr(colon + 1);
    }
  }
  path = base / path;
  if (!std::filesystem::is_regular_file(path))
    throw UsageError("gyro noise: no noise-fit file " + path.string() +
                     " (give FIT.json[:CHANNEL] from allan-variance --fit, or N=..,B=..,K=.. in deg/s units)");
  const std::vector<noise::NoiseModel> models = noise::read_fit_file(read_file(path), path.string()).models();
  const noise::NoiseModel* chosen = &gyro_channel(models, channel, path.string(), "name one as FIT.json:CHANNEL");
  return {gyro_noise_from_fit(*chosen), "noise fit " + path.string() + ", channel " + chosen->channel};
}

const noise::NoiseModel& gyro_channel(const std::vector<noise::NoiseModel>& models, const std::string& name,
                                      const std::string& source, const std::string& how_to_name) {
  if (!name.empty()) return noise::find_channel(models, name, source);
  for (const noise::NoiseModel& m : models) {
    try {
      (void)kalman::gyro_to_dps(m.units);
      if (m.has(noise::Term::N)) return m;
    } catch (const InputError&) {  // not a rate channel
    }
  }
  throw InputError(source, 0, 0, "no channel with rate units and an N term; " + how_to_name);
}

std::string describe(const GyroNoise& g) {
  return "N " + format_number(g.white_density, digits::measured) + " deg/sqrt(s), B " +
         format_number(g.bias_instability, digits::measured) + " deg/s, K " +
         format_number(g.rate_random_walk, digits::measured) + " deg/s/sqrt(s)";
}

}  // namespace imutk::sim
