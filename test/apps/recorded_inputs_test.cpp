// ROS bags, MCAP, ULog and compressed CSV as inputs of every command that reads a log: allan-variance (JSON input
// names the recording; exit codes and no output on bad input), qr-tune --replay and placement-compare manifests.
// The logs come from the io_recorded_logs fixture (test/io/recorded/make_logs.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "shared_data.hpp"

namespace {

using nlohmann::json;
namespace test = imutk::test;
namespace fs = std::filesystem;

fs::path recorded(const std::string& name) { return test::binary_dir().parent_path() / "test-data/recorded" / name; }
std::string command(const char* name) { return (test::binary_dir() / name).string(); }

#define REQUIRE_FIXTURE(path)                                                             \
  if (!fs::exists(path)) {                                                                \
    if (test::running_in_ci()) FAIL() << (path) << " was not generated in CI";           \
    GTEST_SKIP() << (path) << " not generated (see test/io/recorded/make_logs.sh)";      \
  }

TEST(RecordedInputs, AllanVarianceJsonNamesTheRecordingAndMatchesTheCsv) {
  const auto run = [](const fs::path& log) {
    const auto r = test::run_command(command("allan-variance") + " " + test::shell_quote(log) +
                                     " --columns gyro_x,accel_z --format json -q");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  };
  const json csv = run(recorded("imu.csv"));
  for (const char* name : {"imu_lz4.bag", "imu_bag", "imu_zstd.mcap", "imu.csv.zst"}) {
    REQUIRE_FIXTURE(recorded(name));
    const json j = run(recorded(name));
    EXPECT_EQ(j["results"], csv["results"]) << name;
    EXPECT_EQ(j["input"]["channels"], csv["input"]["channels"]) << name;
    if (std::string(name).find(".csv") != std::string::npos) {
      EXPECT_TRUE(j["input"]["recording"].is_null());
      continue;
    }
    const json& recording = j["input"]["recording"];
    EXPECT_EQ(recording["topic"], "/imu") << name;
    EXPECT_EQ(recording["messages"], 2000) << name;
    EXPECT_EQ(recording["time_source"], "header") << name;
    EXPECT_NEAR(recording["rate_hz"].get<double>(), 200.0, 1e-9) << name;
    EXPECT_NE(recording["message_type"].get<std::string>().find("sensor_msgs/"), std::string::npos) << name;
  }
}

// Issue 21's reproducer: a PX4 log whose sensor_combined has 8 dropouts was refused (exit 3); it is to be analysed
// whole, no difference across a dropout, with the gaps in the JSON; --strict-gaps keeps the refusal. The same
// dropouts in a ROS 2 .db3, a ROS 1 bag and an MCAP file are analysed the same way.
TEST(RecordedInputs, LogsWithDropoutsAreAnalysedAcrossThem) {
  json first_double;
  for (const char* name : {"imu_gaps.ulg", "imu_gaps.db3", "imu_gaps.bag", "imu_gaps_zstd.mcap"}) {
    SCOPED_TRACE(name);
    const fs::path log = recorded(name);
    REQUIRE_FIXTURE(log);
    const auto r = test::run_command(command("allan-variance") + " " + test::shell_quote(log) +
                                     " --columns gyro_x --format json -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json document = json::parse(r.out);
    const json& input = document["input"];
    EXPECT_EQ(input["samples"], 2000 - (3 + 4 + 5 + 6 + 7 + 8 + 9 + 10));
    EXPECT_EQ(input["gaps"], 8);
    ASSERT_EQ(input["gap_list"].size(), 8u);
    for (int k = 0; k < 8; ++k) {
      EXPECT_EQ(input["gap_list"][k]["missing_samples"], 3 + k) << k;
      EXPECT_NEAR(input["gap_list"][k]["at_s"].get<double>(), (200.0 * (k + 1) - 1) / 200.0, 1e-6) << k;
    }
    // The ULog's logger clock starts at 10 s; the ROS stamps at the fixture's T0 (make_logs.py).
    const bool ulog = std::string(name).find(".ulg") != std::string::npos;
    EXPECT_NEAR(input["first_time_s"].get<double>(), ulog ? 10.0 : 1'700'000'000.123456789, 1e-6);
    EXPECT_NEAR(input["duration_s"].get<double>(), 1999 / 200.0, 1e-6) << "last - first, the dropouts included";
    EXPECT_EQ(input["gaps_analysed_across"], true);
    if (!ulog) {  // float64 samples: the three give the same deviations (the ULog holds float32)
      if (first_double.is_null()) first_double = document["results"];
      EXPECT_EQ(document["results"], first_double);
    }
    const auto strict = test::run_command(command("allan-variance") + " " + test::shell_quote(log) + " --strict-gaps -q");
    EXPECT_EQ(strict.exit_code, 3) << strict.err;
    EXPECT_NE(strict.err.find("gap"), std::string::npos) << strict.err;
  }
}

// Issue 21: binary logs on a pipe (`cat log.ulg | allan-variance -`) were refused; they are spooled (io/spool.hpp)
// and read as the file: the same JSON but for the path, errors name "-", no spool file is left in $TMPDIR.
TEST(RecordedInputs, BinaryLogsOnAPipeAreReadAsTheFile) {
  test::TempDir spool;
  const auto run = [&](const std::string& input, const std::string& extra = "") {
    return test::run_command("TMPDIR=" + test::shell_quote(spool.path()) + " " + input + " " +
                             command("allan-variance") + " " + extra + " --columns gyro_x --format json -q");
  };
  std::size_t read = 0;
  for (const char* name : {"imu.ulg", "imu_zstd.mcap", "imu.db3", "imu_lz4.bag", "imu_gaps.bag"}) {
    SCOPED_TRACE(name);
    const fs::path log = recorded(name);
    REQUIRE_FIXTURE(log);
    const auto file = run("", test::shell_quote(log));
    const auto piped = run("cat " + test::shell_quote(log) + " |", "-");
    ASSERT_EQ(piped.exit_code, 0) << piped.err;
    json a = json::parse(file.out), b = json::parse(piped.out);
    EXPECT_EQ(b["input"]["path"], "-");
    EXPECT_EQ(a["results"], b["results"]);
    for (json* d : {&a, &b})
      for (const char* key : {"path", "read_s", "compute_s"}) (*d)["input"].erase(key);
    EXPECT_EQ(a["input"], b["input"]);
    // A FIFO-like path (process substitution) takes the same way.
    const auto substituted = test::run_command("bash -c " + test::shell_quote(
        command("allan-variance") + " <(cat " + test::shell_quote(log) + ") --columns gyro_x --format json -q"));
    ASSERT_EQ(substituted.exit_code, 0) << substituted.err;
    EXPECT_EQ(json::parse(substituted.out)["results"], a["results"]);
    ++read;
  }
  EXPECT_EQ(read, 5u);

  // A cut bag on a pipe: exit 3 naming "-", not the spool's /proc or $TMPDIR path.
  std::ifstream in(recorded("imu_lz4.bag"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(spool / "cut.bag", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  const auto cut = run("cat " + test::shell_quote(spool / "cut.bag") + " |", "-");
  EXPECT_EQ(cut.exit_code, 3) << cut.err;
  EXPECT_EQ(cut.err.rfind("allan-variance: error: -:", 0), 0u) << cut.err;
  EXPECT_EQ(cut.err.find("/proc/"), std::string::npos) << cut.err;
  EXPECT_EQ(cut.err.find("imutk-spool"), std::string::npos) << cut.err;
  fs::remove(spool / "cut.bag");
  EXPECT_TRUE(fs::is_empty(spool.path())) << "a spool file was left in $TMPDIR";
}

// The thesis's MAT file on a pipe (larger than a pipe buffer, read by matio at offsets): the file's results.
TEST(RecordedInputs, AMatFileOnAPipeIsReadAsTheFile) {
  IMUTK_REQUIRE_SHARED(mat, "thesis/Gyroreadings.mat");
  const std::string options = " --variable GyroData --scale 0.00875 --units deg/s --rate 95 --format json -q";
  const auto file = test::run_command(command("allan-variance") + " " + test::shell_quote(mat) + options);
  const auto piped = test::run_command("cat " + test::shell_quote(mat) + " | " + command("allan-variance") + " -" + options);
  ASSERT_EQ(file.exit_code, 0) << file.err;
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(json::parse(file.out)["results"], json::parse(piped.out)["results"]);
  EXPECT_EQ(json::parse(piped.out)["input"]["samples"], json::parse(file.out)["input"]["samples"]);
}

TEST(RecordedInputs, AllanVarianceExitCodesAndNothingWritten) {
  test::TempDir dir;
  const fs::path out = dir / "out.json";
  const auto run = [&](const std::string& args) {
    return test::run_command(command("allan-variance") + " " + args + " --format json -q -o " + test::shell_quote(out));
  };
  auto r = run(test::shell_quote(recorded("imu_two.db3")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/imu2"), std::string::npos) << r.err;
  r = run(test::shell_quote(recorded("imu_two.bag")) + " --topic /rosout_text");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  r = run(test::shell_quote(recorded("imu.db3")) + " --time-source sideways");
  EXPECT_EQ(r.exit_code, 2) << r.err;

  std::ifstream in(recorded("imu_lz4.bag"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "cut.bag", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  r = run(test::shell_quote(dir / "cut.bag"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("cut.bag"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  r = run(test::shell_quote(recorded("imu_zero_stamps.db3")) + " --taus 0.005001");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: header stamps are all zero"), std::string::npos) << r.err;
}

TEST(RecordedInputs, QrTuneReplaysABagAsItsCsv) {
  const auto run = [](const fs::path& log, const std::string& extra = "") {
    const auto r = test::run_command(command("qr-tune") + " --replay " + test::shell_quote(log) +
                                     " --gyro gyro_x --accel accel_y,accel_z --skip 1 --csv none --plot none "
                                     "--format json -q" + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  };
  const std::string csv = run(recorded("imu.csv"));
  EXPECT_EQ(run(recorded("imu_bz2.bag")), csv);
  EXPECT_EQ(run(recorded("imu_two.db3"), " --topic /imu"), csv);
  if (fs::exists(recorded("imu_lz4.mcap"))) {
    EXPECT_EQ(run(recorded("imu_lz4.mcap")), csv);
  }
}

TEST(RecordedInputs, PlacementManifestsTakeRecordedLogs) {
  test::TempDir dir;
  const auto entry = [](const char* file, const char* column, const char* extra = "") {
    return std::string(R"({"file": )") + json(recorded(file).string()).dump() + R"(, "value_column": ")" + column +
           "\"" + extra + "}";
  };
  std::ofstream(dir / "m.json") << R"({"name": "recorded", "groups": [)"
                                << R"({"position": "A", "motor": "enabled", "recordings": [)"
                                << entry("imu_lz4.bag", "gyro_x") << "," << entry("imu.db3", "gyro_y") << "]},"
                                << R"({"position": "B", "motor": "enabled", "recordings": [)"
                                << entry("imu.ulg", "accel_x") << ","
                                << entry("imu_two.db3", "gyro_z", R"(, "topic": "/imu2")") << "]}]}";
  // The fixtures lie outside the manifest's folder: refused (issue 21) unless the user allows it.
  const std::string run = command("placement-compare") + " " + test::shell_quote(dir / "m.json") + " -q -o " +
                          test::shell_quote(dir / "out");
  const auto refused = test::run_command(run);
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("lies outside the manifest's folder"), std::string::npos) << refused.err;
  const auto r = test::run_command(run + " --allow-outside-paths");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(std::ifstream(dir / "out" / "results.json"));
  EXPECT_NE(results.dump().find("imu_two.db3"), std::string::npos);
}

}  // namespace
