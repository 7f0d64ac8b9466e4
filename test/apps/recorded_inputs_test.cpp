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
// whole, no difference across a dropout, with the gaps in the JSON; --strict-gaps keeps the refusal.
// DISABLED: still open. Text logs with gaps are analysed across them (AllanVarianceCommand tests), but this ULog is
// still refused with "gap in the time column" after the two issue-21 branches were merged; not yet diagnosed.
TEST(RecordedInputs, DISABLED_AUlogWithDropoutsIsAnalysedAcrossThem) {
  const fs::path log = recorded("imu_gaps.ulg");
  REQUIRE_FIXTURE(log);
  const auto r = test::run_command(command("allan-variance") + " " + test::shell_quote(log) +
                                   " --columns gyro_x --format json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json input = json::parse(r.out)["input"];
  EXPECT_EQ(input["samples"], 2000 - (3 + 4 + 5 + 6 + 7 + 8 + 9 + 10));
  EXPECT_EQ(input["gaps"], 8);
  ASSERT_EQ(input["gap_list"].size(), 8u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(input["gap_list"][k]["missing_samples"], 3 + k) << k;
    EXPECT_NEAR(input["gap_list"][k]["at_s"].get<double>(), (200.0 * (k + 1) - 1) / 200.0, 1e-6) << k;
  }
  EXPECT_NEAR(input["first_time_s"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(input["duration_s"].get<double>(), 1999 / 200.0, 1e-6) << "last - first, the dropouts included";
  EXPECT_EQ(input["gaps_analysed_across"], true);
  const auto strict = test::run_command(command("allan-variance") + " " + test::shell_quote(log) + " --strict-gaps -q");
  EXPECT_EQ(strict.exit_code, 3) << strict.err;
  EXPECT_NE(strict.err.find("gap"), std::string::npos) << strict.err;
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
