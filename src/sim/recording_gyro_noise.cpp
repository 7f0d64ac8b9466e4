#include "imutk/sim/recording_gyro_noise.hpp"

#include <string>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/number_format.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/kalman/units.hpp"
#include "imutk/noise/analysis.hpp"

namespace imutk::sim {
namespace {

const stats::RecordingEntry* first_gyro_recording(const stats::Manifest& manifest) {
  for (const stats::GroupEntry& group : manifest.groups)
    for (const stats::RecordingEntry& recording : group.recordings)
      if (recording.excluded.empty() && !recording.gyro.empty()) return &recording;
  return nullptr;
}

// The recording's first gyro channel, read as the placement set reads its value (its rate, time and message).
io::ImuLog read_gyro(const stats::Manifest& manifest, const stats::RecordingEntry& entry) {
  io::ReadOptions options = entry.read;
  options.accept_gaps = true;  // the longest continuous segment: the OADEV needs evenly spaced samples
  options.columns = {entry.gyro.front()};
  try {
    return io::read_log(entry.path, options);
  } catch (const InputError& error) {
    throw InputError(manifest.path.string(), 0, 0, entry.where + ".gyro: " + error.what());
  }
}

}  // namespace

std::optional<GyroNoiseChoice> gyro_noise_from_recordings(const stats::Manifest& manifest) {
  const stats::RecordingEntry* entry = first_gyro_recording(manifest);
  if (!entry) return std::nullopt;
  const io::ImuLog log = read_gyro(manifest, *entry);
  const io::Channel& channel = log.channels.front();
  auto fail = [&](const std::string& what) {
    throw InputError(manifest.path.string(), 0, 0,
                     entry->where + ".gyro: channel " + channel.name + " of " + entry->file + " " + what);
  };
  try {
    (void)kalman::gyro_to_dps(channel.units);
  } catch (const InputError&) {
    fail("has no rate units (\"" + channel.units.text() + "\"; name them in the file's header, e.g. " + channel.name +
         " [deg/s], or give \"gyro_noise\")");
  }
  const long max_m = allan::max_averaging_factor(allan::Deviation::oadev, channel.samples.size() + 1);
  const std::vector<long> factors = allan::averaging_factors("octave", log.rate_hz, max_m, channel.samples.size());
  allan::AllanCurve curve =
      allan::compute(channel.samples, log.rate_hz, allan::DataType::rate, allan::Deviation::oadev, factors);
  curve.channel = channel.name;
  curve.units = channel.units.text();
  noise::ChannelNoiseOptions options;
  options.fit = noise::FitOptions::real_sensor();
  const noise::ChannelNoise fitted = noise::analyse(curve, options, channel.samples);
  if (!fitted.fit.model.has(noise::Term::N)) fail("gives a noise fit without N (white rate noise)");
  return GyroNoiseChoice{gyro_noise_from_fit(fitted.fit.model),
                         "fit of gyro channel " + channel.name + " of " + entry->file + " (" + entry->where + ", " +
                             std::to_string(channel.samples.size()) + " samples at " +
                             format_number(log.rate_hz, digits::measured) + " Hz)"};
}

}  // namespace imutk::sim
