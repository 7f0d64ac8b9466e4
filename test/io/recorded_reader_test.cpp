// The readers of recorded-message logs (ROS 1 bags, ROS 2 sqlite3 bags, MCAP, PX4 ULog) and compressed text,
// on files written by the real writers (test/io/recorded/make_logs.sh, run as the ctest fixture io_recorded_logs):
// every format must give the numbers of the CSV of the same data.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

namespace fs = std::filesystem;

fs::path recorded(const std::string& name) {
  return test::binary_dir().parent_path() / "test-data" / "recorded" / name;  // io_recorded_logs writes them
}

// Skips (fails under CI) when a fixture is absent: the MCAP ones need npm at generation time.
#define REQUIRE_FIXTURE(path)                                                                   \
  if (!fs::exists(path)) {                                                                      \
    if (::imutk::test::running_in_ci()) FAIL() << (path) << " was not generated in CI";        \
    GTEST_SKIP() << (path) << " not generated (see test/io/recorded/make_logs.sh); skipping";  \
  }

void expect_same_numbers(const ImuLog& log, const ImuLog& csv) {
  ASSERT_EQ(log.channels.size(), csv.channels.size());
  for (std::size_t c = 0; c < csv.channels.size(); ++c) {
    const auto& got = log.channels[c];
    const auto& want = csv.channels[c];
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.units, want.units);
    ASSERT_EQ(got.samples.size(), want.samples.size()) << got.name;
    for (std::size_t i = 0; i < want.samples.size(); ++i)
      ASSERT_NEAR(got.samples[i], want.samples[i], 1e-12) << got.name << " sample " << i;
  }
  ASSERT_EQ(log.time_s.size(), csv.time_s.size());
  for (std::size_t i = 0; i < csv.time_s.size(); ++i) ASSERT_NEAR(log.time_s[i], csv.time_s[i], 1e-9) << i;
}

class EveryFormat : public testing::TestWithParam<const char*> {};

TEST_P(EveryFormat, GivesTheNumbersOfTheCsvAndTheHeaderRate) {
  const fs::path path = recorded(GetParam());
  REQUIRE_FIXTURE(path);
  const ImuLog csv = read_log(recorded("imu.csv"));
  const ImuLog log = read_log(path);
  expect_same_numbers(log, csv);
  EXPECT_NEAR(log.rate_hz, 200.0, 1e-9);
  EXPECT_EQ(log.source, path.string());
  const std::string name = GetParam();
  if (name.find(".csv") != std::string::npos) {
    EXPECT_FALSE(log.recording);
    return;
  }
  ASSERT_TRUE(log.recording);
  EXPECT_EQ(log.recording->topic, "/imu");
  EXPECT_EQ(log.recording->message_type,
            name.find(".bag") != std::string::npos ? "sensor_msgs/Imu" : "sensor_msgs/msg/Imu");
  EXPECT_EQ(log.recording->messages, 2000U);
  EXPECT_EQ(log.recording->time_source, "header");
  EXPECT_TRUE(log.recording->note.empty());
}

INSTANTIATE_TEST_SUITE_P(Recorded, EveryFormat,
                         testing::Values("imu_none.bag", "imu_bz2.bag", "imu_lz4.bag", "imu.db3", "imu_bag",
                                         "imu_split_db3", "imu_none.mcap", "imu_zstd.mcap", "imu_zstd_streamed.mcap", "imu_lz4.mcap",
                                         "imu_unchunked.mcap", "imu_split_mcap", "imu.csv.gz", "imu.csv.zst"));

// Issue 21: rosbag2 compresses MCAP chunks with zstd's streaming API, whose frames carry no content size; such a
// file was refused ("chunk uncompressed size does not match its data"). The fixture's frames must lack it.
TEST(McapReader, ZstdFramesWithoutContentSizeAreRead) {
  const fs::path path = recorded("imu_zstd_streamed.mcap");
  REQUIRE_FIXTURE(path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t frames = 0;
  for (auto at = bytes.find("\x28\xb5\x2f\xfd"); at != std::string::npos && at + 4 < bytes.size();
       at = bytes.find("\x28\xb5\x2f\xfd", at + 4), ++frames) {
    const auto descriptor = static_cast<unsigned char>(bytes[at + 4]);  // RFC 8878, 3.1.1.1.1
    EXPECT_EQ(descriptor >> 6, 0) << "frame at byte " << at << " states a content size";
    EXPECT_EQ(descriptor & 0x20, 0) << "frame at byte " << at << " is single-segment (states its size)";
  }
  EXPECT_GE(frames, 2U);
  expect_same_numbers(read_log(path), read_log(recorded("imu.csv")));
}

// The sqlite3 reader's tasks read ranges of rowids: three ranges here, handed on in order; a message cut short in the
// second range is named by its id (the text topic's message is row 1, so the 100 001st IMU message is id 100 002).
TEST(RecordedReader, Sqlite3RangesGiveTheNumbersInOrder) {
  const fs::path path = recorded("imu_long.db3");
  REQUIRE_FIXTURE(path);
  const ImuLog log = read_log(path);
  expect_same_numbers(log, read_log(recorded("imu_long.csv")));
  EXPECT_EQ(log.recording->messages, 140000U);
  try {
    (void)read_log(recorded("imu_long_bad.db3"));
    ADD_FAILURE() << "a db3 with a message cut short was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("message id 100002"), std::string::npos) << error.what();
  }
}

TEST(RecordedReader, ReceiveTimeGivesTheLoggerRate) {
  for (const char* name : {"imu_lz4.bag", "imu.db3", "imu_zstd.mcap"}) {
    const fs::path path = recorded(name);
    REQUIRE_FIXTURE(path);
    ReadOptions options;
    options.time_source = TimeSource::receive;
    const ImuLog log = read_log(path, options);
    EXPECT_NEAR(log.rate_hz, 1e9 / 5'001'000.0, 1e-6) << name;  // make_logs.py: receive step 5.001 ms
    EXPECT_EQ(log.recording->time_source, "receive");
  }
}

TEST(RecordedReader, ZeroHeaderStampsFallBackToReceiveTimeWithANote) {
  const ImuLog log = read_log(recorded("imu_zero_stamps.db3"));
  EXPECT_EQ(log.recording->time_source, "receive");
  EXPECT_NE(log.recording->note.find("all zero"), std::string::npos);
  EXPECT_NEAR(log.rate_hz, 1e9 / 5'001'000.0, 1e-6);
}

TEST(RecordedReader, ColumnsSelectAndOrderTheChannels) {
  ReadOptions options;
  options.columns = {"accel_z", "gyro_y"};
  const ImuLog log = read_log(recorded("imu.db3"), options);
  const ImuLog csv = read_log(recorded("imu.csv"), options);
  ASSERT_EQ(log.channels.size(), 2U);
  EXPECT_EQ(log.channels[0].name, "accel_z");
  EXPECT_EQ(log.channels[0].units, "m/s^2");
  expect_same_numbers(log, csv);
  options.columns = {"gyro_w"};
  EXPECT_THROW((void)read_log(recorded("imu_lz4.bag"), options), InputError);
}

// Several IMU topics: refused without --topic (listing them), chosen with it; absent, foreign and empty topics.
class TopicSelection : public testing::TestWithParam<const char*> {};

TEST_P(TopicSelection, RefusesAmbiguityAndWrongTopics) {
  const fs::path path = recorded(GetParam());
  REQUIRE_FIXTURE(path);
  try {
    (void)read_log(path);
    FAIL() << "several IMU topics accepted";
  } catch (const UsageError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("/imu "), std::string::npos) << what;
    EXPECT_NE(what.find("/imu2"), std::string::npos) << what;
    EXPECT_NE(what.find("--topic"), std::string::npos) << what;
  }
  ReadOptions options;
  options.topic = "/imu2";
  const ImuLog second = read_log(path, options);
  EXPECT_EQ(second.recording->topic, "/imu2");
  EXPECT_GE(second.samples(), 50U);
  EXPECT_LT(second.samples(), 2000U);
  options.topic = "/imu";
  EXPECT_EQ(read_log(path, options).samples(), 2000U);

  options.topic = "/absent";
  try {
    (void)read_log(path, options);
    FAIL() << "absent topic accepted";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("/imu2"), std::string::npos) << error.what();
  }
  options.topic = "/rosout_text";
  try {
    (void)read_log(path, options);
    FAIL() << "a String topic accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not an IMU message type"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Recorded, TopicSelection,
                         testing::Values("imu_two.bag", "imu_two.db3", "imu_two_zstd.mcap", "imu_two_unchunked.mcap"));

TEST(RecordedReader, AnEmptyImuTopicIsBadInput) {
  ReadOptions options;
  options.topic = "/empty_imu";
  for (const char* name : {"imu_two.db3", "imu_two_lz4.mcap"}) {
    const fs::path path = recorded(name);
    REQUIRE_FIXTURE(path);
    try {
      (void)read_log(path, options);
      FAIL() << name;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("/empty_imu has no messages"), std::string::npos) << error.what();
    }
  }
}

TEST(UlogReader, SensorCombinedGivesTheNumbersOfTheCsv) {
  const ImuLog log = read_log(recorded("imu.ulg"));
  expect_same_numbers(log, read_log(recorded("imu_ulog.csv")));
  EXPECT_NEAR(log.rate_hz, 200.0, 1e-6);
  EXPECT_EQ(log.recording->topic, "sensor_combined:0");
  EXPECT_EQ(log.recording->format, "ulog");
}

TEST(UlogReader, InstancesAreSelectedWithMessage) {
  const fs::path path = recorded("imu_gyros.ulg");
  try {
    (void)read_log(path);
    FAIL() << "three IMU messages accepted";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("sensor_gyro:1"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("--message"), std::string::npos) << error.what();
  }
  ReadOptions csv_options;
  csv_options.columns = {"gyro_x", "gyro_y", "gyro_z"};
  const ImuLog csv = read_log(recorded("imu_ulog.csv"), csv_options);
  ReadOptions options;
  options.message = "sensor_gyro:1";
  const ImuLog gyro = read_log(path, options);
  expect_same_numbers(gyro, csv);  // timestamp_sample is the header time: the same 200 Hz grid
  options.message = "sensor_gyro";  // instance 0
  EXPECT_EQ(read_log(path, options).recording->topic, "sensor_gyro:0");
  options.columns = {"accel_x"};
  EXPECT_THROW((void)read_log(path, options), InputError);  // sensor_gyro has no accelerometer
}

// A file cut anywhere must be refused as bad input naming the file; never read as a shorter log.
TEST(RecordedReader, TruncatedFilesAreBadInput) {
  test::TempDir dir;
  for (const char* name : {"imu_lz4.bag", "imu_bz2.bag", "imu_none.bag", "imu.db3", "imu_none.mcap", "imu_zstd.mcap",
                           "imu_lz4.mcap", "imu_unchunked.mcap", "imu.ulg", "imu.csv.gz", "imu.csv.zst"}) {
    const fs::path path = recorded(name);
    if (!fs::exists(path)) continue;  // the MCAP fixtures are checked by EveryFormat
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const double fraction : {0.5, 0.9, 0.999}) {
      const auto cut = static_cast<std::size_t>(fraction * static_cast<double>(bytes.size()));
      const fs::path truncated = dir / (std::to_string(cut) + "_" + name);
      std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(cut));
      try {
        (void)read_log(truncated);
        ADD_FAILURE() << name << " cut at " << cut << " of " << bytes.size() << " bytes was read";
      } catch (const InputError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find(truncated.string()), std::string::npos) << what;
        if (std::string(name).ends_with(".mcap")) {  // where, and in which topic's messages, the file ends
          EXPECT_NE(what.find("byte"), std::string::npos) << what;
          EXPECT_NE(what.find("/imu"), std::string::npos) << what;
        }
      }
    }
  }
}

// Issue 21: a db3 with its last 2786 bytes cut (or its last page) was read as 297 of 300 samples, exit 0; SQLite
// reads the missing pages as zeros. Its header's page count says the file is short.
TEST(RecordedReader, ADb3CutAtItsEndIsBadInput) {
  const fs::path path = recorded("imu.db3");
  REQUIRE_FIXTURE(path);
  test::TempDir dir;
  const std::uint64_t size = fs::file_size(path);
  for (const std::uint64_t cut : {std::uint64_t{2786}, std::uint64_t{4096}}) {
    const fs::path truncated = dir / ("cut" + std::to_string(cut) + ".db3");
    fs::copy_file(path, truncated);
    fs::resize_file(truncated, size - cut);
    try {
      (void)read_log(truncated);
      ADD_FAILURE() << "imu.db3 without its last " << cut << " bytes was read";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(truncated.string()), std::string::npos) << error.what();
    }
  }
}

// Issue 21: metadata.yaml's relative_file_paths must stay inside the bag's folder unless the user allows it.
TEST(RecordedReader, ABagFolderNamingFilesOutsideItIsRefusedUnlessAllowed) {
  const fs::path bag = recorded("imu_bag");
  REQUIRE_FIXTURE(bag);
  test::TempDir dir;
  fs::copy(bag, dir / "bag");
  fs::rename(dir / "bag" / "imu_bag_0.db3", dir / "elsewhere.db3");
  std::ifstream in(dir / "bag" / "metadata.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = yaml.find("imu_bag_0.db3");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, std::string("imu_bag_0.db3").size(), "../elsewhere.db3");
  std::ofstream(dir / "bag" / "metadata.yaml") << yaml;
  try {
    (void)read_log(dir / "bag");
    ADD_FAILURE() << "a bag folder naming ../elsewhere.db3 was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'../elsewhere.db3' lies outside the bag's folder"), std::string::npos)
        << error.what();
  }
  ReadOptions options;
  options.allow_outside_paths = true;
  EXPECT_EQ(read_log(dir / "bag", options).recording->messages, 2000U);
}

// A split bag is one recording; a bad file in it is named, and so is a file metadata.yaml lists but is missing.
TEST(RecordedReader, SplitBagsNameTheirBadFile) {
  for (const char* name : {"imu_split_db3", "imu_split_mcap"}) {
    const fs::path bag = recorded(name);
    REQUIRE_FIXTURE(bag);
    test::TempDir dir;
    const fs::path copy = dir / name;
    fs::copy(bag, copy);
    fs::path second;
    for (const auto& entry : fs::directory_iterator(copy))
      if (entry.path().filename().string().find("_1") != std::string::npos &&
          entry.path().filename().string().find(std::string(name).ends_with("db3") ? ".db3" : "_zstd.mcap") !=
              std::string::npos)
        second = entry.path();
    ASSERT_FALSE(second.empty()) << name;
    fs::resize_file(second, fs::file_size(second) / 2);
    try {
      (void)read_log(copy);
      ADD_FAILURE() << name << " with a truncated second file was read";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(second.string()), std::string::npos) << error.what();
    }
    fs::remove(second);
    EXPECT_THROW((void)read_log(copy), IoError) << name;
  }
}

TEST(McapReader, ACorruptChunkFailsItsCrc) {
  const fs::path path = recorded("imu_none.mcap");
  REQUIRE_FIXTURE(path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes[bytes.size() / 3] ^= 0x55;  // inside a chunk's message data (the chunks hold nearly all of the file)
  test::TempDir dir;
  std::ofstream(dir / "corrupt.mcap", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    (void)read_log(dir / "corrupt.mcap");
    FAIL() << "corrupt chunk read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("chunk"), std::string::npos) << error.what();
  }
}

TEST(RecordedReader, MagicBytesWinOverTheExtension) {
  test::TempDir dir;
  fs::copy_file(recorded("imu.db3"), dir / "looks_like.csv");
  EXPECT_EQ(read_log(dir / "looks_like.csv").recording->format, "ros2-sqlite3");
  fs::copy_file(recorded("imu.ulg"), dir / "looks_like.bag");
  EXPECT_EQ(read_log(dir / "looks_like.bag").recording->format, "ulog");
}

// A real gyro recording (the EPFL log, 200 s of it) through ROS 1, ROS 2 sqlite3 and MCAP: the same OADEV.
TEST(RecordedReader, RealRecordingGivesTheOadevOfItsCsv) {
  IMUTK_REQUIRE_SHARED(real, "real/epfl_gyro_100hz.csv");
  const std::vector<long> factors{1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048};
  const auto oadev = [&](const ImuLog& log) {
    return allan::compute(log.channels.front().samples, log.rate_hz, allan::DataType::rate, allan::Deviation::oadev,
                          factors);
  };
  ReadOptions options;
  options.columns = {"gyro_x"};
  const auto reference = oadev(read_log(recorded("real/imu.csv"), options));
  for (const char* name : {"real/imu_lz4.bag", "real/imu.db3", "real/imu_zstd.mcap", "real/imu_split_db3",
                           "real/imu_split_mcap"}) {
    REQUIRE_FIXTURE(recorded(name));
    const ImuLog log = read_log(recorded(name), options);
    EXPECT_NEAR(log.rate_hz, 100.0, 1e-9);
    const auto curve = oadev(log);
    ASSERT_EQ(curve.points.size(), reference.points.size());
    for (std::size_t i = 0; i < curve.points.size(); ++i)
      EXPECT_NEAR(curve.points[i].dev, reference.points[i].dev, 1e-9 * reference.points[i].dev) << name;
  }
}

}  // namespace
}  // namespace imutk::io
