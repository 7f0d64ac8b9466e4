// The allan-variance command: Stable32's PHASE.DAT tables through the whole command, its formats, and the exit
// code, message and absence of output for each bad input a user is likely to give.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "shared_data.hpp"

namespace {

using nlohmann::json;
namespace test = imutk::test;

std::string allan_variance() { return (test::binary_dir() / "allan-variance").string(); }
std::string imu_synth() { return (test::binary_dir() / "imu-synth").string(); }

struct Stable32Row {
  long m = 0;
  double tau = 0;
  long n = 0;
  int alpha = 0;
  double lo = 0, dev = 0, hi = 0;
};

// Rows of a Stable32 table: AF, tau, #, alpha, min sigma, sigma, max sigma ('#' lines are comments).
std::vector<Stable32Row> read_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<Stable32Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.find('#') != std::string::npos) continue;
    std::istringstream fields(line);
    Stable32Row row;
    if (fields >> row.m >> row.tau >> row.n >> row.alpha >> row.lo >> row.dev >> row.hi) rows.push_back(row);
  }
  return rows;
}

double relative(double value, double reference) { return std::fabs(value - reference) / std::fabs(reference); }

const json* find_result(const json& document, const std::string& deviation) {
  for (const auto& result : document["results"])
    if (result["deviation"] == deviation) return &result;
  return nullptr;
}

const json* find_point(const json& result, long m) {
  for (const auto& point : result["points"])
    if (point["m"].get<long>() == m) return &point;
  return nullptr;
}

// Every row of every Stable32 octave table: deviation within 1e-4 and bounds within 1e-3 (relative), the same
// number of terms and the same identified noise type.
TEST(AllanVarianceCommand, MatchesEveryStable32OctaveTableOfPhaseDat) {
  IMUTK_REQUIRE_SHARED(folder, "reference/stable32/phasedat");
  test::TempDir dir;
  const auto r = test::run_command(allan_variance() + " " + test::shell_quote(folder / "PHASE.DAT") +
                                   " --rate 1 --data-type angle --deviation adev,oadev,mdev,hdev,ohdev,tdev,totdev"
                                   " --taus octave --noise-id stable32 --format json -o " + test::shell_quote(dir / "out.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json document = json::parse(imutk::read_file(dir / "out.json"));
  EXPECT_EQ(document["input"]["samples"], 1001);
  EXPECT_EQ(document["input"]["rate_hz"], 1.0);
  ASSERT_EQ(document["results"].size(), 7U);
  double worst_dev = 0, worst_bound = 0;
  int rows = 0;
  for (const char* deviation : {"adev", "oadev", "mdev", "hdev", "ohdev", "tdev", "totdev"}) {
    const auto table = read_table(folder / ("phase_dat_" + std::string(deviation) + "_octave.txt"));
    ASSERT_FALSE(table.empty()) << deviation;
    const json* result = find_result(document, deviation);
    ASSERT_NE(result, nullptr) << deviation;
    EXPECT_EQ((*result)["channel"], "c1");
    EXPECT_EQ((*result)["data_type"], "angle");
    EXPECT_EQ((*result)["noise_id"], "stable32");
    for (const auto& row : table) {
      const json* point = find_point(*result, row.m);
      ASSERT_NE(point, nullptr) << deviation << " m=" << row.m;
      ++rows;
      EXPECT_DOUBLE_EQ((*point)["tau"].get<double>(), row.tau);
      EXPECT_EQ((*point)["n"].get<long>(), row.n) << deviation << " m=" << row.m;
      EXPECT_EQ((*point)["alpha"].get<int>(), row.alpha) << deviation << " m=" << row.m;
      const double dev = relative((*point)["dev"].get<double>(), row.dev);
      const double lo = relative((*point)["lo"].get<double>(), row.lo);
      const double hi = relative((*point)["hi"].get<double>(), row.hi);
      EXPECT_LT(dev, 1e-4) << deviation << " m=" << row.m;
      EXPECT_LT(lo, 1e-3) << deviation << " m=" << row.m << " lo";
      EXPECT_LT(hi, 1e-3) << deviation << " m=" << row.m << " hi";
      EXPECT_GT((*point)["edf"].get<double>(), 0.0);
      worst_dev = std::max(worst_dev, dev);
      worst_bound = std::max({worst_bound, lo, hi});
    }
  }
  EXPECT_EQ(rows, 57);
  std::cout << "PHASE.DAT octave: " << rows << " rows, max relative error dev " << worst_dev << ", bounds "
            << worst_bound << "\n";
}

// The "all tau" tables (deviations only; Stable32 prints no bounds there) with --taus all and csv output.
TEST(AllanVarianceCommand, MatchesStable32AllTauTablesThroughCsv) {
  IMUTK_REQUIRE_SHARED(folder, "reference/stable32/phasedat");
  const auto r = test::run_command(allan_variance() + " " + test::shell_quote(folder / "PHASE.DAT") +
                                   " --rate 1 --data-type angle --deviation adev,oadev,mdev --taus all --noise-id stable32 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "channel,units,deviation,data_type,tau,m,n,dev,lo,hi,alpha,edf");
  std::map<std::string, std::map<long, std::pair<long, double>>> computed;  // deviation -> m -> (n, dev)
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    ASSERT_EQ(fields.size(), 12U) << line;
    computed[fields[2]][std::stol(fields[5])] = {std::stol(fields[6]), std::stod(fields[7])};
  }
  for (const char* deviation : {"adev", "oadev", "mdev"}) {
    const auto table = read_table(folder / ("phase_dat_" + std::string(deviation) + ".txt"));
    ASSERT_GT(table.size(), 100U);
    for (const auto& row : table) {
      const auto found = computed[deviation].find(row.m);
      ASSERT_NE(found, computed[deviation].end()) << deviation << " m=" << row.m;
      EXPECT_EQ(found->second.first, row.n) << deviation << " m=" << row.m;
      EXPECT_LT(relative(found->second.second, row.dev), 1e-4) << deviation << " m=" << row.m;
    }
  }
}

TEST(AllanVarianceCommand, TableAndStdinAndUnitsAndScale) {
  test::TempDir dir;
  ASSERT_EQ(test::run_command(imu_synth() + " --rate 100 --duration 100s --seed 3 --channel gx:white=0.005 "
                              "--channel gy:white=0.01 -q -o " + test::shell_quote(dir / "log.csv")).exit_code, 0);
  const auto table = test::run_command("cat " + test::shell_quote(dir / "log.csv") + " | " + allan_variance() + " - --quiet");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("gx [deg/s]  OADEV  (rate data)"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("gy [deg/s]  OADEV"), std::string::npos);
  EXPECT_NE(table.out.find("10000 samples at 100 Hz"), std::string::npos);
  // --scale 1/2 halves every deviation; --units replaces the unit; --columns selects and orders.
  const auto plain = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") + " --format json");
  const auto scaled = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") +
                                        " --columns gy --scale gy=1/2 --units rad/s --format json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(scaled.exit_code, 0) << scaled.err;
  const json a = json::parse(plain.out), b = json::parse(scaled.out);
  ASSERT_EQ(a["results"].size(), 2U);
  ASSERT_EQ(b["results"].size(), 1U);
  EXPECT_EQ(b["results"][0]["channel"], "gy");
  EXPECT_EQ(b["results"][0]["units"], "rad/s");
  EXPECT_NEAR(b["results"][0]["points"][3]["dev"].get<double>() / a["results"][1]["points"][3]["dev"].get<double>(),
              0.5, 1e-12);
  // White noise N = 0.005 deg/s*sqrt(s): ADEV(1 s) ~ N.
  const auto& gx = a["results"][0];
  EXPECT_NEAR(gx["points"][0]["tau"].get<double>(), 0.01, 1e-12);  // rate from the time column's median step
  for (const auto& point : gx["points"])
    if (point["m"] == 128) {
      EXPECT_NEAR(point["dev"].get<double>() * std::sqrt(1.28) / 0.005, 1.0, 0.1);
    }
}

// Issue 21 (critical): `-o /dev/null` as root turned the device into a regular file, and an output symlink was
// replaced by a file. Every output (JSON, figure, Kalibr) onto a device is written in place; a link is followed.
TEST(AllanVarianceCommand, OutputsOntoADeviceOrASymlinkKeepWhatTheyAre) {
  test::TempDir dir;
  ASSERT_EQ(test::run_command(imu_synth() + " --rate 100 --duration 60s --seed 4 --channel gx:white=0.005 -q -o " +
                              test::shell_quote(dir / "log.csv")).exit_code, 0);
  const auto to_null = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") +
                                         " --format json -q -o /dev/null");
  ASSERT_EQ(to_null.exit_code, 0) << to_null.err;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  // /dev/stdout onto a pipe: /proc's link reads "pipe:[N]", which must be written through, not resolved.
  const auto to_pipe = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") +
                                         " --format json -q -o /dev/stdout | cat");
  ASSERT_EQ(to_pipe.exit_code, 0) << to_pipe.err;
  EXPECT_EQ(json::parse(to_pipe.out)["results"].size(), 1U);
  std::filesystem::create_directories(dir / "results");
  std::filesystem::create_symlink("results/allan.json", dir / "latest.json");
  const auto linked = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") +
                                        " --format json -q -o " + test::shell_quote(dir / "latest.json"));
  ASSERT_EQ(linked.exit_code, 0) << linked.err;
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "latest.json"));
  EXPECT_EQ(json::parse(imutk::read_file(dir / "results" / "allan.json"))["results"].size(), 1U);
  // A socket is neither a file to replace nor a stream to write: exit 4 naming it, before any work.
  const auto socket = test::run_command("python3 -c 'import socket,sys; s=socket.socket(socket.AF_UNIX); "
                                        "s.bind(sys.argv[1])' " + test::shell_quote(dir / "sock"));
  ASSERT_EQ(socket.exit_code, 0) << socket.err;
  const auto onto_socket = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") +
                                             " --format json -o " + test::shell_quote(dir / "sock"));
  EXPECT_EQ(onto_socket.exit_code, 4) << onto_socket.err;
  EXPECT_NE(onto_socket.err.find("sock"), std::string::npos) << onto_socket.err;
  EXPECT_NE(onto_socket.err.find("not a regular file"), std::string::npos) << onto_socket.err;
  EXPECT_TRUE(std::filesystem::is_socket(dir / "sock"));
}

// Issue 21: a log with gaps is analysed whole by default (no difference across a gap), the gaps are in the table
// and the JSON; --strict-gaps keeps the refusal, --accept-gaps the longest segment.
TEST(AllanVarianceCommand, GapsAreAnalysedAcrossUnlessStrict) {
  test::TempDir dir;
  std::ofstream csv(dir / "gap.csv");
  csv << "time,gx\n";
  for (int i = 0; i < 400; ++i)
    if (i < 100 || i >= 110) csv << 1000 + i * 0.01 << "," << std::sin(i * 1.7) << "\n";
  csv.close();
  const std::string log = test::shell_quote(dir / "gap.csv");
  const auto refused = test::run_command(allan_variance() + " " + log + " --strict-gaps");
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("gap.csv"), std::string::npos) << refused.err;
  const auto table = test::run_command(allan_variance() + " " + log);
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("390 samples"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("# analysed across 1 gap, 0.1 s in all (10 missing samples), the longest 0.1 s; after 0.99 s"),
            std::string::npos)
      << table.out;
  EXPECT_NE(table.out.find("# bounds across gaps take the segments as independent"), std::string::npos) << table.out;
  const auto analysed = test::run_command(allan_variance() + " " + log + " --format json");
  ASSERT_EQ(analysed.exit_code, 0) << analysed.err;
  const json whole = json::parse(analysed.out);
  EXPECT_EQ(whole["input"]["samples"], 390);
  EXPECT_EQ(whole["input"]["gaps"], 1);
  EXPECT_EQ(whole["input"]["gaps_analysed_across"], true);
  EXPECT_NEAR(whole["input"]["first_time_s"].get<double>(), 1000.0, 1e-9);
  EXPECT_NEAR(whole["input"]["last_time_s"].get<double>(), 1003.99, 1e-9);
  EXPECT_NEAR(whole["input"]["duration_s"].get<double>(), 3.99, 1e-9);
  EXPECT_NEAR(whole["input"]["total_gap_s"].get<double>(), 0.1, 1e-9);
  ASSERT_EQ(whole["input"]["gap_list"].size(), 1u);
  EXPECT_EQ(whole["input"]["gap_list"][0]["sample"], 100);
  EXPECT_NEAR(whole["input"]["gap_list"][0]["at_s"].get<double>(), 0.99, 1e-9);
  EXPECT_EQ(whole["input"]["gap_list"][0]["missing_samples"], 10);
  // At m = 1 the terms are those of the two segments alone: (101 - 2) + (291 - 2).
  EXPECT_EQ(whole["results"][0]["points"][0]["n"], 99 + 289);

  const auto accepted = test::run_command(allan_variance() + " " + log + " --accept-gaps --format json");
  ASSERT_EQ(accepted.exit_code, 0) << accepted.err;
  const json document = json::parse(accepted.out);
  EXPECT_EQ(document["input"]["gaps"], 1);
  EXPECT_EQ(document["input"]["samples"], 290);  // the longest continuous segment
  EXPECT_EQ(document["input"]["longest_gap_samples"], 10);
  EXPECT_EQ(document["input"]["gaps_analysed_across"], false);
  EXPECT_NEAR(document["input"]["first_time_s"].get<double>(), 1001.1, 1e-9);
  const auto both = test::run_command(allan_variance() + " " + log + " --accept-gaps --strict-gaps");
  EXPECT_EQ(both.exit_code, 2) << both.err;
}

// Issue 21: a SIGKILL mid-write leaves "<out>.tmp.<pid>" (here made as it is left: an 11 MB temporary named after a
// process that has ended); any command that writes into that folder removes it at start-up, not only the next write
// of the same output, and before reading its log, so a run that then fails cleans up too.
TEST(AllanVarianceCommand, StartUpRemovesTheTemporaryOfAKilledRun) {
  test::TempDir dir;
  const auto ended = test::run_command("sh -c 'echo $$'");  // its pid belongs to no process once it has exited
  ASSERT_EQ(ended.exit_code, 0);
  const std::string pid = ended.out.substr(0, ended.out.find('\n'));
  const auto stale = dir / ("big.csv.tmp." + pid);
  std::ofstream(stale, std::ios::binary) << std::string(11 << 20, '1');
  ASSERT_TRUE(std::filesystem::exists(stale));
  const auto failed = test::run_command(allan_variance() + " /nonexistent/log.csv -o " +
                                        test::shell_quote(dir / "other.txt"));
  EXPECT_NE(failed.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(stale)) << "removed at start-up by a command writing another output";
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

struct BadInput {
  std::string arguments;  // after the binary; LOG stands for a valid log, DIR for a temporary folder
  int exit_code;
  std::string message;  // a part of the one-line error
};

TEST(AllanVarianceCommand, BadInputsGiveOneLineErrorsExitCodesAndNoOutputFile) {
  test::TempDir dir;
  ASSERT_EQ(test::run_command(imu_synth() + " --rate 100 --duration 20s --channel gx:white=0.005 -q -o " +
                              test::shell_quote(dir / "log.csv")).exit_code, 0);
  { std::ofstream(dir / "empty.csv"); }
  std::ofstream(dir / "text.csv") << "t,gx\n0,1\n0.01,abc\n0.02,3\n";
  std::ofstream(dir / "nan.csv") << "t,gx\n0,1\n0.01,nan\n0.02,3\n";
  std::ofstream(dir / "ragged.csv") << "t,gx,gy\n0,1,2\n0.01,3\n0.02,4,5\n";
  std::ofstream(dir / "fake.mat") << "this is not a MAT file";
  const std::vector<BadInput> cases = {
      {"DIR/missing.csv", 4, "missing.csv"},
      {"DIR", 4, "folder"},
      {"LOG --columns gq", 3, "'gq' not found"},
      {"LOG --rate 0", 2, "--rate"},
      {"LOG --rate -100", 2, "--rate"},
      {"LOG --rate nan", 2, "--rate must be a finite number"},
      {"LOG --rate inf", 2, "--rate must be a finite number"},
      {"LOG --rate 0", 2, "--rate must be positive"},
      {"LOG --rate 50", 3, "disagrees"},
      {"LOG --confidence 1.5", 2, "--confidence"},
      {"LOG --confidence 0", 2, "--confidence"},
      {"LOG --taus log:0", 2, "log:0"},
      {"LOG --taus weekly", 2, "weekly"},
      {"LOG --taus 0.015", 2, "0.015"},
      {"LOG --deviation oadev,foo", 2, "unknown deviation 'foo'"},
      {"LOG --data-type phase", 2, "phase"},
      {"LOG --format xml", 2, "xml"},
      {"LOG --noise-id stable33", 2, "stable33"},
      {"LOG --time-unit hours", 2, "hours"},
      {"LOG --scale abc", 2, "abc"},
      {"LOG --scale gx=0", 2, "gx=0"},
      {"LOG --time-column none", 2, "--rate"},
      {"DIR/empty.csv", 3, "empty"},
      {"DIR/text.csv", 3, "text.csv:3:2"},
      {"DIR/nan.csv", 3, "nan.csv:3"},
      {"DIR/ragged.csv", 3, "ragged.csv:3"},
      {"DIR/fake.mat", 3, "fake.mat"},
      {"", 2, "LOG is required"},
      {"LOG --no-such-option", 2, "no-such-option"},
  };
  for (const auto& bad : cases) {
    std::string arguments = bad.arguments;
    for (auto at = arguments.find("LOG"); at != std::string::npos; at = arguments.find("LOG"))
      arguments.replace(at, 3, test::shell_quote(dir / "log.csv"));
    for (auto at = arguments.find("DIR"); at != std::string::npos; at = arguments.find("DIR"))
      arguments.replace(at, 3, dir.path().string());
    const auto out = dir / "out.json";
    const auto r = test::run_command(allan_variance() + " " + arguments + " --format json -o " + test::shell_quote(out));
    EXPECT_EQ(r.exit_code, bad.exit_code) << bad.arguments << ": " << r.err;
    EXPECT_NE(r.err.find("allan-variance: error: "), std::string::npos) << bad.arguments << ": " << r.err;
    EXPECT_NE(r.err.find(bad.message), std::string::npos) << bad.arguments << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << bad.arguments;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad.arguments;
  }
  // Output into a missing folder or onto a folder: I/O error before any work, nothing created.
  const auto missing = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") + " -o " +
                                         test::shell_quote(dir / "no" / "such" / "out.json"));
  EXPECT_EQ(missing.exit_code, 4);
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  const auto onto_folder = test::run_command(allan_variance() + " " + test::shell_quote(dir / "log.csv") + " -o " + test::shell_quote(dir.path()));
  EXPECT_EQ(onto_folder.exit_code, 4);
  // No temporary file is left behind by any of the failures.
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
