#include "imutk/stats/demo_set.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/stats/manifest.hpp"
#include "imutk/stats/thesis_table.hpp"
#include "imutk/synth/generator.hpp"

namespace imutk::stats {
namespace {

constexpr int kRecordingsPerGroup = 6;
constexpr double kMeanAngleDeg = 44.3;
constexpr double kRecordingMeanSpreadDeg = 0.35;  // the cube never stands at exactly the same tilt twice

// Reproducible on every platform (std distributions are not): 53-bit uniforms and Box-Muller normals.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u = 1.0 - uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

// One function: the manifest and its recordings written side by side, group by group, so the two agree.
std::filesystem::path write_demo_set(const std::filesystem::path& dir, const DemoOptions& options,
                                     const ProgressCallback& progress) {
  if (!(options.rate_hz > 0.0) || options.samples < 16 || !(options.sensor_noise_deg > 0.0))
    throw UsageError("demo set: rate, samples (>= 16) and sensor noise must be positive");
  Draws draws(options.seed);
  Manifest manifest;
  manifest.name = "Synthetic placement study (imutk demo)";
  manifest.source = "placement-compare --demo: synth::generate white angle noise of " +
                    std::to_string(options.sensor_noise_deg) + " deg plus a " +
                    std::to_string(options.motor_frequency_hz) + " Hz motor sinusoid sized to Table 4.1's stds; seed " +
                    std::to_string(options.seed);
  manifest.signal_name = "angle";
  manifest.signal_units = "deg";
  const double duration_s = static_cast<double>(options.samples) / options.rate_hz;
  int done = 0;
  for (const PublishedPlacement& group : thesis_table_4_1) {
    // std^2 = sensor^2 + amplitude^2 / 2 for white noise plus a sinusoid; a group no noisier than the sensor (the
    // motor-off one) gets no sinusoid.
    const double excess = group.std_deg * group.std_deg - options.sensor_noise_deg * options.sensor_noise_deg;
    const double amplitude = excess > 0.0 ? std::sqrt(2.0 * excess) : 0.0;
    GroupEntry entry;
    entry.placement = group.position;
    entry.description = group.label;
    entry.conditions = {{group.condition.factor, group.condition.level}};
    for (int k = 1; k <= kRecordingsPerGroup; ++k) {
      report_progress(progress, done / 36.0, "generating demo data");
      synth::ChannelSpec channel;
      channel.name = "angle";
      channel.units = "deg";
      channel.bias = kMeanAngleDeg + kRecordingMeanSpreadDeg * draws.normal();
      // White density N [deg sqrt(s)] whose sample std at this rate is the sensor noise: sigma = N sqrt(rate).
      channel.white = options.sensor_noise_deg / std::sqrt(options.rate_hz);
      synth::LogSpec spec;
      spec.rate_hz = options.rate_hz;
      spec.duration_s = duration_s;
      spec.seed = options.seed * 1000 + static_cast<std::uint64_t>(done);
      spec.with_time = true;
      spec.channels = {channel};
      io::ImuLog log = synth::generate(spec);
      const double a = amplitude * (1.0 + 0.08 * draws.normal());
      const double phase = 2.0 * std::numbers::pi * draws.uniform();
      std::vector<double>& angle = log.channels.front().samples;
      std::string csv = "t,angle\n";
      char line[64];
      for (std::size_t i = 0; i < angle.size(); ++i) {
        const double t = log.time_s.empty() ? static_cast<double>(i) / options.rate_hz : log.time_s[i];
        angle[i] += a * std::sin(2.0 * std::numbers::pi * options.motor_frequency_hz * t + phase);
        std::snprintf(line, sizeof line, "%.6f,%.6f\n", t, angle[i]);
        csv += line;
      }
      std::string name = std::string(group.position) + "_" + group.condition.factor + "_" + group.condition.level +
                         "_" + std::to_string(k) + ".csv";
      for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      write_file_atomically(dir / name, csv);
      RecordingEntry recording;
      recording.file = name;
      recording.read.time_column = "t";
      recording.value_column = "angle";
      entry.recordings.push_back(std::move(recording));
      ++done;
    }
    manifest.groups.push_back(std::move(entry));
  }
  const std::filesystem::path path = dir / "placements.json";
  write_file_atomically(path, to_json(manifest).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  report_progress(progress, 1.0, "generating demo data");
  return path;
}

}  // namespace imutk::stats
