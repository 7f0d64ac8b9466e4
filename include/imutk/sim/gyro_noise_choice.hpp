#pragma once
// The gyro noise a balance prediction uses, as the user gives it, with where it came from, so that a report can say
// which sensor it simulated: a noise fit (allan-variance --fit JSON, "fit.json" or "fit.json:CHANNEL", the first
// rate channel when none is named) or explicit terms "N=0.0208,B=0.004,K=0.01" in deg/s units (N deg/sqrt(s),
// B deg/s, K deg/s/sqrt(s); terms not given are 0).
#include <filesystem>
#include <string>
#include <vector>

#include "imutk/noise/model.hpp"
#include "imutk/sim/sensors.hpp"

namespace imutk::sim {

struct GyroNoiseChoice {
  GyroNoise noise;
  std::string source;  // "noise fit gyro_fit.json, channel gx" or "given explicitly"
};

// `text` as above; a relative fit path is resolved against `base`. Throws UsageError for text that is neither an
// existing file nor terms, InputError for a bad fit file or non-physical terms.
[[nodiscard]] GyroNoiseChoice choose_gyro_noise(const std::string& text, const std::filesystem::path& base = {});

// "N 0.00905 deg/sqrt(s), B 0.00395 deg/s, K 0.014 deg/s/sqrt(s)".
[[nodiscard]] std::string describe(const GyroNoise& noise);

// The gyro channel of a noise fit: the named one, else the first with rate units and an N term. `how_to_name` ends
// the error when there is none ("name one with --channel").
[[nodiscard]] const noise::NoiseModel& gyro_channel(const std::vector<noise::NoiseModel>& models,
                                                    const std::string& name, const std::string& source,
                                                    const std::string& how_to_name);

}  // namespace imutk::sim
