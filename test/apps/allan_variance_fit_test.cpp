// allan-variance --fit, --fit-range, --terms, --plot, --kalibr, through the built command.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imutk/core/atomic_file.hpp"
#include "imutk/synth/generator.hpp"
#include "sanitized_build.hpp"
#include "shared_data.hpp"

namespace {

using imutk::test::run_command;

std::string command() { return (imutk::test::binary_dir() / "allan-variance").string(); }

// A 20-minute, 100 Hz gyro log with N = 0.01 deg/s*sqrt(s), B = 0.002 deg/s, as one CSV column.
std::filesystem::path write_log(const imutk::test::TempDir& dir) {
  imutk::synth::LogSpec spec;
  spec.rate_hz = 100.0;
  spec.duration_s = 1200.0;
  spec.seed = 3;
  spec.with_time = false;
  imutk::synth::ChannelSpec gx;
  gx.name = "gx";
  gx.white = 0.01;
  gx.flicker = 0.002;
  spec.channels = {gx};
  const auto log = imutk::synth::generate(spec);
  std::string text = "gx\n";
  char line[32];
  for (double v : log.channels.front().samples) {
    std::snprintf(line, sizeof line, "%.9g\n", v);
    text += line;
  }
  const auto path = dir / "gyro.csv";
  imutk::write_file_atomically(path, text);
  return path;
}

// The same gyro beside an accelerometer column (white 0.002 g*sqrt(s)), units in the header.
std::filesystem::path write_imu_log(const imutk::test::TempDir& dir, double duration_s = 1200.0) {
  imutk::synth::LogSpec spec;
  spec.rate_hz = 100.0;
  spec.duration_s = duration_s;
  spec.seed = 4;
  spec.with_time = false;
  imutk::synth::ChannelSpec gx, ax;
  gx.name = "gx";
  gx.white = 0.01;
  gx.flicker = 0.002;
  ax.name = "ax";
  ax.white = 0.002;
  spec.channels = {gx, ax};
  const auto log = imutk::synth::generate(spec);
  std::string text = "gx [deg/s],ax [g]\n";
  char line[64];
  for (std::size_t i = 0; i < log.channels.front().samples.size(); ++i) {
    std::snprintf(line, sizeof line, "%.9g,%.9g\n", log.channels[0].samples[i], log.channels[1].samples[i]);
    text += line;
  }
  const auto path = dir / "imu.csv";
  imutk::write_file_atomically(path, text);
  return path;
}

TEST(AllanVarianceFit, KalibrAndVinsFilesAreCompleteOrRefused) {
  imutk::test::TempDir dir;
  const auto yaml_path = dir / "imu.yaml", vins_path = dir / "vins.yaml";
  // A gyro alone cannot fill Kalibr's four keys: refused with exit 3, no file.
  const auto gyro_only = run_command(command() + " " + write_log(dir).string() + " --rate 100 --units deg/s --fit -q" +
                                     " --kalibr " + yaml_path.string());
  EXPECT_EQ(gyro_only.exit_code, 3) << gyro_only.err;
  EXPECT_NE(gyro_only.err.find("accelerometer"), std::string::npos) << gyro_only.err;
  EXPECT_FALSE(std::filesystem::exists(yaml_path));
  // Units neither gyro nor accelerometer: refused naming the channel and its units.
  const auto volts = run_command(command() + " " + write_log(dir).string() + " --rate 100 --units V --fit -q" +
                                 " --kalibr " + yaml_path.string());
  EXPECT_EQ(volts.exit_code, 3) << volts.err;
  EXPECT_NE(volts.err.find("gx: units 'V'"), std::string::npos) << volts.err;

  const auto r = run_command(command() + " " + write_imu_log(dir).string() + " --rate 100 --fit -q --kalibr " +
                             yaml_path.string() + " --vins " + vins_path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string yaml = imutk::read_file(yaml_path);
  for (const char* key : {"gyroscope_noise_density: ", "gyroscope_random_walk: ", "accelerometer_noise_density: ",
                          "accelerometer_random_walk: ", "update_rate: 100"}) {
    const auto at = yaml.find(key);
    ASSERT_NE(at, std::string::npos) << key << "\n" << yaml;
    EXPECT_GT(std::stod(yaml.substr(at + std::string(key).size() - (key[0] == 'u' ? 3 : 0))), 0.0) << key;
  }
  EXPECT_NE(yaml.find("upper bound"), std::string::npos) << yaml;  // no K in 20 minutes of white + flicker
  // Per-channel units (the --scale col=F syntax) override the header's; a name that is no channel is exit 2.
  const auto per_channel = run_command(command() + " " + (dir / "imu.csv").string() +
                                       " --rate 100 --units gx=rad/s,ax=m/s^2 --format json -q");
  ASSERT_EQ(per_channel.exit_code, 0) << per_channel.err;
  const auto units = nlohmann::json::parse(per_channel.out).at("results");
  EXPECT_EQ(units.at(0).at("units"), "rad/s");
  EXPECT_EQ(units.at(1).at("units"), "m/s^2");
  const auto missing = run_command(command() + " " + (dir / "imu.csv").string() + " --rate 100 --units gx=deg/s,ay=g -q");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("'ay'"), std::string::npos) << missing.err;
  const std::string vins = imutk::read_file(vins_path);
  for (const char* key : {"acc_n: ", "acc_w: ", "gyr_n: ", "gyr_w: "}) EXPECT_NE(vins.find(key), std::string::npos) << vins;
}

TEST(AllanVarianceFit, DatasheetComparisonAndItsBadFiles) {
  imutk::test::TempDir dir;
  const auto log = write_log(dir).string() + " --rate 100 --units deg/s --fit -q --format json --datasheet ";
  // N = 0.01 deg/s*sqrt(s) is 0.6 deg/sqrt(h): a datasheet of 1.0 is met, one of 0.3 is not.
  imutk::write_file_atomically(dir / "met.json", R"({"gyro": {"arw_deg_per_sqrt_h": 1.0}})");
  imutk::write_file_atomically(dir / "not.json", R"({"gyro": {"arw_deg_per_sqrt_h": 0.3}})");
  for (const auto& [file, met] : {std::pair{"met.json", true}, std::pair{"not.json", false}}) {
    const auto r = run_command(command() + " " + log + (dir / file).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = nlohmann::json::parse(r.out).at("results").at(0).at("noise").at("datasheet");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows.at(0).at("quantity"), "ARW");
    EXPECT_NEAR(rows.at(0).at("measured").get<double>() / 0.6, 1.0, 0.03);
    EXPECT_EQ(rows.at(0).at("met").get<bool>(), met) << file;
  }
  const auto missing = run_command(command() + " " + log + (dir / "absent.json").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  imutk::write_file_atomically(dir / "bad.json", R"({"gyro": {"arw_deg_per_sqrt_h": "low"}})");
  const auto bad = run_command(command() + " " + log + (dir / "bad.json").string());
  EXPECT_EQ(bad.exit_code, 3) << bad.err;
  EXPECT_NE(bad.err.find("gyro.arw_deg_per_sqrt_h"), std::string::npos) << bad.err;
}

TEST(AllanVarianceFit, JsonPlotAndKalibr) {
  imutk::test::TempDir dir;
  const auto log = write_log(dir);
  const auto r = run_command(command() + " " + log.string() + " --rate 100 --units deg/s --fit --format json -q" +
                             " --plot " + (dir / "fit.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& noise = j.at("results").at(0).at("noise");
  EXPECT_NEAR(noise.at("fit").at("N").at("value").get<double>() / 0.01, 1.0, 0.03);
  EXPECT_EQ(noise.at("fit").at("N").at("units"), "deg/s*sqrt(s)");
  EXPECT_TRUE(noise.at("fit").contains("reduced_chi2"));
  EXPECT_FALSE(noise.at("fit").contains("R"));
  EXPECT_TRUE(noise.at("slope").contains("N"));
  EXPECT_NEAR(noise.at("converted").at("N").at("deg/sqrt(h)").at("value").get<double>() / 0.6, 1.0, 0.03);
  const std::string svg = imutk::read_file(dir / "fit.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(noise.at("fit").at("quality"), "good");
  EXPECT_GT(noise.at("fit").at("p_value").get<double>(), 1e-3);
  const auto& minimum = noise.at("allan_minimum");
  EXPECT_LE(minimum.at("lo").get<double>(), minimum.at("value").get<double>());
  EXPECT_GE(minimum.at("hi").get<double>(), minimum.at("value").get<double>());
  EXPECT_EQ(minimum.at("units"), "deg/s");
  EXPECT_GE(minimum.at("averages").get<double>(), 10.0);
  EXPECT_TRUE(minimum.at("datasheet").contains("deg/h"));
}

TEST(AllanVarianceFit, TableRangeAndTerms) {
  imutk::test::TempDir dir;
  const auto log = write_log(dir);
  const auto r = run_command(command() + " " + log.string() +
                             " --rate 100 --units deg/s --fit --fit-range 0.05:100 --terms N,B -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("noise model gx [deg/s]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("deg/sqrt(h)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(
      run_command(command() + " " + log.string() + " --rate 100 --fit --fit-range 0.05:100 --terms N --format json -q").out);
  const auto& fit = j.at("results").at(0).at("noise").at("fit");
  EXPECT_TRUE(fit.contains("N"));
  EXPECT_FALSE(fit.contains("B") || fit.contains("K"));
  EXPECT_EQ(fit.at("tau_min").get<double>(), 0.05);
  EXPECT_EQ(fit.at("terms_tried"), "N");
}

// SIN in --terms (issue 19): the default list has it, so the spectrum's line is a sinusoid of the fit; a list
// without it still shows the line in the spectrum but does not model it; SIN alone is a usage error.
TEST(AllanVarianceFit, SinInTermsModelsTheLinesOrNot) {
  imutk::test::TempDir dir;
  imutk::synth::ChannelSpec gx;
  gx.white = 0.004;
  gx.sine = 0.01;  // about 100x the floor of a 16384-sample bin
  gx.sine_hz = 0.56;
  const std::vector<double> y = imutk::synth::generate_channel(gx, 100.0, 300000, 5, 0);
  std::string text = "gx\n";
  char line[32];
  for (double v : y) {
    std::snprintf(line, sizeof line, "%.9g\n", v);
    text += line;
  }
  imutk::write_file_atomically(dir / "line.csv", text);
  const std::string base = command() + " " + (dir / "line.csv").string() + " --rate 100 --units deg/s --fit --format json -q";
  for (const std::string terms : {"", " --terms N,K,SIN", " --terms N,K"}) {
    const auto r = run_command(base + terms);
    ASSERT_EQ(r.exit_code, 0) << terms << ": " << r.err;
    const auto noise = nlohmann::json::parse(r.out).at("results").at(0).at("noise");
    ASSERT_EQ(noise.at("spectrum").at("lines").size(), 1u) << terms;
    const bool modelled = terms != " --terms N,K";
    ASSERT_EQ(noise.at("fit").contains("SIN"), modelled) << terms;
    if (modelled) {
      EXPECT_NEAR(noise.at("fit").at("SIN").at(0).at("amplitude").at("value").get<double>(), 0.01, 0.001);
    }
  }
  EXPECT_EQ(run_command(base + " --terms SIN").exit_code, 2);
}

TEST(AllanVarianceFit, UsageErrors) {
  imutk::test::TempDir dir;
  const auto log = write_log(dir).string();
  for (const std::string args : {" --fit --deviation mdev", " --plot x.svg", " --fit --fit-range 5:1",
                                 " --fit --terms N,X", " --fit --plot x.gif", " --fit --fit-range abc"})
    EXPECT_EQ(run_command(command() + " " + log + " --rate 100 -q" + args).exit_code, 2) << args;
}

// The study's stationary gyro (raw int16 counts at 95 Hz, 8.75 mdeg/s per count), white-noise region only.
TEST(AllanVarianceFit, ThesisGyroFromRawCounts) {
  IMUTK_REQUIRE_SHARED(mat, "thesis/Gyroreadings.mat");
  const auto r = run_command(command() + " " + mat.string() +
                             " --variable GyroData --scale 0.00875 --units deg/s --rate 95 --fit --fit-range 0.15:30"
                             " --format json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& noise = j.at("results").at(0).at("noise");
  const double n = noise.at("fit").at("N").at("value").get<double>();
  const double slope_n = noise.at("slope").at("N").at("value").get<double>();
  // The white region (slope -1/2 from 0.2 s to 10 s) is read the same way by both estimators.
  EXPECT_NEAR(n / slope_n, 1.0, 0.05);
  EXPECT_GT(n, 0.015);
  EXPECT_LT(n, 0.03);
}

}  // namespace

namespace {

// --method gmwm (issue 20): the same JSON shape with the GMWM's own object, the wavelet figure beside --plot, the
// Kalibr file from its model, its sigmas, --fit-range, and its refusals (B, GM3 with the Allan fit, --method or
// --gmwm-uncertainty without --fit or gmwm, a fit range too narrow for the model).
// Under the sanitizers (where the GMWM's candidate fits took 87 s on the 20-minute log) a 5-minute log: the same
// outputs and refusals, fewer wavelet levels.
TEST(AllanVarianceFit, GmwmMethodFillsTheSameOutputs) {
  imutk::test::TempDir dir;
  const auto log = write_imu_log(dir, imutk::test::sanitized_build ? 300.0 : 1200.0);
  const auto json_path = dir / "fit.json", plot = dir / "fig.svg", yaml = dir / "imu.yaml";
  const auto run = run_command(command() + " " + log.string() + " --rate 100 --fit --method gmwm -q --format json -o " +
                               json_path.string() + " --plot " + plot.string() + " --vins " + yaml.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in(json_path);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& fit = j["results"][0]["noise"]["fit"];
  EXPECT_EQ(fit["method"], "gmwm");
  ASSERT_TRUE(fit.contains("N"));
  EXPECT_NEAR(fit["N"]["value"].get<double>(), 0.01, 4.0 * fit["N"]["sigma"].get<double>());
  EXPECT_EQ(fit["gmwm"]["criterion"], "WVIC");
  EXPECT_EQ(fit["gmwm"]["levels"].size(), static_cast<std::size_t>(fit["points"].get<int>()));
  EXPECT_GT(fit["gmwm"]["candidates"].size(), 10u);
  // The automatic choice: the asymptotic sigmas where the diagnostic trusts them, else the parametric bootstrap's.
  const auto& uncertainty = fit["gmwm"]["uncertainty"];
  ASSERT_FALSE(uncertainty["diagnostic"].empty());
  bool trusted = true;
  for (const auto& d : uncertainty["diagnostic"]) trusted = trusted && d["trusted"].get<bool>();
  EXPECT_EQ(uncertainty["asymptotic_trusted"].get<bool>(), trusted);
  EXPECT_EQ(uncertainty["method"], trusted ? "asymptotic" : "bootstrap");
  if (!trusted) {
    EXPECT_EQ(uncertainty["replicates"], 100);
    int with_n = 0;
    for (const auto& p : uncertainty["parameters"])
      if (p["term"] == "N") {
        ++with_n;
        EXPECT_EQ(p["bootstrap"].get<double>(), fit["N"]["sigma"].get<double>());
      }
    EXPECT_EQ(with_n, 1);
  }
  EXPECT_TRUE(std::filesystem::exists(plot));
  EXPECT_TRUE(std::filesystem::exists(dir / "fig-wavelet.svg"));
  EXPECT_TRUE(std::filesystem::exists(yaml));
  for (const std::string bad :
       {" --fit --method gmwm --terms N,B", " --fit --terms N,GM3", " --method gmwm", " --gmwm-uncertainty bootstrap",
        " --fit --gmwm-uncertainty bootstrap", " --fit --method gmwm --gmwm-uncertainty x"}) {
    const auto refused = run_command(command() + " " + log.string() + " --rate 100 -q" + bad);
    EXPECT_EQ(refused.exit_code, 2) << bad << ": " << refused.err;
  }
  // --fit-range: the GMWM keeps the levels within it (and its sigmas as asked).
  const auto ranged = run_command(command() + " " + log.string() +
                                  " --rate 100 --fit --method gmwm --fit-range 0.1:20 --gmwm-uncertainty asymptotic -q "
                                  "--format json");
  ASSERT_EQ(ranged.exit_code, 0) << ranged.err;
  const nlohmann::json ranged_json = nlohmann::json::parse(ranged.out);
  const auto& levels = ranged_json["results"][0]["noise"]["fit"]["gmwm"]["levels"];
  ASSERT_FALSE(levels.empty());
  EXPECT_DOUBLE_EQ(levels.front()["tau"].get<double>(), 0.16);
  EXPECT_DOUBLE_EQ(levels.back()["tau"].get<double>(), 10.24);
  EXPECT_EQ(ranged_json["results"][0]["noise"]["fit"]["gmwm"]["uncertainty"]["method"], "asymptotic");
  const auto narrow =
      run_command(command() + " " + log.string() + " --rate 100 --fit --method gmwm --fit-range 3:5 -q");
  EXPECT_EQ(narrow.exit_code, 3) << narrow.err;
  EXPECT_NE(narrow.err.find("fit range"), std::string::npos) << narrow.err;
}

}  // namespace
