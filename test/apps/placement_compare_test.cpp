// The placement-compare command: Table 4.1 from the thesis's own data, the demo data set, outputs, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "imutk/core/atomic_file.hpp"
#include "shared_data.hpp"

namespace {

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
  EXPECT_NE(r.err.find("groups[0].recordings: has 1 recording(s)"), std::string::npos) << r.err;
  r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
          R"(, {"file": "missing.csv", "value_column": "angle"}]}]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("groups[0].recordings[1].file: no such file"), std::string::npos) << r.err;
  r = run(R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [)" + good_recording +
          R"(, {"file": "a.csv", "value_column": "angle", "scale": 2}]}]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("groups[0].recordings[1].scale: unknown key"), std::string::npos) << r.err;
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

}  // namespace
