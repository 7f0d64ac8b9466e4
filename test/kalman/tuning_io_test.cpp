#include "imutk/kalman/tuning_io.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "imutk/core/error.hpp"

namespace imutk::kalman {
namespace {

constexpr const char* fit_json = R"json({
  "results": [
    {"channel": "gx", "units": "deg/s",
     "noise": {"fit": {"N": {"value": 0.005, "sigma": 0.0001, "units": "deg/s*sqrt(s)"},
                       "B": {"value": 0.004, "sigma": 0.0004, "units": "deg/s"},
                       "K": {"value": 0.0005, "sigma": 0.0001, "units": "deg/s/sqrt(s)"}}}},
    {"channel": "ay", "units": "g",
     "noise": {"fit": {"N": {"value": 0.0002, "sigma": 0.000002, "units": "g*sqrt(s)"}, "K": null}}}
  ]
})json";

TEST(TuningIo, ParsesTheNoiseFit) {
  const auto models = parse_noise_fit(fit_json, "fit.json");
  ASSERT_EQ(models.size(), 2u);
  const auto& gx = find_channel(models, "gx", "fit.json");
  EXPECT_EQ(gx.units, "deg/s");
  ASSERT_TRUE(gx.N && gx.B && gx.K);
  EXPECT_DOUBLE_EQ(gx.N->value, 0.005);
  EXPECT_DOUBLE_EQ(gx.K->sigma, 0.0001);
  EXPECT_EQ(gx.N->units, "deg/s*sqrt(s)");
  EXPECT_FALSE(gx.Q || gx.R);
  const auto& ay = find_channel(models, "ay", "fit.json");
  EXPECT_FALSE(ay.K);
  try {
    find_channel(models, "gz", "fit.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gx, ay"), std::string::npos) << e.what();
  }
}

TEST(TuningIo, MalformedJsonNamesLineColumnOrKey) {
  try {
    parse_noise_fit("{\n  \"results\": [\n    {\"channel\": }\n]}", "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 1u);
  }
  try {
    parse_noise_fit(R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {}}]})json", "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].noise.fit"), std::string::npos) << e.what();
  }
  try {
    parse_noise_fit(R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {"fit": {"N": {"value": "x"}}}}]})json",
                    "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].noise.fit.N.value"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_noise_fit(R"json({"groups": []})json", "f.json"), InputError);
}

TEST(TuningIo, ParsesPlacementResults) {
  const auto groups = parse_placement_results(
      R"json({"groups": [{"position": "A", "motor": "enabled", "label": "outer corner", "pooled_std": 0.92,
                      "pooled_std_ci": [0.85, 1.01], "n": 6},
                     {"position": "E", "motor": "disabled", "label": "near motor", "pooled_std": 0.11}]})json",
      "results.json");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].position, "A");
  EXPECT_DOUBLE_EQ(groups[0].pooled_std, 0.92);
  EXPECT_DOUBLE_EQ(*groups[0].ci_high, 1.01);
  EXPECT_NEAR(groups[0].pooled_std_sigma, 0.16 / (2.0 * 1.959964), 1e-6);  // 95 % by default
  EXPECT_FALSE(groups[1].ci_low);
  EXPECT_THROW(parse_placement_results(R"json({"groups": [{"position": "A"}]})json", "r.json"), InputError);
}

TEST(TuningIo, JsonAndFirmwareHeader) {
  const auto models = parse_noise_fit(fit_json, "fit.json");
  AngleMeasurement m;
  m.angle_std_deg = 0.42;
  m.angle_std_source = "--angle-std";
  const KalmanTuning t = tune(find_channel(models, "gx", "fit.json"), m);
  const auto j = to_json(t);
  for (const char* key : {"Q_angle", "Q_bias", "R_measure", "dt", "units", "derivation", "steady_state",
                          "defaults_comparison"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["Q_angle"].get<double>(), 0.005 * 0.005);
  EXPECT_EQ(j["steady_state"]["gain"].size(), 2u);
  EXPECT_EQ(j["units"]["Q_bias"], "(deg/s)^2/s");
  EXPECT_DOUBLE_EQ(j["defaults_comparison"]["R_measure"].get<double>(), 0.03);
  const std::string header = firmware_header(t, {"fit.json channel gx, --angle-std 0.42", "2026-12-13", "KALMAN"});
  for (const char* text : {"setQangle(KALMAN_Q_ANGLE)", "setQbias(KALMAN_Q_BIAS)", "setRmeasure(KALMAN_R_MEASURE)",
                           "2026-12-13", "fit.json channel gx", "deg^2/s", "(deg/s)^2/s", "deg^2", "#define KALMAN_Q_ANGLE 2.5e-05f"})
    EXPECT_NE(header.find(text), std::string::npos) << text << "\n" << header;
}


// Finding 16 of issue 13: a channel name with "*/ #error /*", a line break or a trailing backslash (a line
// continuation) must stay inside the header's comments.
TEST(TuningIo, UserTextInTheHeaderStaysInComments) {
  const auto models = parse_noise_fit(fit_json, "fit.json");
  AngleMeasurement m;
  m.angle_std_deg = 0.42;
  const KalmanTuning t = tune(find_channel(models, "gx", "fit.json"), m);
  const std::string hostile = "gx */ #error one /*\n#error two \\";
  const std::string header = firmware_header({{"KALMAN", hostile, t}}, {hostile + "\r\n#error three", "2026", "KALMAN"});
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("#error") != std::string::npos) {
      EXPECT_TRUE(line.starts_with("// ")) << line;
    }
    const bool in_macro = line.starts_with("#define KALMAN_APPLY") || line.starts_with("  ");
    if (!in_macro) {
      EXPECT_FALSE(line.ends_with("\\")) << "a line continuation outside the macro: " << line;
    }
  }
  EXPECT_EQ(header.find("*/"), std::string::npos);
  EXPECT_EQ(header.find("/*"), std::string::npos);
  EXPECT_NE(header.find("// gx *_ #error one /__#error two _"), std::string::npos) << header;
  EXPECT_THROW((void)firmware_header({{"KALMAN A", "", t}}, {"", "", "KALMAN"}), UsageError);
}

// Finding 18: a negative pooled_std and a reversed interval were accepted ("acc sd -1.00").
TEST(TuningIo, PlacementResultsWithImpossibleStdsAreInputErrors) {
  const auto problem = [](const std::string& group) -> std::string {
    try {
      (void)parse_placement_results(R"({"groups": [)" + group + "]}", "results.json");
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "results.json");
      return error.what();
    }
    return "";
  };
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": -1})").find("groups[0].pooled_std' must be a positive"),
            std::string::npos);
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": 0})").find("must be a positive"), std::string::npos);
  EXPECT_NE(problem(R"({"position": "A", "pooled_std": 1.5, "pooled_std_ci": [2, 1]})").find("pooled_std_ci' must be"),
            std::string::npos);
  EXPECT_EQ(problem(R"({"position": "A", "pooled_std": 1.5, "pooled_std_ci": [1, 2]})"), "");
}

}  // namespace
}  // namespace imutk::kalman
