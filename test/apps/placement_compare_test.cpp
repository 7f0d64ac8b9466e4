// The placement-compare command: Table 4.1 from the thesis's own data, the demo data set, outputs, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "imutk/core/atomic_file.hpp"
#include "shared_data.hpp"
#include "svg_legend.hpp"

namespace {

// The robot and gyro a --simulate is given (the shipped thesis plant by its full path, so it works from any folder).
std::string thesis_robot(bool plant = true, bool gyro = true) {
  return (plant ? " --sim-plant " + (std::filesystem::current_path() / "data" / "plants" / "thesis-text.json").string()
                : std::string()) +
         (gyro ? " --sim-gyro-noise N=0.00905,B=0.00395,K=0.014 " : " ");
}


using nlohmann::json;
namespace test = imutk::test;

std::string placement_compare() { return (test::binary_dir() / "placement-compare").string(); }

double round2(double value) { return std::round(value * 100.0) / 100.0; }

// Table 4.1 of the thesis (README of ../shared/thesis): mean of stds / mean of means per group, degrees.
struct Published {
  const char* name;
  double std, mean;
};
constexpr Published kTable41[] = {{"A", 0.92, 44.19}, {"B", 0.87, 44.44}, {"C", 0.59, 44.26},
                                  {"D", 0.52, 44.00}, {"E", 0.42, 44.15}, {"E (motor disabled)", 0.11, 44.40}};

TEST(PlacementCompare, ThesisTable41RecomputedAndOnlyTheUnsupportedFigureFlagged) {
  IMUTK_REQUIRE_SHARED(manifest, "thesis/placements.json");
  test::TempDir dir;
  const auto r = test::run_command(placement_compare() + " " + manifest.string() + " -q -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  const auto& groups = results.at("groups");
  ASSERT_EQ(groups.size(), 6u);
  for (std::size_t g = 0; g < 6; ++g) {
    const auto& group = groups[g];
    const Published& table = kTable41[g];
    SCOPED_TRACE(table.name);
    EXPECT_EQ(group.at("name"), table.name);
    EXPECT_EQ(group.at("recordings").size(), 6u);
    const double mean_of_stds = group.at("mean_of_stds");
    const double mean_of_means = group.at("mean_of_means");
    // Every standard deviation of Table 4.1 is reproduced to two decimals.
    EXPECT_EQ(round2(mean_of_stds), table.std);
    if (g == 1) {
      // B's mean is the one figure the data do not support: 44.57, not 44.44.
      EXPECT_EQ(round2(mean_of_means), 44.57);
      EXPECT_EQ(group.at("mismatch"), json::array({"mean"}));
      EXPECT_FALSE(group.at("published").at("mean").at("supported").get<bool>());
    } else {
      EXPECT_EQ(round2(mean_of_means), table.mean);
      EXPECT_TRUE(group.at("mismatch").empty());
    }
    EXPECT_TRUE(group.at("published").at("std").at("supported").get<bool>());
    // The pooled std lies inside its bootstrap interval, which is wider than the chi-squared one.
    const auto boot = group.at("pooled_std_bootstrap_ci");
    const auto chi2 = group.at("pooled_std_ci");
    const double pooled = group.at("pooled_std");
    EXPECT_LT(boot[0].get<double>(), pooled);
    EXPECT_GT(boot[1].get<double>(), pooled);
    EXPECT_GT(boot[1].get<double>() - boot[0].get<double>(), chi2[1].get<double>() - chi2[0].get<double>());
  }
  // The tests, in the ranking's words: E quietest, and quieter than A.
  const auto& across = results.at("tests").at("across_placements");
  ASSERT_EQ(across.size(), 1u);  // the motor-enabled placements; E motor disabled has no other placement
  EXPECT_EQ(across[0].at("at"), json({{"motor", "enabled"}}));
  const auto& ranking = across[0].at("ranking");
  ASSERT_EQ(ranking.size(), 5u);
  EXPECT_EQ(ranking[0].at("group"), "E");
  const auto& beats = ranking[0].at("significantly_quieter_than");
  EXPECT_NE(std::find(beats.begin(), beats.end(), "A"), beats.end());
  EXPECT_LT(across[0].at("primary").at("p").get<double>(), 0.05);
  EXPECT_EQ(results.at("tests").at("paired").size(), 1u);
  EXPECT_EQ(results.at("tests").at("paired")[0].at("factor"), "motor");
  // The recommendation opens the report: E, with its bootstrap probability of being best.
  ASSERT_EQ(results.at("recommendation").size(), 1u);
  EXPECT_EQ(results.at("recommendation")[0].at("best"), "E");
  EXPECT_GT(results.at("recommendation")[0].at("candidates")[0].at("probability_best").get<double>(), 0.5);
  EXPECT_NE(r.err.find("legacy keys read as"), std::string::npos) << r.err;
  const std::string html = imutk::read_file(dir / "out" / "report.html");
  EXPECT_NE(html.find("E is quieter than A"), std::string::npos);
  EXPECT_NE(html.find("class=\"mismatch\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.md"));
  for (const char* figure : {"time_series", "std_per_group", "oadev_per_group"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "figures" / (std::string(figure) + ".svg"))) << figure;
}

TEST(PlacementCompare, DemoDataSetIsShapedLikeTheThesis) {
  test::TempDir dir;
  const auto r = test::run_command(placement_compare() + " --demo -o " + (dir / "demo").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("E is the quietest"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "demo" / "data" / "placements.json"));
  const json results = json::parse(imutk::read_file(dir / "demo" / "results.json"));
  ASSERT_EQ(results.at("groups").size(), 6u);
  for (std::size_t g = 0; g < 6; ++g) {
    const auto& group = results["groups"][g];
    SCOPED_TRACE(group.at("name").get<std::string>());
    ASSERT_EQ(group.at("recordings").size(), 6u);
    for (const auto& recording : group["recordings"]) {
      EXPECT_EQ(recording.at("n"), 2200);
      EXPECT_NEAR(recording.at("rate_hz").get<double>(), 304.3, 0.5);
      EXPECT_NEAR(recording.at("duration_s").get<double>(), 7.23, 0.02);
    }
    EXPECT_NEAR(group.at("mean_of_means").get<double>(), 44.3, 0.5);
    // The generator's noise levels are chosen like Table 4.1's.
    EXPECT_NEAR(group.at("mean_of_stds").get<double>(), kTable41[g].std, 0.1 * kTable41[g].std);
  }
}

TEST(PlacementCompare, FormatConfidenceAndDefaultFolder) {
  test::TempDir dir;
  ASSERT_EQ(test::run_command(placement_compare() + " --demo -q --format json --confidence 0.9 -o " +
                              (dir / "d").string())
                .exit_code,
            0);
  EXPECT_TRUE(std::filesystem::exists(dir / "d" / "results.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "d" / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(dir / "d" / "report.md"));
  EXPECT_EQ(json::parse(imutk::read_file(dir / "d" / "results.json")).at("confidence"), 0.9);
  // Without -o the report goes to reports/<slug of the manifest's name>/ below the working directory.
  const auto r = test::run_command("cd " + dir.path().string() + " && " + placement_compare() +
                                   " d/data/placements.json -q --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "reports" / "synthetic-placement-study-imutk-demo" / "results.json"));
}

// An unusable report folder is refused before any work: nothing is generated, read or simulated first.
TEST(PlacementCompare, UnusableReportFolderRefusedBeforeAnyWork) {
  test::TempDir dir;
  imutk::write_file_atomically(dir / "a-file", "x");
  for (const auto& out : {dir / "a-file", dir / "a-file" / "below"}) {
    SCOPED_TRACE(out.string());
    const auto r = test::run_command(placement_compare() + " --demo -q --simulate" + thesis_robot() + "-o " + out.string());
    EXPECT_EQ(r.exit_code, 4) << r.err;
    EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  }
  EXPECT_EQ(imutk::read_file(dir / "a-file"), "x");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

// --simulate simulates the user's robot with the study's own gyro: without them it is a usage error saying what to
// give; given, the report's first paragraph names both (here from another working folder).
TEST(PlacementCompare, SimulateNeedsThePlantAndTheGyroNoiseAndNamesThem) {
  test::TempDir dir;
  const std::string command = "cd " + dir.path().string() + " && " + placement_compare() + " --demo -q --simulate ";
  const auto no_plant = test::run_command(command + "--sim-gyro-noise N=0.02 -o out");
  EXPECT_EQ(no_plant.exit_code, 2);
  EXPECT_NE(no_plant.err.find("--simulate needs the robot it simulates: give --sim-plant FILE"), std::string::npos)
      << no_plant.err;
  const std::string plant = (std::filesystem::current_path() / "data" / "plants" / "thesis-text.json").string();
  const auto no_gyro = test::run_command(command + "--sim-plant " + plant + " -o out");
  EXPECT_EQ(no_gyro.exit_code, 2);
  EXPECT_NE(no_gyro.err.find("--simulate needs the study's own gyro noise"), std::string::npos) << no_gyro.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const auto r = test::run_command(command + "--format md,json --sim-runs 2 --sim-duration 0.5 --sim-plant " + plant +
                                   " --sim-gyro-noise N=0.0208,B=0.004 -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  EXPECT_EQ(results.at("balance_prediction").at("plant").at("name"), "thesis-text");
  EXPECT_EQ(results.at("balance_prediction").at("monte_carlo").at("gyro").at("N_deg_per_sqrt_s"), 0.0208);
  const std::string md = imutk::read_file(dir / "out" / "report.md");
  const auto first = md.find("## Recommendation");
  ASSERT_NE(first, std::string::npos);
  const std::string opening = md.substr(first, 600);
  EXPECT_NE(opening.find("Balance predicted on the plant thesis-text"), std::string::npos) << opening;
  EXPECT_NE(opening.find("N 0.0208 deg/sqrt(s), B 0.004 deg/s, K 0 deg/s/sqrt(s) (given explicitly)"),
            std::string::npos) << opening;
}

// --simulate's values and its plant are checked before the demo set is written and the study analysed: nothing
// is written (the report folder is not even made).
TEST(PlacementCompare, BadSimulationOptionsRefusedBeforeAnyWork) {
  test::TempDir dir;
  const std::string out = (dir / "out").string();
  for (const auto& [options, message] :
       {std::pair{"--sim-rate nan", "--sim-rate: 'nan' is not a positive number of Hz"},
        {"--sim-duration nan", "--sim-duration must be a finite number"},
        {"--sim-rate inf", "--sim-rate"},
        {"--sim-rate 50,1000", "--sim-rate: give one rate, or one per controller"},
        {"--sim-controller thesis,lqq", "lqq"},
        {"--sim-gyro-noise N=-1", "gyro noise: N must be >= 0"},
        {"--sim-gyro-noise nofit.json", "gyro noise: no noise-fit file nofit.json"},
        {"--map-grid 20y20", "--map-grid: expected COLUMNSxROWS"},
        {"--sim-plant no-such-plant.json", "--simulate: no plant file no-such-plant.json"},
        {"--sim-plant .", "--simulate: no plant file ."}}) {
    SCOPED_TRACE(options);
    const std::string given = options;
    const auto r = test::run_command(placement_compare() + " --demo -q --simulate" +
                                     thesis_robot(given.find("--sim-plant") == std::string::npos,
                                                  given.find("--sim-gyro-noise") == std::string::npos) +
                                     " --map " + options + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  imutk::write_file_atomically(dir / "plant.json", R"({"name": "unfinished")");
  const auto r = test::run_command(placement_compare() + " --demo -q --simulate" + thesis_robot(false) +
                                   "--sim-plant " + (dir / "plant.json").string() + " -o " + out);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("plant.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PlacementCompare, BadManifestsNameTheEntry) {
  test::TempDir dir;
  {
    std::ofstream(dir / "a.csv") << "t,angle\n0,1\n0.01,2\n0.02,1\n0.03,2\n0.04,1\n0.05,2\n0.06,1\n0.07,2\n"
                                    "0.08,1\n0.09,2\n0.10,1\n0.11,2\n0.12,1\n0.13,2\n0.14,1\n0.15,2\n0.16,1\n";
  }
  const auto run = [&](const std::string& manifest) {
    std::ofstream(dir / "m.json") << manifest;
    return test::run_command(placement_compare() + " " + (dir / "m.json").string() + " -q -o " +
                             (dir / "out").string());
  };
  const std::string good_recording = R"({"file": "a.csv", "time_column": "t", "value_column": "angle"})";
  auto r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
               "]}]}");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("'groups[0].recordings' has 1 recording(s)"), std::string::npos) << r.err;
  r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
          R"(, {"file": "missing.csv", "value_column": "angle"}]}]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("groups[0].recordings[1].file: no such file"), std::string::npos) << r.err;
  r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
          R"(, {"file": "a.csv", "value_column": "angle", "scale": 2}]}]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("unknown key \'groups[0].recordings[1].scale\'"), std::string::npos) << r.err;
  r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
          R"(, {"file": "a.csv", "time_column": "t", "value_column": "tilt"}]}]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("groups[0].recordings[1].value_column: "), std::string::npos) << r.err;
  r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
          R"(, {"file": "a.csv", "time_column": "time", "value_column": "angle"}]}]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("groups[0].recordings[1].time_column: "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.json"));
  // No manifest file: an I/O error; no arguments or both a manifest and --demo: usage.
  EXPECT_EQ(test::run_command(placement_compare() + " " + (dir / "absent.json").string()).exit_code, 4);
  EXPECT_EQ(test::run_command(placement_compare()).exit_code, 2);
  EXPECT_EQ(test::run_command(placement_compare() + " m.json --demo").exit_code, 2);
  EXPECT_EQ(test::run_command(placement_compare() + " --demo --format pdf -o " + (dir / "x").string()).exit_code, 2);
}

namespace study {

using imutk::test::TempDir;

// A recording: a slow sinusoid of the given amplitude plus deterministic pseudo-noise, 400 samples at 100 Hz,
// columns t,angle; an optional spike of `spike` added at sample `spike_at`.
void write_recording(const std::filesystem::path& path, double amplitude, double mean, unsigned seed,
                     double spike = 0.0, std::size_t spike_at = 0) {
  std::ofstream out(path);
  out << "t,angle\n";
  std::uint64_t state = 0x9E3779B97F4A7C15ull * (seed + 1);
  for (std::size_t i = 0; i < 400; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double noise = (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5) * 0.2 * amplitude;
    const double t = 0.01 * static_cast<double>(i);
    double value = mean + amplitude * std::sin(2.0 * 3.14159265358979 * 1.3 * t + seed) + noise;
    if (spike != 0.0 && i == spike_at) value += spike;
    out << t << "," << value << "\n";
  }
}

std::string numbered(const char* stem, unsigned k) {
  std::string name(stem);
  name.append(std::to_string(k)).append(".csv");
  return name;
}

std::string recordings_json(const std::vector<std::string>& files) {
  std::string out;
  for (const auto& f : files)
    out += (out.empty() ? "" : ", ") + std::string(R"({"file": ")") + f + R"(", "time_column": "t", "value_column": "angle"})";
  return "[" + out + "]";
}

imutk::test::CommandResult run(const TempDir& dir, const std::string& manifest, const std::string& extra = "") {
  std::ofstream(dir / "m.json") << manifest;
  return imutk::test::run_command(placement_compare() + " " + (dir / "m.json").string() + " -q -o " +
                                  (dir / "out").string() + " " + extra);
}

std::string lower(std::string text) {
  for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Nothing in a report on another study may speak of the founding study, its tables or its motor.
void expect_no_thesis_words(const std::string& text) {
  const std::string l = lower(text);
  for (const char* word : {"thesis", "table 4.1", "motor", "six recordings", "figure 4.2"})
    EXPECT_EQ(l.find(word), std::string::npos) << word;
}

TEST(PlacementStudy, TwoPlacementsThreeRecordingsNoConditions) {
  TempDir dir;
  std::vector<std::string> left, right;
  for (unsigned k = 0; k < 3; ++k) {
    write_recording(dir / ("left" + std::to_string(k) + ".csv"), 1.0 + 0.05 * k, 2.0, k);
    write_recording(dir / ("right" + std::to_string(k) + ".csv"), 0.4 + 0.02 * k, 2.1, 10 + k);
    left.push_back("left" + std::to_string(k) + ".csv");
    right.push_back("right" + std::to_string(k) + ".csv");
  }
  const auto r = run(dir, R"({"name": "Drone arm IMU", "signal": {"name": "rate", "units": "deg/s"}, "groups": [
      {"placement": "arm", "position": [0.12, 0.0, 0.01], "description": "on the arm", "recordings": )" +
                              recordings_json(left) + R"(},
      {"placement": "hub", "position": [0.0, 0.0, 0.02], "recordings": )" + recordings_json(right) + "}]}");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // nothing to migrate
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  const auto& across = results.at("tests").at("across_placements");
  ASSERT_EQ(across.size(), 1u);
  EXPECT_TRUE(across[0].at("at").empty());
  EXPECT_EQ(across[0].at("groups"), json::array({"arm", "hub"}));
  EXPECT_LT(across[0].at("primary").at("p").get<double>(), 0.05);
  EXPECT_TRUE(results.at("tests").at("paired").empty());
  EXPECT_EQ(results.at("groups")[0].at("position_m"), json::array({0.12, 0.0, 0.01}));
  EXPECT_TRUE(results.at("groups")[1].at("quality").empty());
  const auto& recommendation = results.at("recommendation");
  ASSERT_EQ(recommendation.size(), 1u);
  EXPECT_EQ(recommendation[0].at("best"), "hub");
  EXPECT_GT(recommendation[0].at("candidates")[0].at("probability_best").get<double>(), 0.9);
  const std::string md = imutk::read_file(dir / "out" / "report.md");
  // The report opens with the answer and counts what was there.
  EXPECT_LT(md.find("## Recommendation"), md.find("## Study design"));
  EXPECT_NE(md.find("Best placement: hub"), std::string::npos) << md.substr(0, 2000);
  EXPECT_NE(md.find("6 recordings analysed (3 per group)"), std::string::npos);
  EXPECT_NE(md.find("The manifest names no conditions"), std::string::npos);
  EXPECT_EQ(md.find("published"), std::string::npos);  // no published figures, no published columns or captions
  expect_no_thesis_words(md);
  expect_no_thesis_words(imutk::read_file(dir / "out" / "report.html"));
  for (const char* figure : {"time_series", "std_per_group", "oadev_per_group"})
    for (const char* extension : {".svg", ".png"})
      EXPECT_TRUE(std::filesystem::exists(dir / "out" / "figures" / (std::string(figure) + extension))) << figure;
}

TEST(PlacementStudy, ThreeLevelConditionComparedAtEachLevelAndPairedPerPlacement) {
  TempDir dir;
  std::string groups;
  const char* mounts[] = {"foam", "tape", "screw"};
  const double damping[] = {0.3, 0.6, 1.0};
  unsigned seed = 0;
  for (const char* placement : {"P", "Q"})
    for (int m = 0; m < 3; ++m) {
      std::vector<std::string> files;
      for (int k = 0; k < 3; ++k) {
        const std::string file = std::string(placement) + mounts[m] + std::to_string(k) + ".csv";
        write_recording(dir / file, damping[m] * (placement[0] == 'P' ? 1.0 : 0.7) * (1.0 + 0.04 * k), 0.0, seed++);
        files.push_back(file);
      }
      groups += std::string(groups.empty() ? "" : ", ") + R"({"placement": ")" + placement +
                R"(", "conditions": {"mount": ")" + mounts[m] + R"(", "temperature": 25}, "recordings": )" +
                recordings_json(files) + "}";
    }
  const auto r = run(dir, R"({"name": "Mount study", "groups": [)" + groups + "]}");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  const auto& across = results.at("tests").at("across_placements");
  ASSERT_EQ(across.size(), 3u);  // P vs Q at each mount
  EXPECT_EQ(across[1].at("at").at("mount"), "tape");
  EXPECT_EQ(across[1].at("at").at("temperature"), "25");
  EXPECT_EQ(across[1].at("groups"), json::array({"P (mount tape)", "Q (mount tape)"}));
  // The three mounts pairwise at each placement (temperature has one level: nothing to pair); Holm within each.
  const auto& paired = results.at("tests").at("paired");
  ASSERT_EQ(paired.size(), 6u);
  for (const auto& p : paired) {
    EXPECT_EQ(p.at("factor"), "mount");
    EXPECT_GE(p.at("std").at("p_holm").get<double>(), p.at("std").at("p").get<double>());
  }
  EXPECT_EQ(paired[0].at("level_a"), "foam");
  EXPECT_EQ(paired[0].at("level_b"), "tape");
  EXPECT_LT(paired[1].at("std").at("std_ratio").get<double>(), 0.5);  // foam vs screw: 0.3 / 1.0
  EXPECT_EQ(results.at("design").at("factors")[0].at("levels"), json::array({"foam", "tape", "screw"}));
  EXPECT_EQ(results.at("recommendation").size(), 3u);
  EXPECT_EQ(results.at("recommendation")[0].at("best"), "Q");
  expect_no_thesis_words(imutk::read_file(dir / "out" / "report.md"));
}

TEST(PlacementStudy, BadDesignsNameTheManifestEntry) {
  TempDir dir;
  for (unsigned k = 0; k < 4; ++k) write_recording(dir / numbered("r", k), 1.0, 0.0, k);
  const std::string two = recordings_json({"r0.csv", "r1.csv"}), other = recordings_json({"r2.csv", "r3.csv"});
  // A paired comparison named on a condition with one level.
  auto r = run(dir, R"({"name": "x", "paired": ["mount"], "groups": [
      {"placement": "A", "conditions": {"mount": "foam"}, "recordings": )" + two + R"(},
      {"placement": "B", "conditions": {"mount": "foam"}, "recordings": )" + other + "}]}");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("'paired' names \"mount\", which has one level (\"foam\")"), std::string::npos) << r.err;
  // A position that is not [x, y, z].
  r = run(dir, R"({"name": "x", "groups": [{"placement": "A", "recordings": )" + two + R"(},
      {"placement": "B", "position": [0.1, 0.2], "recordings": )" + other + "}]}");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("'groups[1].position' must be [x, y, z] in metres (three numbers), not 2 values"),
            std::string::npos)
      << r.err;
  // A group of one recording.
  r = run(dir, R"({"name": "x", "groups": [{"placement": "A", "recordings": )" + two + R"(},
      {"placement": "B", "recordings": )" + recordings_json({"r2.csv"}) + "}]}");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("'groups[1].recordings' has 1 recording(s)"), std::string::npos) << r.err;
  // Groups naming different conditions, and one group only.
  r = run(dir, R"({"name": "x", "groups": [{"placement": "A", "conditions": {"mount": "foam"}, "recordings": )" + two +
                   R"(}, {"placement": "B", "recordings": )" + other + "}]}");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("'groups[1]' does not name the condition \"mount\""), std::string::npos) << r.err;
  r = run(dir, R"({"name": "x", "groups": [{"placement": "A", "recordings": )" + two + "}]}");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("groups: has one group"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.json"));
}

TEST(PlacementStudy, SpikeFlaggedWithItsSampleAndExcludedWithItsReason) {
  TempDir dir;
  for (unsigned k = 0; k < 6; ++k)
    write_recording(dir / numbered("r", k), k < 3 ? 1.0 : 0.5, 0.0, k, k == 1 ? -17.0 : 0.0, 123);
  const std::string manifest = R"({"name": "x", "groups": [{"placement": "A", "recordings": )" +
                               recordings_json({"r0.csv", "r1.csv", "r2.csv"}) + R"(},
      {"placement": "B", "recordings": )" + recordings_json({"r3.csv", "r4.csv", "r5.csv"}) + "}]}";
  auto r = run(dir, manifest);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  const auto& quality = results.at("groups")[0].at("quality");
  // The spike, at its sample; and, since it inflates that recording's std, the leave-one-out outlier flag.
  ASSERT_EQ(quality.size(), 2u) << quality.dump();
  EXPECT_EQ(quality[0].at("entry"), "groups[0].recordings[1]");
  EXPECT_EQ(quality[0].at("issue"), "spike");
  EXPECT_EQ(quality[0].at("samples"), json::array({123}));
  EXPECT_EQ(quality[1].at("entry"), "groups[0].recordings[1]");
  EXPECT_EQ(quality[1].at("issue"), "outlier recording");
  EXPECT_TRUE(results.at("groups")[1].at("quality").empty());
  r = run(dir, manifest, "--exclude 'groups[0].recordings[1]=spike of -17 at sample 123'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  EXPECT_EQ(results.at("groups")[0].at("recordings").size(), 2u);
  EXPECT_EQ(results.at("groups")[0].at("excluded")[0].at("reason"), "spike of -17 at sample 123");
  EXPECT_NE(imutk::read_file(dir / "out" / "report.md").find("spike of -17 at sample 123"), std::string::npos);
  r = run(dir, manifest, "--exclude groups[0].recordings[1] --exclude r0.csv:angle");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("leaves groups[0] (A) with 1 recording(s)"), std::string::npos) << r.err;
}

// Real recordings with no conditions at all: six 60 s cuts of the EPFL gyro log as two "placements".
TEST(PlacementStudy, RealGyroLogCutsRunWithoutConditions) {
  IMUTK_REQUIRE_SHARED(log, "real/epfl_gyro_100hz.csv");
  TempDir dir;
  std::ifstream in(log);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> files;
  for (int cut = 0; cut < 6; ++cut) {
    const std::string file = "cut" + std::to_string(cut) + ".csv";
    std::ofstream out(dir / file);
    out << header << "\n";
    for (int i = 0; i < 6000 && std::getline(in, line); ++i) out << line << "\n";
    files.push_back(file);
  }
  std::string recordings[2];
  for (int g = 0; g < 2; ++g) {
    std::string list;
    for (int k = 0; k < 3; ++k)
      list += std::string(list.empty() ? "" : ", ") + R"({"file": ")" + files[3 * g + k] +
              R"(", "time_column": "time", "value_column": "gx"})";
    recordings[g] = "[" + list + "]";
  }
  const auto r = run(dir, R"({"name": "Gyro log cuts", "signal": {"name": "gx", "units": "rad/s"}, "groups": [
      {"placement": "first half", "recordings": )" + recordings[0] + R"(},
      {"placement": "second half", "recordings": )" + recordings[1] + "}]}");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  EXPECT_EQ(results.at("tests").at("across_placements").size(), 1u);
  EXPECT_EQ(results.at("recommendation").size(), 1u);
  expect_no_thesis_words(imutk::read_file(dir / "out" / "report.md"));
  expect_no_thesis_words(imutk::read_file(dir / "out" / "report.html"));
}

// --criterion balance: the recommendation on the simulated balance. A placement whose noise is ten times the
// others' falls in the simulation and is recommended against.
TEST(BalanceCriterion, ThePlacementWithMuchLargerNoiseIsRecommendedAgainst) {
  TempDir dir;
  std::string groups;
  const std::pair<const char*, double> placements[] = {{"base", 0.3}, {"mast", 0.35}, {"arm", 4.0}};
  unsigned seed = 0;
  for (const auto& [name, amplitude] : placements) {
    std::vector<std::string> files;
    for (int k = 0; k < 3; ++k) {
      const std::string file = std::string(name) + std::to_string(k) + ".csv";
      write_recording(dir / file, amplitude * (1.0 + 0.03 * k), 45.0, seed++);
      files.push_back(file);
    }
    groups += std::string(groups.empty() ? "" : ", ") + R"({"placement": ")" + name + R"(", "recordings": )" +
              recordings_json(files) + "}";
  }
  const std::string manifest = R"({"name": "Balance study", "signal": {"name": "tilt", "units": "deg"}, "groups": [)" +
                               groups + "]}";
  // The study's own robot (the default parameters under its own name) and gyro.
  imutk::write_file_atomically(dir / "robot.json", R"({"name": "pan-tilt rig", "description": "a test robot"})");
  const auto r = run(dir, manifest, "--simulate --criterion balance --sim-controller lqr --sim-runs 12 --sim-plant " +
                                    (dir / "robot.json").string() + " --sim-gyro-noise N=0.02 "
                                    "--sim-duration 3 --format md,json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  const auto& recommendation = results.at("recommendation");
  ASSERT_EQ(recommendation.size(), 1u);
  EXPECT_EQ(recommendation[0].at("criterion_key"), "balance");
  const auto& candidates = recommendation[0].at("candidates");
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_NE(recommendation[0].at("best"), "arm");
  EXPECT_EQ(candidates[2].at("group"), "arm");
  EXPECT_EQ(candidates[2].at("probability_best").get<double>(), 0.0);
  const auto& tied = recommendation[0].at("indistinguishable_from_best");
  EXPECT_EQ(std::find(tied.begin(), tied.end(), "arm"), tied.end());
  // The numbers behind the ranking travel in results.json.
  const auto& arm = candidates[2].at("measures");
  EXPECT_EQ(arm.at("runs"), 12);
  EXPECT_LT(arm.at("success_rate").get<double>(), candidates[0].at("measures").at("success_rate").get<double>());
  const std::string md = imutk::read_file(dir / "out" / "report.md");
  EXPECT_NE(md.find("on the predicted balance (lqr controller at 50 Hz, 1 sample of delay, 12 simulated runs of 3 s)"),
            std::string::npos)
      << md.substr(0, 2000);
  EXPECT_NE(md.find("paired bootstrap resamples"), std::string::npos);
  expect_no_thesis_words(md.substr(0, md.find("## Predicted balance performance")));
}

TEST(BalanceCriterion, WithoutSimulateItIsAUsageErrorThatSaysWhy) {
  TempDir dir;
  for (unsigned k = 0; k < 4; ++k) write_recording(dir / numbered("r", k), 1.0, 0.0, k);
  const auto r = run(dir, R"({"name": "s", "groups": [{"placement": "a", "recordings": )" +
                              recordings_json({"r0.csv", "r1.csv"}) + R"(}, {"placement": "b", "recordings": )" +
                              recordings_json({"r2.csv", "r3.csv"}) + "}]}",
                     "--criterion balance");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--criterion balance ranks the placements by the balance simulation: add --simulate"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // The simulation reads the std as an angle noise in degrees: a gyro study in rad/s is refused, saying so.
  const auto gyro = run(dir, R"({"name": "s", "signal": {"name": "gx", "units": "rad/s"}, "groups": [{"placement": "a", "recordings": )" +
                                 recordings_json({"r0.csv", "r1.csv"}) + R"(}, {"placement": "b", "recordings": )" +
                                 recordings_json({"r2.csv", "r3.csv"}) + "}]}",
                        "--simulate --sim-runs 2 --sim-duration 1" + thesis_robot());
  EXPECT_EQ(gyro.exit_code, 2);
  EXPECT_NE(gyro.err.find("this study's signal is in rad/s"), std::string::npos) << gyro.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(BalanceCriterion, ThesisManifestGetsARecommendationThatStatesTheSimulation) {
  IMUTK_REQUIRE_SHARED(manifest, "thesis/placements.json");
  TempDir dir;
  const auto r = imutk::test::run_command(placement_compare() + " " + manifest.string() + " -q -o " +
                                          (dir / "out").string() + " --format md,json --simulate --criterion balance "
                                          "--sim-runs 4 --sim-duration 2" + thesis_robot());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(imutk::read_file(dir / "out" / "results.json"));
  ASSERT_EQ(results.at("recommendation").size(), 1u);
  const auto& recommendation = results.at("recommendation")[0];
  EXPECT_EQ(recommendation.at("criterion_key"), "balance");
  EXPECT_EQ(recommendation.at("candidates").size(), 5u);  // the motor-enabled placements
  double total = 0.0;
  for (const auto& c : recommendation.at("candidates")) total += c.at("probability_best").get<double>();
  EXPECT_NEAR(total, 1.0, 1e-9);
  const std::string md = imutk::read_file(dir / "out" / "report.md");
  EXPECT_NE(md.find("Best placement at motor = enabled: " + recommendation.at("best").get<std::string>() +
                    ", on the predicted balance (thesis controller at 50 Hz, 1 sample of delay, 4 simulated runs of 2 s)"),
            std::string::npos)
      << md.substr(0, 2000);
}

// Every figure of placement-compare, allan-variance and balance-sim: no legend box covers a data mark.
TEST(Figures, LegendsCoverNoDataInAnyCommandsFigures) {
  TempDir dir;
  ASSERT_EQ(imutk::test::run_command(placement_compare() + " --demo -q --format md -o " + (dir / "demo").string() +
                                     " --simulate --sim-runs 2 --sim-duration 1" + thesis_robot())
                .exit_code,
            0);
  ASSERT_EQ(imutk::test::run_command((imutk::test::binary_dir() / "imu-synth").string() +
                                     " --preset mpu6050-6axis --duration 10min --rate 50 -q -o " +
                                     (dir / "six.csv").string())
                .exit_code,
            0);
  const auto av = imutk::test::run_command((imutk::test::binary_dir() / "allan-variance").string() + " " +
                                           (dir / "six.csv").string() + " --fit -q --plot " +
                                           (dir / "six.svg").string());
  ASSERT_EQ(av.exit_code, 0) << av.err;
  int with_legends = 0;
  for (const auto& path : {dir / "demo" / "figures" / "std_per_group.svg", dir / "demo" / "figures" / "oadev_per_group.svg",
                           dir / "demo" / "figures" / "time_series.svg",
                           dir / "demo" / "figures" / "balance-prediction.svg", dir / "six.svg"}) {
    SCOPED_TRACE(path.string());
    const auto check = imutk::test::check_legends(imutk::read_file(path));
    with_legends += check.legends > 0;
    EXPECT_TRUE(check.overlaps.empty()) << check.overlaps.front();
    if (check.legends > 0) {
      EXPECT_GT(check.data_elements, 0);
    }
  }
  EXPECT_GE(with_legends, 3);
}

}  // namespace study

}  // namespace
