#include "imutk/noise/fit_file.hpp"

#include <gtest/gtest.h>

#include <random>

#include "imutk/allan/estimators.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"

namespace imutk::noise {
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

TEST(FitFile, ParsesTheNoiseFit) {
  const auto models = read_noise_fit(fit_json, "fit.json");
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

TEST(FitFile, MalformedJsonNamesLineColumnOrKey) {
  try {
    read_noise_fit("{\n  \"results\": [\n    {\"channel\": }\n]}", "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 1u);
  }
  try {
    read_noise_fit(R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {}}]})json", "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].noise.fit"), std::string::npos) << e.what();
  }
  try {
    read_noise_fit(R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {"fit": {"N": {"value": "x"}}}}]})json",
                    "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].noise.fit.N.value"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_noise_fit(R"json({"groups": []})json", "f.json"), InputError);
}

TEST(FitFile, RoundTripsTheModelsItWrites) {
  FitFile file;
  file.input.path = "synthetic";
  std::vector<NoiseModel> written;
  for (const double n : {0.005, 0.02}) {
    std::vector<double> samples(200000);
    std::mt19937_64 rng(static_cast<unsigned>(n * 1e4));
    std::normal_distribution<double> white(0.0, n * 10.0);  // N = n at 100 Hz
    for (double& x : samples) x = white(rng);
    const auto factors = allan::averaging_factors("octave", 100.0, allan::max_averaging_factor(allan::Deviation::oadev, samples.size() + 1), samples.size());
    allan::AllanCurve curve = allan::compute(samples, 100.0, allan::DataType::rate, allan::Deviation::oadev, factors);
    curve.channel = n < 0.01 ? "gx" : "gy";
    curve.units = "deg/s";
    FitFileResult result{curve, "monotone", analyse(curve)};
    written.push_back(result.noise->fit.model);
    written.back().channel = curve.channel;
    written.back().units = curve.units;
    file.results.push_back(result);
  }
  const auto document = to_json(file);
  EXPECT_EQ(document["schema_version"], fit_file_schema_version);
  const auto read = read_noise_fit(document.dump(2), "round-trip.json");
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].channel, written[i].channel);
    EXPECT_EQ(read[i].units, written[i].units);
    for (const auto& [a, b] : {std::pair{&read[i].Q, &written[i].Q}, {&read[i].N, &written[i].N}, {&read[i].B, &written[i].B},
                               {&read[i].K, &written[i].K}, {&read[i].R, &written[i].R}}) {
      ASSERT_EQ(a->has_value(), b->has_value());
      if (!*a) continue;
      EXPECT_DOUBLE_EQ((*a)->value, (*b)->value);
      EXPECT_DOUBLE_EQ((*a)->sigma, (*b)->sigma);
      EXPECT_EQ((*a)->units, (*b)->units);
    }
  }
  ASSERT_TRUE(read[0].N);
  EXPECT_NEAR(read[0].N->value, 0.005, 0.0005);
}

TEST(FitFile, AFileOfThePreviousReleaseStillReads) {
  // allan-variance --fit on data/mpu6050_6axis_30s_200hz.csv before schema_version existed.
  const std::string path = "test/data/previous_release/noise_fit.json";
  const auto models = read_noise_fit(read_file(path), path);
  ASSERT_EQ(models.size(), 6u);
  const NoiseModel& gx = find_channel(models, "gx", path);
  EXPECT_EQ(gx.units, "deg/s");
  ASSERT_TRUE(gx.N);
  EXPECT_GT(gx.N->value, 0.0);
}

TEST(FitFile, RefusesANewerSchemaAndDuplicateKeys) {
  try {
    (void)read_noise_fit(R"json({"schema_version": 2, "results": []})json", "new.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  try {
    (void)read_noise_fit(R"json({"results": [{"channel": "gx", "channel": "gy"}]})json", "dup.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "dup.json");
    EXPECT_NE(std::string(e.what()).find("'channel' appears twice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imutk::noise
