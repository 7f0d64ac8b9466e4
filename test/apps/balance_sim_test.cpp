// The balance-sim command: JSON per placement from a noise fit and placement results, the table with its
// explanation, the plot, and the exit codes for bad options and bad input.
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

std::string balance_sim() { return (test::binary_dir() / "balance-sim").string(); }
std::string plant() { return (test::project_root() / "data/plants/thesis-text.json").string(); }

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

constexpr const char* fit_json = R"json({"results": [
 {"channel": "gx", "units": "deg/s", "noise": {"fit": {
   "N": {"value": 0.005, "sigma": 0.0001, "units": "deg/s*sqrt(s)"},
   "B": {"value": 0.004, "sigma": 0.0004, "units": "deg/s"},
   "K": {"value": 0.0005, "sigma": 0.0001, "units": "deg/s/sqrt(s)"}}}}]})json";

constexpr const char* placements_json = R"json({"groups": [
 {"position": "A", "motor": "enabled", "label": "outer corner", "pooled_std": 0.9, "pooled_std_ci": [0.8, 1.0]},
 {"position": "E", "motor": "enabled", "label": "near the motor", "pooled_std": 0.4, "pooled_std_ci": [0.35, 0.45]}]})json";

TEST(BalanceSim, JsonPerPlacementWithPlantControllerAndPlot) {
  test::TempDir dir;
  write(dir / "fit.json", fit_json);
  write(dir / "results.json", placements_json);
  const auto r = test::run_command(balance_sim() + " --plant " + plant() + " --controller thesis --noise " +
                                   (dir / "fit.json").string() + " --placements " + (dir / "results.json").string() +
                                   " --runs 6 --duration 3 --seed 5 --format json -q -o " +
                                   (dir / "out.json").string() + " --plot " + (dir / "plot.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(imutk::read_file(dir / "out.json"));
  EXPECT_EQ(j.at("schema_version"), 2);  // version 1 (no key) gave each group's motor state in "motor"
  ASSERT_EQ(j.at("groups").size(), 2u);
  const json& a = j.at("groups").at(0);
  EXPECT_EQ(a.at("position"), "A");
  EXPECT_EQ(a.at("runs"), 6);
  EXPECT_DOUBLE_EQ(a.at("accel_angle_std_deg").get<double>(), 0.9);
  for (const char* key : {"success_rate", "success_ci", "time_to_fall", "rms_angle_deg", "peak_angle_deg",
                          "rms_current_a", "peak_wheel_rpm", "saturation_fraction"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_LE(a.at("success_rate").get<double>(), 0.5);  // the thesis loop does not hold the cube up
  EXPECT_DOUBLE_EQ(j.at("monte_carlo").at("gyro").at("N_deg_per_sqrt_s").get<double>(), 0.005);
  EXPECT_EQ(j.at("controller").at("kind"), "thesis");
  EXPECT_DOUBLE_EQ(j.at("controller").at("kp_v_per_deg").get<double>(), 2.8);
  EXPECT_EQ(j.at("plant").at("gear").at("ratio"), 10.0);
  EXPECT_FALSE(j.at("analysis").at("stable").get<bool>());
  EXPECT_TRUE(j.at("comparison").contains("success_rate_difference_ci"));
  const std::string svg = imutk::read_file(dir / "plot.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST(BalanceSim, TableExplainsWhyTheThesisLoopFalls) {
  const auto r = test::run_command(balance_sim() + " --plant " + plant() + " --runs 2 --duration 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("E (motor disabled)"), std::string::npos);  // Table 4.1 groups by default
  EXPECT_NE(r.out.find("UNSTABLE"), std::string::npos);
  EXPECT_NE(r.out.find("shutdown current"), std::string::npos);
  EXPECT_NE(r.out.find("CVODE:"), std::string::npos);
}

// --imu-position: at the pivot the accelerometer reads the true tilt, so the prediction equals the one without
// kinematics; far from it (0.5 m up, 0.2 m aside) the lever arm's tilt error changes what the LQR loop achieves.
TEST(BalanceSim, ImuPositionPutsTheAccelerometerOnTheLeverArm) {
  const std::string base = balance_sim() + " --plant " + plant() + " --controller lqr --rate 1000 --runs 6 "
                           "--duration 1 --format json -q";
  const auto plain = test::run_command(base), pivot = test::run_command(base + " --imu-position 0,0"),
             far = test::run_command(base + " --imu-position 0.2,0.5");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(pivot.exit_code, 0) << pivot.err;
  ASSERT_EQ(far.exit_code, 0) << far.err;
  const json a = json::parse(plain.out).at("groups"), b = json::parse(pivot.out).at("groups"),
             c = json::parse(far.out).at("groups");
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t g = 0; g < a.size(); ++g) {
    EXPECT_FALSE(a[g].contains("lever_arm_m"));
    EXPECT_EQ(b[g].at("lever_arm_m"), json::array({0.0, 0.0}));
    EXPECT_EQ(c[g].at("lever_arm_m"), json::array({0.2, 0.5}));
    // atan2 of the pivot's specific force is the tilt to rounding.
    EXPECT_NEAR(a[g].at("rms_angle_deg").get<double>(), b[g].at("rms_angle_deg").get<double>(),
                1e-9 * a[g].at("rms_angle_deg").get<double>()) << g;
    EXPECT_EQ(a[g].at("success_rate"), b[g].at("success_rate")) << g;
    differs = differs || std::abs(a[g].at("rms_angle_deg").get<double>() - c[g].at("rms_angle_deg").get<double>()) >
                             0.01 * a[g].at("rms_angle_deg").get<double>();
  }
  EXPECT_TRUE(differs);
  const auto table = test::run_command(balance_sim() + " --plant " + plant() + " --controller lqr --rate 1000 --runs 2 "
                                       "--duration 0.5 --imu-position 0.05,0.1 -q");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("IMU at x 0.05 m, y 0.1 m from the pivot"), std::string::npos) << table.out;
  for (const char* bad : {" --imu-position 0.1", " --imu-position a,b", " --imu-position 0.1,0.2,0.3"})
    EXPECT_EQ(test::run_command(base + bad).exit_code, 2) << bad;
}

TEST(BalanceSim, ExitCodes) {
  test::TempDir dir;
  EXPECT_EQ(test::run_command(balance_sim() + " --plant " + plant() + " --controller bang -q").exit_code, 2);
  EXPECT_EQ(test::run_command(balance_sim() + " --controller lqr -q").exit_code, 2);
  write(dir / "bad.json", "{\"gear\": {\"ratio\": -3}}");
  const auto bad = test::run_command(balance_sim() + " --plant " + (dir / "bad.json").string() + " --runs 1 -q");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_NE(bad.err.find("gear.ratio"), std::string::npos);
  write(dir / "fit.json", "{\"results\": [");
  EXPECT_EQ(test::run_command(balance_sim() + " --plant " + plant() + " --noise " + (dir / "fit.json").string() +
                              " --runs 1 -q")
                .exit_code,
            3);
}

}  // namespace

namespace {

// placement-compare --simulate (the additive section built with imutk::sim::predict_balance).
TEST(PlacementCompareSimulate, AddsPredictedBalanceSection) {
  IMUTK_REQUIRE_SHARED(manifest, "thesis/placements.json");
  test::TempDir dir;
  const auto r = test::run_command((test::binary_dir() / "placement-compare").string() + " " + manifest.string() +
                                   " -o " + (dir / "report").string() +
                                   " --simulate --sim-runs 3 --sim-duration 2 --format md,json -q --sim-plant "
                                   "data/plants/thesis-text.json --sim-gyro-noise N=0.00905,B=0.00395,K=0.014");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = imutk::read_file(dir / "report" / "report.md");
  EXPECT_NE(md.find("## Predicted balance performance"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "figures" / "balance-prediction.svg"));
  const json j = json::parse(imutk::read_file(dir / "report" / "results.json"));
  const json& groups = j.at("balance_prediction").at("groups");
  ASSERT_EQ(groups.size(), 6u);
  EXPECT_EQ(groups.at(0).at("runs"), 3);
  // balance-sim's defaults: the thesis controller at 50 Hz.
  EXPECT_EQ(j.at("balance_prediction").at("controller").at("kind"), "thesis");
  EXPECT_NE(md.find("the thesis controller at 50 Hz with a computation delay of 1 sample)"), std::string::npos);
  EXPECT_NE(md.find("3 runs of 2 s per group"), std::string::npos);  // the runs asked for, stated
}

}  // namespace
