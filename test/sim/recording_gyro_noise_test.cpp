// The simulated gyro from a gyro channel of the study's own recordings (issue 22).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "imutk/core/error.hpp"
#include "imutk/sim/recording_gyro_noise.hpp"
#include "imutk/synth/generator.hpp"
#include "shared_data.hpp"

namespace imutk::sim {
namespace {

// A 100 Hz recording of `seconds` with the studied angle and a gyro channel of white density n [units*sqrt(s)].
void write_recording(const std::filesystem::path& path, const std::string& units, double n, double seconds) {
  synth::ChannelSpec gyro;
  gyro.units = units;
  gyro.white = n;
  const auto samples = static_cast<std::size_t>(seconds * 100.0);
  const std::vector<double> rate = synth::generate_channel(gyro, 100.0, samples, 7, 0);
  std::ofstream out(path);
  out << "t,angle,gx" << (units.empty() ? "" : " [" + units + "]") << "\n";
  char line[128];
  for (std::size_t i = 0; i < samples; ++i) {
    std::snprintf(line, sizeof line, "%.2f,44.0,%.9g\n", static_cast<double>(i) / 100.0, rate[i]);
    out << line;
  }
}

stats::Manifest manifest_with(const test::TempDir& dir, const std::string& gyro_key) {
  const std::string a = R"({"file": "a.csv", "time_column": "t", "value_column": "angle"})";
  const std::string text = R"({"name": "s", "groups": [{"placement": "A", "recordings": [)" + a + ", " + a +
                           R"(]}, {"placement": "B", "recordings": [{"file": "b0.csv", "time_column": "t", "value_column": "angle")" +
                           gyro_key + R"(}, {"file": "b1.csv", "time_column": "t", "value_column": "angle"}]}]})";
  return stats::parse_manifest(text, dir / "manifest.json");
}

TEST(RecordingGyroNoise, FitsTheFirstGyroChannelOfTheRecordings) {
  const test::TempDir dir;
  write_recording(dir / "a.csv", "deg/s", 0.5, 60.0);  // no "gyro" named: not used
  write_recording(dir / "b0.csv", "rad/s", 0.0004, 600.0);
  write_recording(dir / "b1.csv", "deg/s", 0.5, 20.0);
  const auto choice = gyro_noise_from_recordings(manifest_with(dir, R"(, "gyro": ["gx"])"));
  ASSERT_TRUE(choice);
  // N in deg/sqrt(s) from rad/s: 0.0004 * 180/pi = 0.02292; 60 000 samples pin it within a few per cent.
  EXPECT_NEAR(choice->noise.white_density, 0.0004 * 180.0 / 3.141592653589793, 0.03 * 0.02292);
  EXPECT_NE(choice->source.find("gx of b0.csv"), std::string::npos) << choice->source;
  EXPECT_NE(choice->source.find("groups[1].recordings[0]"), std::string::npos) << choice->source;
}

TEST(RecordingGyroNoise, NoneWithoutGyroChannelsAndOneLineWithoutRateUnits) {
  const test::TempDir dir;
  write_recording(dir / "a.csv", "deg/s", 0.5, 20.0);
  write_recording(dir / "b0.csv", "", 0.02, 20.0);
  write_recording(dir / "b1.csv", "deg/s", 0.5, 20.0);
  EXPECT_FALSE(gyro_noise_from_recordings(manifest_with(dir, "")));
  try {
    (void)gyro_noise_from_recordings(manifest_with(dir, R"(, "gyro": ["gx"])"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("groups[1].recordings[0].gyro"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rate units"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imutk::sim
