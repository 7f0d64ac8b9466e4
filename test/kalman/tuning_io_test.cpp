#include "imutk/kalman/tuning_io.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/noise/fit_file.hpp"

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

TEST(TuningIo, JsonAndFirmwareHeader) {
  const auto models = noise::read_fit_file(fit_json, "fit.json").models();
  AngleMeasurement m;
  m.angle_std_deg = 0.42;
  m.angle_std_source = "--angle-std";
  const KalmanTuning t = tune(noise::find_channel(models, "gx", "fit.json"), m);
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

TEST(TuningIo, TuningFileRoundTrips) {
  const auto models = noise::read_fit_file(fit_json, "fit.json").models();
  AngleMeasurement m;
  m.angle_std_deg = 0.42;
  m.angle_std_sigma_deg = 0.02;
  TuningFile single;
  single.source = "fit.json channel gx";
  single.single = tune(noise::find_channel(models, "gx", "fit.json"), m);
  single.r_measure_from_accelerometers = 0.17;
  const nlohmann::json written = to_json(single);
  EXPECT_EQ(written["schema_version"], tuning_file_schema_version);
  const TuningFile read = read_tuning_file(written.dump(), "t.json");
  ASSERT_TRUE(read.single);
  EXPECT_EQ(to_json(read), written);  // every field written is read back
  EXPECT_EQ(read.source, single.source);
  EXPECT_DOUBLE_EQ(read.single->constants.r_measure, 0.42 * 0.42);
  EXPECT_DOUBLE_EQ(*read.r_measure_from_accelerometers, 0.17);

  TuningFile groups;
  groups.source = "results.json";
  groups.groups.push_back({{"E", "near the motor", {{"motor", "disabled"}}}, 0.11, *single.single});
  groups.groups.push_back({{"arm", "on the arm", {}}, 0.3, *single.single});
  const nlohmann::json written_groups = to_json(groups);
  EXPECT_EQ(written_groups["groups"][0]["name"], "E (motor disabled)");
  EXPECT_EQ(written_groups["groups"][0]["conditions"], nlohmann::json({{"motor", "disabled"}}));
  EXPECT_FALSE(written_groups["groups"][0].contains("motor"));
  EXPECT_FALSE(written_groups["groups"][1].contains("conditions"));
  EXPECT_EQ(written_groups["groups"][1]["name"], "arm");
  const TuningFile read_groups = read_tuning_file(written_groups.dump(), "g.json");
  ASSERT_EQ(read_groups.groups.size(), 2u);
  EXPECT_EQ(read_groups.groups[0].group.conditions, (std::vector<GroupCondition>{{"motor", "disabled"}}));
  EXPECT_TRUE(read_groups.groups[1].group.conditions.empty());
  EXPECT_EQ(to_json(read_groups), written_groups);
}

TEST(TuningIo, TuningFilesOfThePreviousReleaseStillRead) {
  // Written by qr-tune before schema_version existed (test/data/previous_release, see its README).
  const std::string single_path = "test/data/previous_release/tuning.json";
  const TuningFile single = read_tuning_file(read_file(single_path), single_path);
  ASSERT_TRUE(single.single);
  EXPECT_DOUBLE_EQ(single.single->constants.r_measure, 0.17639999999999997);
  EXPECT_EQ(single.single->r_measure_basis, "measured angle std");
  const std::string groups_path = "test/data/previous_release/placement_tuning.json";
  const TuningFile groups = read_tuning_file(read_file(groups_path), groups_path);
  ASSERT_EQ(groups.groups.size(), 6u);
  // Its "motor" key becomes the condition it is: every group's level, named only where it differs.
  EXPECT_EQ(groups.groups[0].group.conditions, (std::vector<GroupCondition>{{"motor", "enabled"}}));
  EXPECT_EQ(groups.groups[5].group.conditions, (std::vector<GroupCondition>{{"motor", "disabled"}}));
  EXPECT_FALSE(to_json(groups)["groups"][5].contains("motor"));
}

TEST(TuningIo, TheSchemaVersion1ThesisTuningStillReads) {
  // qr-tune --placements at commit 3c538fc (test/data/schema_v1/README.md): "motor" is "" at the reference level.
  const std::string path = "test/data/schema_v1/thesis_tuning.json";
  const TuningFile file = read_tuning_file(read_file(path), path);
  ASSERT_EQ(file.groups.size(), 6u);
  EXPECT_TRUE(file.groups[0].group.conditions.empty());
  EXPECT_EQ(file.groups[5].group.conditions, (std::vector<GroupCondition>{{"motor", "disabled"}}));
  EXPECT_EQ(qualified_name(file.groups[5].group), "E (motor disabled)");
  // Written again, it is version 2: the motor state among the conditions, no "motor" key.
  const nlohmann::json again = to_json(file);
  EXPECT_EQ(again["schema_version"], 2);
  EXPECT_EQ(again["groups"][5]["conditions"], nlohmann::json({{"motor", "disabled"}}));
  EXPECT_FALSE(again["groups"][5].contains("motor"));
}

TEST(TuningIo, ReaderNamesTheKeyAndRefusesNewerVersions) {
  try {
    (void)read_tuning_file(R"json({"Q_angle": 1, "Q_bias": "x"})json", "t.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.json");
    EXPECT_NE(std::string(e.what()).find("Q_bias"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_tuning_file(R"json({"schema_version": 99})json", "t.json"), InputError);
}

// Every level of the tuning file is checked: an unknown key, deep or at the root, is refused naming its path.
TEST(TuningIo, AnUnknownKeyAtANestedLevelIsRefusedNamingItsPath) {
  const auto models = noise::read_fit_file(fit_json, "fit.json").models();
  AngleMeasurement m;
  m.angle_std_deg = 0.42;
  TuningFile file;
  file.source = "results.json";
  file.groups.push_back({{"E", "near the motor", {{"motor", "disabled"}}}, 0.11, tune(models[0], m)});
  const nlohmann::json good = to_json(file);
  const auto refusal = [&](const std::function<void(nlohmann::json&)>& edit) -> std::string {
    nlohmann::json bad = good;
    edit(bad);
    try {
      (void)read_tuning_file(bad.dump(), "t.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal([](auto&) {}), "");
  EXPECT_NE(refusal([](auto& j) {
              j["groups"][0]["steady_state"]["gains"] = 1;
            }).find("unknown key 'groups[0].steady_state.gains'"),
            std::string::npos);
  EXPECT_NE(refusal([](auto& j) {
              j["groups"][0]["derivation"][1]["note"] = "x";
            }).find("unknown key 'groups[0].derivation[1].note'"),
            std::string::npos);
  EXPECT_NE(refusal([](auto& j) {
              j["groups"][0]["defaults_comparison"]["steady_state"]["x"] = 1;
            }).find("unknown key 'groups[0].defaults_comparison.steady_state.x'"),
            std::string::npos);
  // Version 2 has no "motor" key: the motor state is one of the conditions.
  EXPECT_NE(refusal([](auto& j) { j["groups"][0]["motor"] = "disabled"; }).find("unknown key 'groups[0].motor'"),
            std::string::npos);
  EXPECT_NE(refusal([](auto& j) { j["groups"][0]["name"] = "E"; }).find("'groups[0].name' is not the group's name"),
            std::string::npos);
  EXPECT_NE(refusal([](auto& j) { j["extra"] = 1; }).find("unknown key 'extra'"), std::string::npos);
}

// Finding 16 of issue 13: a channel name with "*/ #error /*", a line break or a trailing backslash (a line
// continuation) must stay inside the header's comments.
TEST(TuningIo, UserTextInTheHeaderStaysInComments) {
  const auto models = noise::read_fit_file(fit_json, "fit.json").models();
  AngleMeasurement m;
  m.angle_std_deg = 0.42;
  const KalmanTuning t = tune(noise::find_channel(models, "gx", "fit.json"), m);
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

}  // namespace
}  // namespace imutk::kalman
