#include "imutk/allan/curve_file.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "shared_data.hpp"

namespace imutk::allan {
namespace {

CurveFile small_file() {
  CurveFile file;
  file.input.path = "log.csv";
  file.input.samples = 1000;
  file.input.rate_hz = 100.0;
  file.input.duration_s = 9.99;
  file.input.channels = {"gx"};
  file.input.channel_means = {0.25};
  file.input.timing.gap_list.push_back({500, 5.0, 0.03, 2});
  file.input.timing.gaps = 1;
  file.input.recording = io::RecordingSource{"ros1-bag", "/imu", "sensor_msgs/Imu", 1000, "header", ""};
  AllanCurve curve;
  curve.channel = "gx";
  curve.units = "deg/s";
  curve.rate_hz = 100.0;
  for (long m : {1L, 2L, 4L})
    curve.points.push_back({m / 100.0, m, 1000 - 2 * m, 0.1 / m, 0.09 / m, 0.11 / m, 0, 50.0});
  file.results.push_back({curve, "b1-lag1"});
  return file;
}

std::string refusal(const nlohmann::ordered_json& document) {
  try {
    (void)read_curve_file(document.dump(), "curves.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CurveFile, RoundTripsAndRefusesUnknownKeysWithTheirPath) {
  const nlohmann::ordered_json written = to_json(small_file());
  EXPECT_EQ(written.at("schema_version"), curve_file_schema_version);
  const CurveFile read = read_curve_file(written.dump(), "curves.json");
  EXPECT_EQ(to_json(read), written);
  EXPECT_EQ(read.results.at(0).curve.points.at(2).m, 4);
  EXPECT_DOUBLE_EQ(read.results.at(0).curve.rate_hz, 100.0);
  const auto edited = [&](const std::function<void(nlohmann::ordered_json&)>& edit) {
    nlohmann::ordered_json bad = written;
    edit(bad);
    return refusal(bad);
  };
  EXPECT_NE(edited([](auto& j) {
              j["results"][0]["points"][1]["sigma"] = 1;
            }).find("unknown key 'results[0].points[1].sigma'"),
            std::string::npos);
  EXPECT_NE(
      edited([](auto& j) { j["input"]["gap_list"][0]["end_s"] = 1; }).find("unknown key 'input.gap_list[0].end_s'"),
      std::string::npos);
  EXPECT_NE(edited([](auto& j) { j["input"]["recording"]["bag"] = "x"; }).find("unknown key 'input.recording.bag'"),
            std::string::npos);
  EXPECT_NE(edited([](auto& j) { j["fit"] = true; }).find("unknown key 'fit'"), std::string::npos);
  EXPECT_NE(edited([](auto& j) { j["input"]["samples"] = -3; }).find("'input.samples' must be a whole number >= 0"),
            std::string::npos);
  EXPECT_NE(edited([](auto& j) {
              j["results"][0]["noise"] = nlohmann::ordered_json::object();
            }).find("'results[0].noise' is a noise fit"),
            std::string::npos);
  EXPECT_NE(edited([](auto& j) { j["schema_version"] = curve_file_schema_version + 1; }).find("newer"),
            std::string::npos);
}

// allan-variance --format json without --fit on the real logs: the file reads back into the same bytes.
void round_trip(const std::string& log, const std::string& options) {
  test::TempDir dir;
  const auto out = dir / "curves.json";
  const auto r = test::run_command((test::binary_dir() / "allan-variance").string() + " " + test::shell_quote(log) +
                                   " " + options + " --quiet --format json -o " + test::shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_file(out);
  const CurveFile file = read_curve_file(text, out.string());
  ASSERT_FALSE(file.results.empty());
  EXPECT_GT(file.input.samples, 1000u);
  EXPECT_EQ(to_json(file), nlohmann::ordered_json::parse(text)) << log;
}

TEST(CurveFile, TheEpflLogsCurvesReadBackEqual) {
  IMUTK_REQUIRE_SHARED(log, "real/epfl_gyro_100hz.csv");
  round_trip(log.string(), "");
}

TEST(CurveFile, TheThesisGyroReadingsCurvesReadBackEqual) {
  IMUTK_REQUIRE_SHARED(mat, "thesis/Gyroreadings.mat");
  round_trip(mat.string(), "--variable GyroData --rate 95 --scale 0.00875 --units deg/s");
}

}  // namespace
}  // namespace imutk::allan
