#pragma once
// The gyro noise of a study's own sensor from a gyro channel its recordings carry (issue 22): when the manifest
// gives neither "gyro_noise" nor --sim-gyro-noise, the first analysed recording that names "gyro" channels is read,
// its first gyro channel's OADEV at octave taus is fitted as allan-variance --fit does (noise::analyse with the
// real-sensor terms and the spectrum's lines), and its N, B, K become the simulated gyro (gyro_noise_from_fit).
#include <optional>

#include "imutk/sim/gyro_noise_choice.hpp"
#include "imutk/stats/manifest.hpp"

namespace imutk::sim {

// std::nullopt when no analysed recording names a gyro channel. Throws InputError naming the recording when it
// cannot be read, its channel has no rate units (deg/s, rad/s: give them in the file's header) or the fit has no N;
// IoError when the file cannot be opened.
[[nodiscard]] std::optional<GyroNoiseChoice> gyro_noise_from_recordings(const stats::Manifest& manifest);

}  // namespace imutk::sim
