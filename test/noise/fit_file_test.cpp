#include "imutk/noise/fit_file.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>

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
  const auto models = read_fit_file(fit_json, "fit.json").models();
  ASSERT_EQ(models.size(), 2u);
  const auto& gx = find_channel(models, "gx", "fit.json");
  EXPECT_EQ(gx.units, "deg/s");
  ASSERT_TRUE(gx.get(Term::N) && gx.get(Term::B) && gx.get(Term::K));
  EXPECT_DOUBLE_EQ(gx.get(Term::N)->value, 0.005);
  EXPECT_DOUBLE_EQ(gx.get(Term::K)->sigma, 0.0001);
  EXPECT_EQ(gx.get(Term::N)->units, "deg/s*sqrt(s)");
  EXPECT_FALSE(gx.get(Term::Q) || gx.get(Term::R));
  const auto& ay = find_channel(models, "ay", "fit.json");
  EXPECT_FALSE(ay.get(Term::K));
  try {
    find_channel(models, "gz", "fit.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gx, ay"), std::string::npos) << e.what();
  }
}

TEST(FitFile, MalformedJsonNamesLineColumnOrKey) {
  try {
    (void)read_fit_file("{\n  \"results\": [\n    {\"channel\": }\n]}", "bad.json").models();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 1u);
  }
  try {
    (void)read_fit_file(R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {}}]})json", "f.json")
        .models();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].noise.fit"), std::string::npos) << e.what();
  }
  try {
    (void)read_fit_file(
        R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {"fit": {"N": {"value": "x"}}}}]})json",
        "f.json")
        .models();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].noise.fit.N.value"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_fit_file(R"json({"groups": []})json", "f.json").models(), InputError);
}

// Noise magnitudes and their sigmas are never negative: refused where the file and key can be named.
TEST(FitFile, NegativeMagnitudesNameFileAndKey) {
  for (const auto& [term, key] : {std::pair{R"json("K": {"value": -2e-5})json", "results[0].noise.fit.K.value"},
                                  {R"json("N": {"value": 1e-3, "sigma": -1e-4})json", "results[0].noise.fit.N.sigma"},
                                  {R"json("GM": {"sigma": {"value": 1e-3}, "correlation_time": {"value": -3}})json",
                                   "results[0].noise.fit.GM.correlation_time.value"}}) {
    try {
      (void)read_fit_file(
          std::string(R"json({"results": [{"channel": "gx", "units": "deg/s", "noise": {"fit": {)json") + term +
              "}}}]}",
          "f.json")
          .models();
      FAIL() << term;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "f.json");
      EXPECT_NE(std::string(e.what()).find(std::string("'") + key + "' must not be negative"), std::string::npos)
          << e.what();
    }
  }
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
    const ChannelNoise analysis = analyse(curve);
    written.push_back(analysis.fit.model);
    written.back().channel = curve.channel;
    written.back().units = curve.units;
    file.results.push_back(fit_file_result(curve, "monotone", analysis));
  }
  file.input.samples = 200000;
  file.input.rate_hz = 100.0;
  file.input.duration_s = 2000.0;
  file.input.timing.has_time = true;
  file.input.timing.median_step_s = 0.01;
  file.input.timing.gaps = 2;
  file.input.timing.longest_gap_samples = 7;
  file.input.timing.segment_samples = 199000;
  file.input.channels = {"gx", "gy"};
  file.input.skipped_columns = {"temp"};
  file.input.recording = io::RecordingSource{"mcap", "/imu", "sensor_msgs/msg/Imu", 200000, "header", ""};
  file.input.read_s = 0.25;
  file.confidence = 0.9;
  const auto document = to_json(file);
  EXPECT_EQ(document["schema_version"], fit_file_schema_version);
  const FitFile whole = read_fit_file(document.dump(2), "round-trip.json");
  // The input and the curves come back as written.
  const FitFileInput& input = whole.input;
  EXPECT_EQ(input.path, "synthetic");
  EXPECT_EQ(input.samples, 200000u);
  EXPECT_EQ(input.rate_hz, 100.0);
  EXPECT_EQ(input.duration_s, 2000.0);
  EXPECT_TRUE(input.timing.has_time);
  EXPECT_EQ(input.timing.median_step_s, 0.01);
  EXPECT_EQ(input.timing.gaps, 2u);
  EXPECT_EQ(input.timing.longest_gap_samples, 7u);
  EXPECT_EQ(input.timing.segment_samples, 199000u);
  EXPECT_EQ(input.channels, file.input.channels);
  EXPECT_EQ(input.skipped_columns, file.input.skipped_columns);
  ASSERT_TRUE(input.recording);
  EXPECT_EQ(input.recording->format, "mcap");
  EXPECT_EQ(input.recording->topic, "/imu");
  EXPECT_EQ(input.recording->messages, 200000u);
  EXPECT_EQ(input.read_s, 0.25);
  EXPECT_EQ(whole.confidence, 0.9);
  ASSERT_EQ(whole.results.size(), file.results.size());
  for (std::size_t i = 0; i < whole.results.size(); ++i) {
    const allan::AllanCurve& a = whole.results[i].curve;
    const allan::AllanCurve& b = file.results[i].curve;
    EXPECT_EQ(whole.results[i].noise_id, "monotone");
    EXPECT_EQ(a.channel, b.channel);
    EXPECT_EQ(a.units, b.units);
    EXPECT_EQ(a.deviation, b.deviation);
    EXPECT_EQ(a.data_type, b.data_type);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      EXPECT_EQ(a.points[k].tau, b.points[k].tau);
      EXPECT_EQ(a.points[k].m, b.points[k].m);
      EXPECT_EQ(a.points[k].n, b.points[k].n);
      EXPECT_EQ(a.points[k].dev, b.points[k].dev);
      EXPECT_EQ(a.points[k].lo, b.points[k].lo);
      EXPECT_EQ(a.points[k].hi, b.points[k].hi);
      EXPECT_EQ(a.points[k].alpha, b.points[k].alpha);
      EXPECT_EQ(a.points[k].edf, b.points[k].edf);
    }
  }
  const auto read = whole.models();
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].channel, written[i].channel);
    EXPECT_EQ(read[i].units, written[i].units);
    for (Term term : {Term::Q, Term::N, Term::B, Term::K, Term::R}) {
      const std::optional<Estimate> a = read[i].get(term), b = written[i].get(term);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (!a) continue;
      EXPECT_DOUBLE_EQ(a->value, b->value);
      EXPECT_DOUBLE_EQ(a->sigma, b->sigma);
      EXPECT_EQ(a->units, b->units);
    }
  }
  ASSERT_TRUE(read[0].get(Term::N));
  EXPECT_NEAR(read[0].get(Term::N)->value, 0.005, 0.0005);
  // One type: the file as written (fit_file_result) and as read hold the same typed parts and the same noise JSON.
  const auto models = file.models();
  const NoiseFitContext wrote = file.context(), got = whole.context();
  ASSERT_EQ(models.size(), read.size());
  ASSERT_EQ(wrote.channels.size(), got.channels.size());
  EXPECT_EQ(wrote.log_rate_hz, got.log_rate_hz);
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(models[i].channel, read[i].channel);
    EXPECT_EQ(models[i].units, read[i].units);
    EXPECT_EQ(models[i].terms.size(), read[i].terms.size());
    for (const auto& [term, parameters] : models[i].terms)
      EXPECT_DOUBLE_EQ(read[i].get(term)->value, parameters[0].value) << to_string(term);
    EXPECT_EQ(wrote.channels[i].good, got.channels[i].good);
    EXPECT_EQ(wrote.channels[i].p_value, got.channels[i].p_value);
    EXPECT_EQ(wrote.channels[i].reduced_chi2, got.channels[i].reduced_chi2);
    EXPECT_EQ(wrote.channels[i].dropped.size(), got.channels[i].dropped.size());
    EXPECT_EQ(wrote.channels[i].allan_minimum.has_value(), got.channels[i].allan_minimum.has_value());
    EXPECT_EQ(file.results[i].noise->json, whole.results[i].noise->json);
  }
}

TEST(FitFile, RoundTripsTheRealSensorFieldsOfIssue10) {
  // LP, GM2, fit quality and p-value, typed terms_tried / dropped, upper bounds and the Allan minimum: written by
  // to_json(FitFile) and read back by this module's readers.
  ChannelNoise noise;
  noise.channel = "gx";
  noise.units = "deg/s";
  NoiseModel& m = noise.fit.model;
  m.channel = "gx";
  m.units = "deg/s";
  m.set(Term::N, {Estimate{0.004, 0.0001, "deg/s*sqrt(s)"}});
  m.set(Term::GM, {{0.002, 0.0002, "deg/s"}, {3.5, 0.4, "s"}});
  m.set(Term::GM2, {{0.001, 0.0003, "deg/s"}, {250.0, 60.0, "s"}});
  m.set(Term::LP, {{42.0, 1.5, "Hz"}});
  m.sample_interval = 0.005;
  FitSummary& s = noise.fit.summary;
  s.good = false;
  s.p_value = 2.5e-6;
  s.reduced_chi2 = 8.4;
  s.terms_tried = TermSet::real_sensor();
  s.dropped = {{Term::Q, DropReason::not_supported, "chi^2 rises by 0.3"}, {Term::R, DropReason::vanished, "went to 0"}};
  noise.upper_bounds[Term::K] = UpperBound{3e-4, 120.0, 0.95, "deg/s/sqrt(s)"};
  noise.allan_minimum = AllanMinimum{0.0015, 40.0, 0.0012, 0.0019, 25.0, "deg/s", "taus with >= 8 averages"};
  FitFile file;
  file.input.rate_hz = 200.0;
  allan::AllanCurve curve;
  curve.channel = "gx";
  curve.units = "deg/s";
  file.results.push_back(fit_file_result(curve, "monotone", noise));
  const std::string text = to_json(file).dump(2);

  const auto models = read_fit_file(text, "issue10.json").models();
  ASSERT_EQ(models.size(), 1u);
  const NoiseModel& read = models.front();
  ASSERT_TRUE(read.has(Term::N) && read.has(Term::GM) && read.has(Term::GM2) && read.has(Term::LP));
  EXPECT_FALSE(read.has(Term::Q) || read.has(Term::B) || read.has(Term::K) || read.has(Term::R));
  EXPECT_DOUBLE_EQ(read.get(Term::GM2)->value, 0.001);
  EXPECT_DOUBLE_EQ(read.get(Term::GM2, parameter::correlation_time)->value, 250.0);
  EXPECT_DOUBLE_EQ(read.get(Term::GM2, parameter::correlation_time)->sigma, 60.0);
  EXPECT_DOUBLE_EQ(read.get(Term::GM, parameter::correlation_time)->value, 3.5);
  EXPECT_DOUBLE_EQ(read.get(Term::LP)->value, 42.0);
  EXPECT_DOUBLE_EQ(read.get(Term::LP)->sigma, 1.5);
  EXPECT_EQ(read.get(Term::LP)->units, "Hz");
  EXPECT_DOUBLE_EQ(read.sample_interval, 0.005);

  const NoiseFitContext context = read_fit_file(text, "issue10.json").context();
  ASSERT_TRUE(context.log_rate_hz);
  EXPECT_DOUBLE_EQ(*context.log_rate_hz, 200.0);
  ASSERT_EQ(context.channels.size(), 1u);
  const FitFileChannel& c = context.channels.front();
  EXPECT_EQ(c.channel, "gx");
  EXPECT_FALSE(c.good);
  EXPECT_DOUBLE_EQ(c.p_value, 2.5e-6);
  EXPECT_DOUBLE_EQ(c.reduced_chi2, 8.4);
  ASSERT_TRUE(c.terms_tried);
  EXPECT_EQ(to_string(*c.terms_tried), to_string(TermSet::real_sensor()));
  ASSERT_EQ(c.dropped.size(), 2u);
  EXPECT_EQ(c.dropped[0].term, Term::Q);
  EXPECT_EQ(c.dropped[0].why, DropReason::not_supported);
  EXPECT_EQ(c.dropped[1].term, Term::R);
  EXPECT_EQ(c.dropped[1].why, DropReason::vanished);
  EXPECT_EQ(c.dropped[1].reason, "went to 0");
  EXPECT_FALSE(c.upper_bounds.count(Term::N));
  ASSERT_TRUE(c.upper_bounds.count(Term::K));
  EXPECT_DOUBLE_EQ(c.upper_bounds.at(Term::K).value, 3e-4);
  EXPECT_DOUBLE_EQ(c.upper_bounds.at(Term::K).tau, 120.0);
  EXPECT_EQ(c.upper_bounds.at(Term::K).units, "deg/s/sqrt(s)");
  ASSERT_TRUE(c.allan_minimum);
  EXPECT_DOUBLE_EQ(c.allan_minimum->value, 0.0015);
  EXPECT_DOUBLE_EQ(c.allan_minimum->tau, 40.0);
  EXPECT_DOUBLE_EQ(c.allan_minimum->lo, 0.0012);
  EXPECT_DOUBLE_EQ(c.allan_minimum->hi, 0.0019);
  EXPECT_EQ(c.allan_minimum->rule, "taus with >= 8 averages");
  ASSERT_EQ(context.poor_fits().size(), 1u);
  EXPECT_EQ(context.poor_fits().front(), "gx (reduced chi^2 8.4)");

  // A file of the previous release has none of these fields: it reads with the defaults (no judgement).
  const std::string old_path = "test/data/previous_release/noise_fit.json";
  const NoiseFitContext old = read_fit_file(read_file(old_path), old_path).context();
  EXPECT_TRUE(old.poor_fits().empty());
  for (const FitFileChannel& channel : old.channels) EXPECT_FALSE(channel.allan_minimum) << channel.channel;
}

TEST(FitFile, AFileOfThePreviousReleaseStillReads) {
  // allan-variance --fit on data/mpu6050_6axis_30s_200hz.csv before schema_version existed.
  const std::string path = "test/data/previous_release/noise_fit.json";
  const auto models = read_fit_file(read_file(path), path).models();
  ASSERT_EQ(models.size(), 6u);
  const NoiseModel& gx = find_channel(models, "gx", path);
  EXPECT_EQ(gx.units, "deg/s");
  ASSERT_TRUE(gx.get(Term::N));
  EXPECT_GT(gx.get(Term::N)->value, 0.0);
}

TEST(FitFile, TheSchemaVersion1FileOfTheThesisGyroStillReads) {
  // Written by commit 3c538fc on ../shared/thesis/Gyroreadings.mat (test/data/schema_v1/README.md).
  const std::string path = "test/data/schema_v1/gyro_noise_fit.json";
  const auto models = read_fit_file(read_file(path), path).models();
  ASSERT_EQ(models.size(), 1u);
  const NoiseModel& gyro = find_channel(models, "GyroData", path);
  EXPECT_EQ(gyro.units, "deg/s");
  ASSERT_TRUE(gyro.get(Term::N));
  EXPECT_NEAR(gyro.get(Term::N)->value, 0.02195, 5e-5);  // README: N 0.02195 deg/s*sqrt(s) on this log
}

TEST(FitFile, RefusesANewerSchemaAndDuplicateKeys) {
  try {
    (void)read_fit_file(R"json({"schema_version": 2, "results": []})json", "new.json").models();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  try {
    (void)read_fit_file(R"json({"results": [{"channel": "gx", "channel": "gy"}]})json", "dup.json").models();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "dup.json");
    EXPECT_NE(std::string(e.what()).find("'channel' appears twice"), std::string::npos) << e.what();
  }
}

TEST(FitFile, ReadsTheSinusoidsBack) {
  // SIN (issue 19): each line's amplitude with its sigma, frequency and sample interval, so the model read back has
  // the Allan variance the writer's model had, at the taus where the sampled form differs from the continuous one.
  ChannelNoise noise;
  noise.channel = "ax";
  noise.units = "m/s^2";
  NoiseModel& m = noise.fit.model;
  m.channel = "ax";
  m.units = "m/s^2";
  m.set(Term::N, {Estimate{0.004, 0.0001, "m/s^2*sqrt(s)"}});
  m.sinusoids = {{{0.0064, 0.00003, "m/s^2"}, 0.56, 0.01}, {{0.002, 0.0004, "m/s^2"}, 21.3, 0.01}};
  FitFile file;
  allan::AllanCurve curve;
  curve.channel = "ax";
  curve.units = "m/s^2";
  file.results.push_back(fit_file_result(curve, "monotone", noise));
  const NoiseModel read = read_fit_file(to_json(file).dump(2), "sin.json").models().at(0);
  ASSERT_EQ(read.sinusoids.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(read.sinusoids[i].amplitude.value, m.sinusoids[i].amplitude.value);
    EXPECT_DOUBLE_EQ(read.sinusoids[i].amplitude.sigma, m.sinusoids[i].amplitude.sigma);
    EXPECT_EQ(read.sinusoids[i].amplitude.units, "m/s^2");
    EXPECT_DOUBLE_EQ(read.sinusoids[i].frequency, m.sinusoids[i].frequency);
    EXPECT_DOUBLE_EQ(read.sinusoids[i].sample_interval, 0.01);
  }
  for (double tau : {0.01, 0.03, 0.9, 1.7, 40.0}) EXPECT_DOUBLE_EQ(allan_variance(read, tau), allan_variance(m, tau));

  try {
    (void)read_fit_file(R"json({"results": [{"channel": "ax", "units": "m/s^2", "noise": {"fit": {"SIN": [
      {"amplitude": {"value": 0.01}, "frequency_hz": -0.5}]}}}]})json",
                        "neg.json")
        .models();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frequency_hz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imutk::noise
