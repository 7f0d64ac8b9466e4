#include "finish.hpp"

#include <gtest/gtest.h>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {
namespace {

DecodedLog decoded(std::size_t n, double step) {
  DecodedLog log;
  log.source = "x.csv";
  Channel channel{"gx", "deg/s", {}};
  std::vector<double> time;
  for (std::size_t i = 0; i < n; ++i) {
    channel.samples.push_back(static_cast<double>(i));
    time.push_back(static_cast<double>(i) * step);
  }
  log.time_s = std::move(time);
  log.channels.push_back(channel);
  return log;
}

// `log` with its times changed by `edit`.
template <class Edit>
void edit_times(DecodedLog& log, Edit&& edit) {
  std::vector<double> time = log.time_s.release();
  edit(time);
  log.time_s = std::move(time);
}

TEST(Finish, RateFromMedianStep) {
  const auto log = finish_log(decoded(40, 0.005), {}, {});
  EXPECT_NEAR(log.rate_hz, 200.0, 1e-9);
  EXPECT_EQ(log.samples(), 40u);
  EXPECT_EQ(log.time_s.size(), 40u);
  EXPECT_TRUE(log.timing.has_time);
}

TEST(Finish, StatedRateMustAgreeWithinOnePercent) {
  ReadOptions options;
  options.rate_hz = 201.0;  // 0.5 %: accepted and used as stated
  EXPECT_DOUBLE_EQ(finish_log(decoded(40, 0.005), options, {}).rate_hz, 201.0);
  options.rate_hz = 100.0;
  try {
    (void)finish_log(decoded(40, 0.005), options, {});
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(error.problem().find("disagrees"), std::string::npos) << error.what();
    EXPECT_NE(error.problem().find("200"), std::string::npos) << error.what();
  }
}

TEST(Finish, NoTimeUsesStatedRateOrNone) {
  auto log = decoded(20, 1.0);
  log.time_s = TimeColumn();
  EXPECT_EQ(finish_log(log, {}, {}).rate_hz, 0.0);
  ReadOptions options;
  options.rate_hz = 95.0;
  const auto read = finish_log(log, options, {});
  EXPECT_EQ(read.rate_hz, 95.0);
  EXPECT_FALSE(read.timing.has_time);
  EXPECT_EQ(read.timing.segment_samples, 20u);
}

TEST(Finish, GapIsErrorNamingLineUnlessAccepted) {
  auto log = decoded(100, 1.0);
  edit_times(log, [](std::vector<double>& t) {
    for (std::size_t i = 60; i < 100; ++i) t[i] += 3.0;
  });  // gap before sample 60
  try {
    (void)finish_log(log, {}, [](std::size_t sample) { return sample + 2; });  // header on line 1
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "x.csv");
    EXPECT_EQ(error.line(), 62u);
    EXPECT_NE(error.problem().find("gap"), std::string::npos) << error.what();
  }
  ReadOptions options;
  options.accept_gaps = true;
  const auto cut = finish_log(log, options, {});
  EXPECT_EQ(cut.samples(), 60u);  // [0, 60) is longer than [60, 100)
  EXPECT_EQ(cut.timing.gaps, 1u);
  EXPECT_EQ(cut.timing.longest_gap_samples, 3u);
  EXPECT_EQ(cut.timing.segment_first_sample, 0u);
  EXPECT_EQ(cut.timing.segment_samples, 60u);
}

// Issue 21: gaps kept (allan-variance's default) keep every sample, say where the gaps are, and report them; a
// backwards step is still an error naming its line, and without keep_gaps a gap still is (--strict-gaps).
TEST(Finish, KeptGapsKeepEverySampleAndListTheGaps) {
  auto log = decoded(100, 0.5);
  edit_times(log, [](std::vector<double>& t) {
    for (std::size_t i = 30; i < 100; ++i) t[i] += 2.0;
  });  // 4 samples missing before sample 30
  edit_times(log, [](std::vector<double>& t) {
    for (std::size_t i = 80; i < 100; ++i) t[i] += 10.0;
  });                                                            // 20 before sample 80
  log.time_origin_s = 1.7e9;                                     // an epoch stamp
  ReadOptions options;
  options.keep_gaps = true;
  const auto kept = finish_log(log, options, {});
  EXPECT_EQ(kept.samples(), 100u);
  EXPECT_EQ(kept.breaks, (std::vector<std::size_t>{30, 80}));
  ASSERT_EQ(kept.timing.gap_list.size(), 2u);
  EXPECT_EQ(kept.timing.gap_list[0].sample, 30u);
  EXPECT_DOUBLE_EQ(kept.timing.gap_list[0].at_s, 14.5);
  EXPECT_DOUBLE_EQ(kept.timing.gap_list[0].length_s, 2.0);
  EXPECT_EQ(kept.timing.gap_list[0].missing_samples, 4u);
  EXPECT_EQ(kept.timing.gap_list[1].missing_samples, 20u);
  EXPECT_DOUBLE_EQ(kept.timing.total_gap_s, 12.0);
  EXPECT_DOUBLE_EQ(kept.timing.longest_gap_s, 10.0);
  EXPECT_TRUE(kept.has_times);
  EXPECT_DOUBLE_EQ(kept.first_time_s, 1.7e9);
  EXPECT_DOUBLE_EQ(kept.last_time_s, 1.7e9 + 99 * 0.5 + 12.0);
  EXPECT_DOUBLE_EQ(kept.duration_s(), 99 * 0.5 + 12.0) << "last - first, gaps included";

  EXPECT_THROW((void)finish_log(log, {}, {}), InputError);  // strict: today's refusal
  edit_times(log, [](std::vector<double>& t) { t[50] = t[49]; });  // a duplicate stamp is no gap
  try {
    (void)finish_log(log, options, [](std::size_t sample) { return sample + 2; });
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 52u) << error.what();  // the duplicate, not the gap before it
    EXPECT_NE(error.problem().find("duplicate timestamp"), std::string::npos) << error.what();
  }
}

TEST(Finish, DurationIsLastMinusFirstAndTimesOfACutSegmentAreItsOwn) {
  const auto plain = finish_log(decoded(40, 0.01), {}, {});
  EXPECT_NEAR(plain.duration_s(), 0.39, 1e-12) << "not 40 x 0.01";
  auto log = decoded(100, 1.0);
  edit_times(log, [](std::vector<double>& t) {
    for (std::size_t i = 30; i < 100; ++i) t[i] += 10.0;
  });
  log.time_origin_s = 500.0;
  ReadOptions options;
  options.accept_gaps = true;
  const auto cut = finish_log(log, options, {});
  EXPECT_DOUBLE_EQ(cut.first_time_s, 540.0);
  EXPECT_DOUBLE_EQ(cut.last_time_s, 609.0);
  auto untimed = decoded(20, 1.0);
  untimed.time_s = TimeColumn();
  options.rate_hz = 10.0;
  const auto no_time = finish_log(untimed, options, {});
  EXPECT_FALSE(no_time.has_times);
  EXPECT_DOUBLE_EQ(no_time.duration_s(), 2.0);
}

TEST(Finish, AcceptedGapKeepsLaterSegmentRebased) {
  auto log = decoded(100, 1.0);
  edit_times(log, [](std::vector<double>& t) {
    for (std::size_t i = 30; i < 100; ++i) t[i] += 10.0;
  });
  ReadOptions options;
  options.accept_gaps = true;
  const auto cut = finish_log(log, options, {});
  ASSERT_EQ(cut.samples(), 70u);
  EXPECT_EQ(cut.channels[0].samples.front(), 30.0);
  EXPECT_EQ(cut.time_s.front(), 0.0);
  EXPECT_EQ(cut.time_s.back(), 69.0);
}

TEST(Finish, BackwardStepWithoutLinesNamesSample) {
  auto log = decoded(50, 1.0);
  edit_times(log, [](std::vector<double>& t) { t[25] = 3.0; });
  try {
    (void)finish_log(log, {}, {});
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(error.problem().find("sample 26"), std::string::npos) << error.what();
    EXPECT_NE(error.problem().find("backwards"), std::string::npos) << error.what();
  }
}

TEST(Finish, TooFewSamples) {
  EXPECT_THROW((void)finish_log(decoded(15, 1.0), {}, {}), InputError);  // default minimum 16
  ReadOptions options;
  options.min_samples = 4;
  EXPECT_EQ(finish_log(decoded(15, 1.0), options, {}).samples(), 15u);
  auto log = decoded(40, 1.0);
  edit_times(log, [](std::vector<double>& t) {
    for (std::size_t i = 20; i < 40; ++i) t[i] += 5.0;
  });
  options.accept_gaps = true;
  options.min_samples = 30;
  try {
    (void)finish_log(log, options, {});
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(error.problem().find("longest continuous segment"), std::string::npos) << error.what();
  }
}

TEST(Finish, CanDropTime) {
  ReadOptions options;
  options.keep_time = false;
  const auto log = finish_log(decoded(40, 0.01), options, {});
  EXPECT_TRUE(log.time_s.empty());
  EXPECT_TRUE(log.timing.has_time);
  EXPECT_NEAR(log.rate_hz, 100.0, 1e-9);
}

TEST(Finish, OptionValidation) {
  ReadOptions options;
  options.rate_hz = -1;
  EXPECT_THROW(validate_options(options), UsageError);
  options.rate_hz.reset();
  options.scale = 0.0;
  EXPECT_THROW(validate_options(options), UsageError);
  options.scale = 2.0;
  options.channel_scale["gx"] = 0.5;
  EXPECT_NO_THROW(validate_options(options));
  EXPECT_EQ(scale_for(options, "gx"), 0.5);
  EXPECT_EQ(scale_for(options, "gy"), 2.0);
}

}  // namespace
}  // namespace imutk::io::detail
