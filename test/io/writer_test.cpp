#include "imutk/io/writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

ImuLog random_log(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  ImuLog log;
  log.rate_hz = 200.0;
  log.channels = {{"gx", "deg/s", {}}, {"ay", "m/s^2", {}}, {"raw", "", {}}};
  for (std::size_t i = 0; i < n; ++i) {
    log.time_s.push_back(static_cast<double>(i) / 200.0);
    log.channels[0].samples.push_back(1e-3 * noise(rng));
    log.channels[1].samples.push_back(9.81 + 1e-3 * noise(rng));
    log.channels[2].samples.push_back(std::ldexp(noise(rng), static_cast<int>(rng() % 600) - 300));
  }
  return log;
}

TEST(Writer, HeaderWithUnits) {
  ImuLog log = random_log(2, 1);
  std::ostringstream out;
  write_csv(log, out);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')), "time [s],gx [deg/s],ay [m/s^2],raw");
  std::ostringstream untimed;
  write_csv(log, untimed, WriteOptions{.with_time = false, .progress = {}});
  EXPECT_EQ(untimed.str().substr(0, untimed.str().find('\n')), "gx [deg/s],ay [m/s^2],raw");
}

TEST(Writer, ReadBackGivesIdenticalDoubles) {
  test::TempDir dir;
  // Enough rows for several formatting blocks and parse chunks.
  const ImuLog log = random_log(300000, 42);
  write_csv(log, dir / "out" / "log.csv");
  const ImuLog back = read_text(dir / "out" / "log.csv");
  ASSERT_EQ(back.channels.size(), 3u);
  ASSERT_EQ(back.samples(), log.samples());
  EXPECT_EQ(back.time_s, log.time_s);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(back.channels[c].name, log.channels[c].name);
    EXPECT_EQ(back.channels[c].units, log.channels[c].units);
    EXPECT_EQ(back.channels[c].samples, log.channels[c].samples) << log.channels[c].name;
  }
  EXPECT_NEAR(back.rate_hz, 200.0, 1e-9);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / ("log.csv.tmp." + std::to_string(::getpid()))));
}

// Issue 21: names with a delimiter or a quote are written quoted per RFC 4180 and read back as they were.
TEST(Writer, NamesWithCommasAndQuotesRoundTrip) {
  ImuLog log = random_log(20, 5);
  log.channels[0].name = "c,d";
  log.channels[1].name = "a\"b";
  log.channels[1].units = "m/s,2";
  std::ostringstream out;
  write_csv(log, out);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')), "time [s],\"c,d [deg/s]\",\"a\"\"b [m/s,2]\",raw");
  ReadOptions options;
  options.min_samples = 2;
  const ImuLog back = parse_text(out.str(), "s", options);
  ASSERT_EQ(back.channels.size(), 3U);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(back.channels[c].name, log.channels[c].name);
    EXPECT_EQ(back.channels[c].units, log.channels[c].units);
    EXPECT_EQ(back.channels[c].samples, log.channels[c].samples);
  }
}

TEST(Writer, ExtremeValuesRoundTrip) {
  ImuLog log;
  log.channels = {{"x", "", {0.0, -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::lowest(), 1e-300, 0.1, 1.0 / 3.0}}};
  std::ostringstream out;
  write_csv(log, out);
  ReadOptions options;
  options.min_samples = 1;
  const auto back = parse_text(out.str(), "s", options);
  ASSERT_EQ(back.samples(), log.samples());
  for (std::size_t i = 0; i < log.samples(); ++i) {
    EXPECT_EQ(back.channels[0].samples[i], log.channels[0].samples[i]) << i;
    EXPECT_EQ(std::signbit(back.channels[0].samples[i]), std::signbit(log.channels[0].samples[i])) << i;
  }
}

TEST(Writer, RejectsInconsistentLogsAndUnwritableNames) {
  test::TempDir dir;
  ImuLog log = random_log(10, 3);
  log.channels[1].samples.pop_back();
  EXPECT_THROW(write_csv(log, dir / "a.csv"), UsageError);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.csv"));
  log = random_log(10, 3);
  log.channels[0].name = "g\nx";
  EXPECT_THROW(write_csv(log, dir / "b.csv"), UsageError);
  log.channels[0].name = "gx";
  log.channels[0].units = "deg]";
  EXPECT_THROW(write_csv(log, dir / "b.csv"), UsageError);
  EXPECT_THROW(write_csv(random_log(3, 1), std::filesystem::path("/proc/no/such/dir/x.csv")), IoError);
}

}  // namespace
}  // namespace imutk::io
