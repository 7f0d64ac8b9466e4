// The qr-tune command: its three modes, its outputs and its errors, and (when imu-synth and allan-variance are
// built) the whole pipeline from a synthetic log with known noise to the constants.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../kalman/scenario.hpp"
#include "imutk/core/atomic_file.hpp"
#include "shared_data.hpp"
#include "svg_legend.hpp"

namespace {

using nlohmann::json;
namespace test = imutk::test;

std::string qr_tune() { return (test::binary_dir() / "qr-tune").string(); }

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

constexpr const char* fit_json = R"json({"results": [
 {"channel": "gx", "units": "deg/s", "noise": {"fit": {
   "N": {"value": 0.005, "sigma": 0.0001, "units": "deg/s*sqrt(s)"},
   "B": {"value": 0.004, "sigma": 0.0004, "units": "deg/s"},
   "K": {"value": 0.0005, "sigma": 0.0001, "units": "deg/s/sqrt(s)"}}}},
 {"channel": "ay", "units": "g", "noise": {"fit": {"N": {"value": 0.0002, "sigma": 0.000002, "units": "g*sqrt(s)"}}}},
 {"channel": "az", "units": "g", "noise": {"fit": {"N": {"value": 0.0002, "sigma": 0.000002, "units": "g*sqrt(s)"}}}}
]})json";

TEST(QrTune, NoiseModeJsonAndHeader) {
  test::TempDir dir;
  write(dir / "fit.json", fit_json);
  const auto r = test::run_command(qr_tune() + " --noise " + (dir / "fit.json").string() +
                                   " --gyro-channel gx --angle-std 0.42 --rate 50 --format json --header " +
                                   (dir / "kalman_tuning.h").string() + " -o " + (dir / "out.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(imutk::read_file(dir / "out.json"));
  EXPECT_DOUBLE_EQ(j["Q_angle"].get<double>(), 2.5e-5);
  EXPECT_DOUBLE_EQ(j["Q_bias"].get<double>(), 2.5e-7);
  EXPECT_DOUBLE_EQ(j["R_measure"].get<double>(), 0.42 * 0.42);
  EXPECT_DOUBLE_EQ(j["dt"].get<double>(), 0.02);
  EXPECT_EQ(j["steady_state"]["gain"].size(), 2u);
  EXPECT_GT(j["steady_state"]["angle_std"].get<double>(), 0.0);
  EXPECT_GT(j["defaults_comparison"]["error_ratio"].get<double>(), 1.0);
  EXPECT_EQ(j["units"]["R_measure"], "deg^2");
  EXPECT_GE(j["derivation"].size(), 5u);
  const std::string header = imutk::read_file(dir / "kalman_tuning.h");
  for (const char* text : {"setQangle(KALMAN_Q_ANGLE)", "setQbias(KALMAN_Q_BIAS)", "setRmeasure(KALMAN_R_MEASURE)",
                           "Date: ", "fit.json channel gx", "#define KALMAN_R_MEASURE 0.1764f"})
    EXPECT_NE(header.find(text), std::string::npos) << text;
  // The header compiles as C.
  write(dir / "use.c", "#include \"kalman_tuning.h\"\nstatic const float q = KALMAN_Q_ANGLE;\nint main(void){return q > 0 ? 0 : 1;}\n");
  EXPECT_EQ(test::run_command("cc -Wall -Werror -c -o " + (dir / "use.o").string() + " " + (dir / "use.c").string())
                .exit_code, 0);

  // R_measure from the accelerometer fits: N sqrt(2 B) per axis through atan2.
  const auto a = test::run_command(qr_tune() + " --noise " + (dir / "fit.json").string() +
                                   " --gyro-channel gx --accel-channels ay,az --accel-bandwidth 260 --rate 50 --format json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const double axis = 0.0002 * std::sqrt(2.0 * 260.0);
  EXPECT_NEAR(json::parse(a.out)["R_measure"].get<double>(), std::pow(axis * 180.0 / M_PI, 2), 1e-9);
}

TEST(QrTune, PlacementsModeOneSetPerGroup) {
  test::TempDir dir;
  write(dir / "fit.json", fit_json);
  write(dir / "results.json", R"json({"groups": [
    {"position": "A", "motor": "enabled", "label": "outer corner", "pooled_std": 0.92, "pooled_std_ci": [0.8, 1.05]},
    {"position": "E", "motor": "disabled", "label": "near the motor", "pooled_std": 0.11}]})json");
  const auto r = test::run_command(qr_tune() + " --placements " + (dir / "results.json").string() + " --gyro-noise " +
                                   (dir / "fit.json").string() + " --gyro-channel gx --rate 50 --format json --header " +
                                   (dir / "h.h").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["groups"][0]["position"], "A");
  EXPECT_NEAR(j["groups"][0]["R_measure"].get<double>(), 0.92 * 0.92, 1e-12);
  EXPECT_NEAR(j["groups"][1]["R_measure"].get<double>(), 0.11 * 0.11, 1e-12);
  EXPECT_GT(j["groups"][0]["defaults_comparison"]["error_ratio"].get<double>(),
            j["groups"][1]["defaults_comparison"]["error_ratio"].get<double>());
  const std::string header = imutk::read_file(dir / "h.h");
  EXPECT_NE(header.find("KALMAN_A_APPLY(filter)"), std::string::npos);
  EXPECT_NE(header.find("KALMAN_E_MOTOR_DISABLED_R_MEASURE"), std::string::npos);
  // Without --gyro-channel a multi-channel fit is ambiguous.
  EXPECT_EQ(test::run_command(qr_tune() + " --placements " + (dir / "results.json").string() + " --gyro-noise " +
                              (dir / "fit.json").string() + " --rate 50").exit_code, 2);
}

// Finding of issue 14: a placement-compare results.json (groups named with their conditions, no separate motor)
// gave "placement E (motor disabled) () pooled_std", "// Placement E (motor disabled), motor : ..." and a blank
// motor column. The study here is placement-compare's own demo set (Table 4.1's levels).
TEST(QrTune, PlacementCompareResultsGiveEachGroupOneName) {
  test::TempDir dir;
  write(dir / "fit.json", fit_json);
  const auto study = test::run_command((test::binary_dir() / "placement-compare").string() + " --demo -q -o " +
                                       (dir / "study").string() + " --format json");
  ASSERT_EQ(study.exit_code, 0) << study.err;
  const std::string command = qr_tune() + " --placements " + (dir / "study" / "results.json").string() +
                              " --gyro-noise " + (dir / "fit.json").string() + " --gyro-channel gx --rate 50";
  const auto r = test::run_command(command + " --format json --header " + (dir / "h.h").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json groups = json::parse(r.out).at("groups");
  ASSERT_EQ(groups.size(), 6u);
  EXPECT_EQ(groups[0]["name"], "A");
  EXPECT_EQ(groups[5]["name"], "E (motor disabled)");
  EXPECT_EQ(groups[5]["position"], "E");
  EXPECT_EQ(groups[5]["conditions"], json({{"motor", "disabled"}}));  // schema 2: the motor is a condition
  EXPECT_FALSE(groups[5].contains("motor"));
  EXPECT_FALSE(groups[0].contains("conditions"));
  std::string source;
  for (const json& step : groups[5]["derivation"])
    if (step["quantity"] == "sigma_angle") source = step["expression"];
  EXPECT_EQ(source, "stationary accelerometer-angle std, placement E (motor disabled) pooled_std");
  const std::string header = imutk::read_file(dir / "h.h");
  EXPECT_NE(header.find("\n// Placement A: outer corner of the front face, next to the reaction wheel (pooled angle std "),
            std::string::npos) << header;
  EXPECT_NE(header.find("\n// Placement E (motor disabled): near the motor, inside, motor off (pooled angle std "),
            std::string::npos) << header;
  EXPECT_EQ(header.find("motor :"), std::string::npos) << header;  // the empty motor of the finding
  EXPECT_NE(header.find("#define KALMAN_E_MOTOR_DISABLED_APPLY(filter)"), std::string::npos);
  const auto table = test::run_command(command + " --format table");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_EQ(table.out.rfind("group   ", 0), 0u) << table.out;
  EXPECT_NE(table.out.find("\nE (motor disabled)  0."), std::string::npos) << table.out;
}

void write_replay_log(const std::filesystem::path& path, double sigma, double duration_s) {
  imutk::kalman::test::Scenario s;
  s.sigma_angle = sigma;
  s.duration_s = duration_s;
  s.bias = 0.0;
  const auto d = imutk::kalman::test::make_scenario(s);
  std::ofstream out(path);
  out << "time [s],gx [deg/s],angle [deg],truth [deg]\n";
  out.precision(17);
  for (std::size_t i = 0; i < d.gyro.size(); ++i)
    out << static_cast<double>(i) * d.dt << "," << d.gyro[i] << "," << d.accel_angle[i] << "," << d.truth[i] << "\n";
}

// Without --csv/--plot the replay writes <stem>-kalman.csv and .svg in the current folder: both are checked before
// the log is read, so a folder in the way of the figure leaves no CSV behind.
TEST(QrTune, DefaultReplayOutputsCheckedBeforeTheLogIsRead) {
  test::TempDir dir;
  write_replay_log(dir / "turn.csv", 0.3, 120.0);
  std::filesystem::create_directory(dir / "turn-kalman.svg");
  const auto r = test::run_command("cd " + test::shell_quote(dir.path()) + " && " + qr_tune() +
                                   " --replay turn.csv --gyro gx --angle angle");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("turn-kalman.svg"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "turn-kalman.csv"));
  std::filesystem::remove(dir / "turn-kalman.svg");
  const auto ok = test::run_command("cd " + test::shell_quote(dir.path()) + " && " + qr_tune() +
                                    " --replay turn.csv --gyro gx --angle angle");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "turn-kalman.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "turn-kalman.svg"));
}

TEST(QrTune, ReplayWritesCsvPlotAndErrorsMatchingTheSteadyState) {
  test::TempDir dir;
  write_replay_log(dir / "turn.csv", 0.42, 1800.0);
  const double q_angle = 0.005 * 0.005, q_bias = 5e-4 * 5e-4, r = 0.42 * 0.42;
  std::ostringstream command;
  command << qr_tune() << " --replay " << (dir / "turn.csv").string()
          << " --gyro gx --angle angle --truth truth --rate 50 --skip 300 --q-angle " << q_angle << " --q-bias "
          << q_bias << " --r-measure " << r << " --format json --csv " << (dir / "out.csv").string() << " --plot "
          << (dir / "out.svg").string();
  const auto run = test::run_command(command.str());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(run.out);
  const double rms = j["error"]["filtered"]["rms"].get<double>();
  const double predicted = j["steady_state"]["angle_std"].get<double>();
  EXPECT_NEAR(rms / predicted, 1.0, 0.15) << rms << " vs " << predicted;  // 25 minutes of a slow filter
  EXPECT_LT(rms, j["error"]["accel_only"]["rms"].get<double>() / 5.0);
  EXPECT_TRUE(j["consistency"]["nis_in_band"].get<bool>()) << j["consistency"].dump();
  const std::string csv = imutk::read_file(dir / "out.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time [s],filtered [deg],accel_only [deg],gyro_only [deg],bias [deg/s],truth [deg]");
  EXPECT_NE(imutk::read_file(dir / "out.svg").find("<svg"), std::string::npos);

  // --search from the defaults lowers the error.
  write_replay_log(dir / "short.csv", 0.42, 600.0);
  const auto searched = test::run_command(qr_tune() + " --replay " + (dir / "short.csv").string() +
                                          " --gyro gx --angle angle --truth truth --skip 120 --r-measure 0.1764 "
                                          "--search --csv none --plot none --format json");
  ASSERT_EQ(searched.exit_code, 0) << searched.err;
  const json s = json::parse(searched.out);
  EXPECT_LT(s["search"]["best_rms"].get<double>(), 0.5 * s["search"]["start_rms"].get<double>());
}

TEST(QrTune, BadInputsGetClearErrorsAndExitCodes) {
  test::TempDir dir;
  write(dir / "fit.json", fit_json);
  write_replay_log(dir / "turn.csv", 0.42, 60.0);
  const std::string fit = " --noise " + (dir / "fit.json").string() + " --gyro-channel gx --rate 50";
  const auto expect = [&](const std::string& args, int code, const std::string& message) {
    const auto r = test::run_command(qr_tune() + args);
    EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  };
  expect("", 2, "give one of --noise, --placements or --replay");
  expect(fit, 2, "--angle-std or --accel-channels");
  expect(fit + " --angle-std 0", 2, "--angle-std must be positive");  // a bad flag value is a usage error
  expect(fit + " --angle-std -0.4", 2, "--angle-std must be positive");
  expect(fit + " --angle-std 0.4 --accel-bandwidth -3", 2, "--accel-bandwidth must be positive");
  expect(" --noise " + (dir / "fit.json").string() + " --gyro-channel gz --angle-std 0.4 --rate 50", 3, "no channel 'gz'");
  expect(" --noise " + (dir / "missing.json").string() + " --gyro-channel gx --angle-std 0.4 --rate 50", 4, "missing.json");
  write(dir / "broken.json", "{\"results\": [ {\"channel\": \"gx\", }");
  expect(" --noise " + (dir / "broken.json").string() + " --angle-std 0.4 --rate 50", 3, "malformed JSON");
  write(dir / "nofit.json", R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {}}]})json");
  expect(" --noise " + (dir / "nofit.json").string() + " --angle-std 0.4 --rate 50", 3, "results[0].noise.fit");
  write(dir / "negative.json",
        R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {"fit": {"N": {"value": -1e-3}}}}]})json");
  // Refused by the noise-fit reader, which names the file and the key (issue 13: values inside a file).
  expect(" --noise " + (dir / "negative.json").string() + " --angle-std 0.4 --rate 50", 3,
         (dir / "negative.json").string() + ": 'results[0].noise.fit.N.value' must not be negative");
  expect(fit + " --angle-std 0.4 --header " + (dir / "fit.json/k.h").string(), 4, "fit.json");  // parent is a file
  const std::string log = " --replay " + (dir / "turn.csv").string() + " --gyro gx --angle angle --csv none --plot none";
  expect(log + " --rate 100", 3, "disagrees with the time column");  // dt does not match the log
  expect(" --replay " + (dir / "turn.csv").string() + " --gyro gy --angle angle", 3, "gy");  // missing channel
  expect(log + " --r-measure -1", 2, "--r-measure must be positive");  // a bad flag value is a usage error
  expect(log + " --skip -1", 2, "--skip must not be negative");
  expect(log + " --accel ay", 2, "either --accel");
}

// imu-synth -> allan-variance -> qr-tune on a log with known N, K and accelerometer noise.
TEST(QrTune, PipelineRecoversTruthImpliedConstants) {
  const auto synth = test::binary_dir() / "imu-synth";
  const auto allan = test::binary_dir() / "allan-variance";
  if (!std::filesystem::exists(synth) || !std::filesystem::exists(allan))
    GTEST_SKIP() << "imu-synth or allan-variance is not built";
  if (test::run_command(allan.string() + " --help").out.find("--fit") == std::string::npos)
    GTEST_SKIP() << "allan-variance has no --fit (the noise fit JSON of noise/analysis.hpp) yet";
  test::TempDir dir;
  // 2 h at 100 Hz: N = 0.005 deg/sqrt(s), K = 2e-4 deg/s/sqrt(s); accelerometers N = 2e-4 g sqrt(s)
  // (noise bandwidth = Nyquist = 50 Hz for white samples), gravity on az.
  const double n = 0.005, k = 2e-4, n_a = 2e-4, rate = 100.0;
  std::ostringstream make;
  make << synth.string() << " -q --rate " << rate << " --duration 2h --seed 5 -o " << (dir / "log.csv").string()
       << " --channel gx:white=" << n << ",rw=" << k << ",units=deg/s"
       << " --channel ay:white=" << n_a << ",units=g --channel az:white=" << n_a << ",bias=1,units=g";
  const auto made = test::run_command(make.str());
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const auto fitted = test::run_command(allan.string() + " -q " + (dir / "log.csv").string() +
                                        " --fit --taus log:10 --format json -o " + (dir / "fit.json").string());
  ASSERT_EQ(fitted.exit_code, 0) << fitted.err;
  const auto r = test::run_command(qr_tune() + " --noise " + (dir / "fit.json").string() +
                                   " --gyro-channel gx --accel-channels ay,az --accel-bandwidth 50 --tilt 0 --rate 50"
                                   " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const double r_truth = std::pow(n_a * std::sqrt(rate) * 180.0 / M_PI, 2);
  EXPECT_NEAR(j["Q_angle"].get<double>() / (n * n), 1.0, 0.10);
  EXPECT_NEAR(j["R_measure"].get<double>() / r_truth, 1.0, 0.05);
  const double q_bias_sigma = j["sigma"]["Q_bias"].get<double>();
  ASSERT_GT(q_bias_sigma, 0.0);
  EXPECT_LE(std::abs(j["Q_bias"].get<double>() - k * k), 2.0 * q_bias_sigma)  // 2-sigma (95 %) coverage
      << j["Q_bias"] << " vs " << k * k << " +- " << q_bias_sigma;
  std::printf("pipeline: Q_angle %.4g (truth %.4g), Q_bias %.4g +- %.2g (truth %.4g), R %.4g (truth %.4g)\n",
              j["Q_angle"].get<double>(), n * n, j["Q_bias"].get<double>(), q_bias_sigma, k * k,
              j["R_measure"].get<double>(), r_truth);
}

// The replay figure, with a truth (angle and error panels) and without (angle and bias): no legend covers data.
TEST(QrTune, ReplayFigureLegendsCoverNoData) {
  test::TempDir dir;
  write_replay_log(dir / "turn.csv", 0.42, 120.0);
  for (const char* truth : {" --truth truth", ""}) {
    SCOPED_TRACE(truth);
    const auto svg = dir / "replay.svg";
    const auto run = test::run_command(qr_tune() + " --replay " + (dir / "turn.csv").string() + " --gyro gx --angle angle" +
                                       truth + " --csv none --plot " + svg.string() + " --format json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto check = test::check_legends(imutk::read_file(svg));
    EXPECT_GE(check.legends, 1);
    EXPECT_GT(check.data_elements, 0);
    EXPECT_TRUE(check.overlaps.empty()) << check.overlaps.front();
  }
}

}  // namespace
