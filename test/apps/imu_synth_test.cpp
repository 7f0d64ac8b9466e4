// The imu-synth command: the CSV it writes (header, rows, exact round trip through the reader, determinism),
// its options, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "imutk/core/atomic_file.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/synth/channel_spec.hpp"
#include "imutk/synth/generator.hpp"
#include "shared_data.hpp"

namespace {

namespace test = imutk::test;

std::string imu_synth() { return (test::binary_dir() / "imu-synth").string(); }

TEST(ImuSynthCommand, WritesTheGeneratorsLogExactlyAndDeterministically) {
  test::TempDir dir;
  const std::string arguments =
      " --rate 50 --duration 30s --seed 9 --channel gx:white=0.005,flicker=0.002,rw=1e-4,bias=0.1,units=deg/s"
      " --channel az:white=0.004,bias=9.81,units=m/s^2,lsb=0.0006 -q -o ";
  ASSERT_EQ(test::run_command(imu_synth() + arguments + test::shell_quote(dir / "a.csv")).exit_code, 0);
  ASSERT_EQ(test::run_command(imu_synth() + arguments + test::shell_quote(dir / "b.csv")).exit_code, 0);
  const std::string text = imutk::read_file(dir / "a.csv");
  EXPECT_EQ(text, imutk::read_file(dir / "b.csv"));
  EXPECT_EQ(text.substr(0, text.find('\n')), "time [s],gx [deg/s],az [m/s^2]");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 1500);

  imutk::synth::LogSpec spec;
  spec.rate_hz = 50;
  spec.duration_s = 30;
  spec.seed = 9;
  spec.channels = {imutk::synth::parse_channel_spec("gx:white=0.005,flicker=0.002,rw=1e-4,bias=0.1,units=deg/s"),
                   imutk::synth::parse_channel_spec("az:white=0.004,bias=9.81,units=m/s^2,lsb=0.0006")};
  const auto expected = imutk::synth::generate(spec);
  const auto read = imutk::io::read_log(dir / "a.csv");
  ASSERT_EQ(read.channels.size(), 2U);
  EXPECT_NEAR(read.rate_hz, 50.0, 1e-9);  // 1 / median step of the time column
  EXPECT_EQ(read.channels[0].units, "deg/s");
  EXPECT_EQ(read.channels[1].units, "m/s^2");
  EXPECT_EQ(read.channels[0].samples, expected.channels[0].samples);  // shortest round-trip digits: exact
  EXPECT_EQ(read.channels[1].samples, expected.channels[1].samples);

  ASSERT_EQ(test::run_command(imu_synth() + " --rate 50 --duration 30s --seed 10 --channel gx:white=0.005 -q -o " +
                              test::shell_quote(dir / "c.csv")).exit_code, 0);
  EXPECT_NE(imutk::read_file(dir / "c.csv"), text);
}

TEST(ImuSynthCommand, PresetDecimalsNoTimeAndStandardOutput) {
  const auto r = test::run_command(imu_synth() + " --preset mpu6050-6axis --rate 200 --duration 0.5min "
                                                 "--decimals 6 -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "time [s],gx [deg/s],gy [deg/s],gz [deg/s],ax [m/s^2],ay [m/s^2],az [m/s^2]");
  int rows = 0;
  double az_sum = 0;
  while (std::getline(lines, line)) {
    ++rows;
    std::stringstream fields(line);
    std::string field;
    int column = 0;
    while (std::getline(fields, field, ',')) {
      const auto dot = field.find('.');
      if (dot != std::string::npos) {
        ASSERT_LE(field.size() - dot - 1, 6U) << field;  // at most 6 decimals
      }
      if (column++ == 6) az_sum += std::stod(field);
    }
    ASSERT_EQ(column, 7) << line;
  }
  EXPECT_EQ(rows, 6000);
  EXPECT_NEAR(az_sum / rows, 9.80665, 0.5);  // gravity on az

  const auto untimed =
      test::run_command(imu_synth() + " --channel gx:white=0.01 --rate 10 --duration 2 --no-time -o -");
  ASSERT_EQ(untimed.exit_code, 0) << untimed.err;
  EXPECT_EQ(untimed.out.substr(0, untimed.out.find('\n')), "gx [deg/s]");
  // A --channel named like a preset channel replaces it.
  const auto replaced = test::run_command(imu_synth() + " --preset mpu6050-6axis --channel az:bias=1,units=g "
                                                        "--rate 10 --duration 1 -o -");
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_NE(replaced.out.find(",az [g]\n0,"), std::string::npos);
  EXPECT_NE(replaced.out.find(",1\n"), std::string::npos);
}

TEST(ImuSynthCommand, BadOptionsGiveUsageOrIoErrorsAndNoFile) {
  test::TempDir dir;
  const auto out = dir / "out.csv";
  const std::pair<std::string, int> cases[] = {
      {"--channel gx:white=abc", 2},   {"--channel gx:noise=1", 2},     {"--channel gx:white=-1", 2},
      {"--channel gx:white=1 --rate 0", 2}, {"--channel gx:white=1 --duration 12m", 2},
      {"--channel gx:white=1 --duration -5s", 2}, {"--preset mpu9250", 2}, {"", 2},
      {"--channel gx:white=1 --channel gx:white=2", 2}, {"--channel gx:gm_sigma=1", 2},
      {"--channel gx:white=1 --decimals 20", 2},
  };
  for (const auto& [arguments, code] : cases) {
    const auto r = test::run_command(imu_synth() + " " + arguments + " -o " + test::shell_quote(out));
    EXPECT_EQ(r.exit_code, code) << arguments << ": " << r.err;
    EXPECT_NE(r.err.find("imu-synth: error: "), std::string::npos) << arguments << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << arguments;
  }
  const auto missing = test::run_command(imu_synth() + " --channel gx:white=1 -o " + test::shell_quote(dir / "no" / "x.csv"));
  EXPECT_EQ(missing.exit_code, 4) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  EXPECT_EQ(test::run_command(imu_synth() + " --channel gx:white=1").exit_code, 2);  // -o is required
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) ADD_FAILURE() << entry.path();
}

}  // namespace
