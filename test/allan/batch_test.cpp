#include "imutk/allan/batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "imutk/allan/estimators.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/allan/taus.hpp"
#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

std::vector<double> white(std::size_t n, double offset, unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> v(n);
  for (auto& x : v) x = offset + noise(engine);
  return v;
}

TEST(Batch, EqualsOneCallPerChannelAndDeviation) {
  const std::vector<std::vector<double>> data = {white(30000, 0.0, 1), white(30000, 9.81, 2), white(20000, -3.0, 3)};
  std::vector<ChannelInput> channels;
  const char* names[] = {"gx", "az", "angle"};
  for (std::size_t c = 0; c < data.size(); ++c)
    channels.push_back({names[c], c == 1 ? "m/s^2" : "deg/s", data[c], 200.0, c == 2 ? DataType::angle : DataType::rate});
  BatchOptions options;
  options.deviations = {Deviation::oadev, Deviation::mdev, Deviation::totdev};
  options.taus = TauGrid::parse("decade");
  options.threads = 2;
  std::mutex mutex;
  std::vector<double> fractions;
  const auto curves = compute_all(channels, options, [&](double fraction, std::string_view stage) {
    const std::lock_guard lock(mutex);
    fractions.push_back(fraction);
    EXPECT_FALSE(stage.empty());
  });
  ASSERT_EQ(curves.size(), 9u);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    for (std::size_t d = 0; d < options.deviations.size(); ++d) {
      const AllanCurve& curve = curves[c * 3 + d];
      EXPECT_EQ(curve.channel, names[c]);
      EXPECT_EQ(curve.units, channels[c].units);
      EXPECT_EQ(curve.deviation, options.deviations[d]);
      const std::size_t phase_size = data[c].size() + (channels[c].type == DataType::rate ? 1 : 0);
      const auto factors = averaging_factors("decade", 200.0, max_averaging_factor(options.deviations[d], phase_size),
                                             data[c].size());
      const AllanCurve single = compute(data[c], 200.0, channels[c].type, options.deviations[d], factors);
      ASSERT_EQ(curve.points.size(), single.points.size());
      for (std::size_t i = 0; i < single.points.size(); ++i) {
        EXPECT_EQ(curve.points[i].dev, single.points[i].dev);
        EXPECT_EQ(curve.points[i].hi, single.points[i].hi);
        EXPECT_EQ(curve.points[i].alpha, single.points[i].alpha);
      }
    }
  }
  ASSERT_FALSE(fractions.empty());
  EXPECT_DOUBLE_EQ(*std::max_element(fractions.begin(), fractions.end()), 1.0);
  for (const double f : fractions) EXPECT_GT(f, 0.0);
}

// The consuming form (issue 25) gives the const form's curves to the bit, for rate channels (integrated in place),
// a rate channel with gaps (integrated per worker) and an angle channel (used as it is), and leaves the rate
// channels' phase in their buffers.
TEST(Batch, ConsumingFormEqualsTheConstFormBitForBit) {
  const std::vector<std::vector<double>> data = {white(40000, 9.81, 4), white(30000, 0.5, 5), white(30000, 0.0, 6),
                                                 white(20000, -3.0, 7)};
  const std::vector<std::size_t> breaks = {7000, 19000};
  std::vector<ChannelInput> channels;
  const char* names[] = {"az", "gx", "gaps", "angle"};
  for (std::size_t c = 0; c < data.size(); ++c)
    channels.push_back({names[c], "deg/s", data[c], 100.0, c == 3 ? DataType::angle : DataType::rate,
                        c == 2 ? std::span<const std::size_t>(breaks) : std::span<const std::size_t>()});
  BatchOptions options;
  options.deviations = {Deviation::oadev, Deviation::hdev, Deviation::totdev};
  options.threads = 2;
  const auto expected = compute_all(channels, options);
  std::vector<std::vector<double>> samples(data);
  const auto curves = compute_all(channels, std::move(samples), options);
  ASSERT_EQ(curves.size(), expected.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    EXPECT_EQ(curves[i].channel, expected[i].channel);
    ASSERT_EQ(curves[i].points.size(), expected[i].points.size()) << i;
    for (std::size_t k = 0; k < curves[i].points.size(); ++k) {
      const AllanPoint& a = curves[i].points[k];
      const AllanPoint& b = expected[i].points[k];
      EXPECT_TRUE(a.tau == b.tau && a.dev == b.dev && a.lo == b.lo && a.hi == b.hi && a.alpha == b.alpha &&
                  a.edf == b.edf && a.n == b.n)
          << names[i / 3] << " " << to_string(curves[i].deviation) << " point " << k;
    }
  }
  EXPECT_EQ(samples[0], rate_to_phase(data[0], 100.0));  // NOLINT(bugprone-use-after-move): documented contents
  EXPECT_EQ(samples[2], data[2]);                        // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(samples[3], data[3]);                        // NOLINT(bugprone-use-after-move)

  std::vector<std::vector<double>> too_few(data.begin(), data.begin() + 2);
  EXPECT_THROW((void)compute_all(channels, std::move(too_few), options), UsageError);
}

// The consuming form's hook (issue 25: allan-variance --fit takes its spectra there) sees every channel's own samples,
// not yet integrated, once the checks have passed; a refused batch never calls it.
TEST(Batch, BeforeConsumingSeesTheSamplesAfterTheChecks) {
  const std::vector<std::vector<double>> data = {white(5000, 1.0, 8), white(5000, -2.0, 9)};
  const std::vector<ChannelInput> channels = {{"gx", "deg/s", data[0], 100.0, DataType::rate},
                                              {"gy", "deg/s", data[1], 100.0, DataType::rate}};
  int calls = 0;
  const BeforeConsuming check_samples = [&](const std::vector<ChannelInput>& seen) {
    ++calls;
    ASSERT_EQ(seen.size(), 2u);
    for (std::size_t c = 0; c < seen.size(); ++c)
      EXPECT_TRUE(std::equal(seen[c].samples.begin(), seen[c].samples.end(), data[c].begin(), data[c].end())) << c;
  };
  std::vector<std::vector<double>> samples(data);
  (void)compute_all(channels, std::move(samples), {}, {}, check_samples);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(samples[1], rate_to_phase(data[1], 100.0));  // NOLINT(bugprone-use-after-move): documented contents

  std::vector<std::vector<double>> refused(data);
  refused[1][17] = 1e200;
  EXPECT_THROW((void)compute_all(channels, std::move(refused), {}, {}, check_samples), InputError);
  EXPECT_EQ(calls, 1);
}

TEST(Batch, ChecksEverythingBeforeWorking) {
  const auto data = white(1000, 0.0, 4);
  std::vector<ChannelInput> channels = {{"gx", "", data, 100.0, DataType::rate}};
  BatchOptions options;
  EXPECT_THROW((void)TauGrid::parse("log:x"), UsageError);
  options.taus = TauGrid::parse("20");  // needs m = 2000 > 500
  EXPECT_THROW((void)compute_all(channels, options), UsageError);
  options.taus = TauGrid::parse("octave");
  options.deviations.clear();
  EXPECT_THROW((void)compute_all(channels, options), UsageError);
  options.deviations = {Deviation::hdev};
  channels[0].rate_hz = 0.0;
  EXPECT_THROW((void)compute_all(channels, options), UsageError);
  const std::vector<double> tiny = {1.0};
  channels = {{"gx", "", tiny, 100.0, DataType::rate}};
  EXPECT_THROW((void)compute_all(channels, options), InputError);
}

TEST(Batch, ErrorsInsideJobsReachTheCaller) {
  const auto data = white(1000, 0.0, 5);
  const std::vector<ChannelInput> channels = {{"gx", "", data, 100.0, DataType::rate},
                                              {"gy", "", data, 100.0, DataType::rate}};
  BatchOptions options;
  options.deviation.confidence = 2.0;  // checked inside each job
  options.threads = 2;
  EXPECT_THROW((void)compute_all(channels, options), UsageError);
}

}  // namespace
// Finding 18 of issue 13: values of +-1e308 gave inf deviations, printed as "dev": null with exit 0.
TEST(Batch, ValuesWhoseSquaresOverflowAreRefused) {
  std::vector<double> samples(100, 1.0);
  samples[41] = -1e308;
  BatchOptions options;
  options.deviations = {Deviation::oadev};
  try {
    (void)compute_all({{"gx", "deg/s", samples, 100.0, DataType::rate}}, options, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("channel gx: sample 42 (-1e+308) is beyond the +-1e100"),
              std::string::npos)
        << error.what();
  }
  samples[41] = 1e100;  // the limit itself computes
  const auto curves = compute_all({{"gx", "deg/s", samples, 100.0, DataType::rate}}, options, {});
  EXPECT_TRUE(std::isfinite(curves[0].points[0].dev));
}

}  // namespace imutk::allan
