#include "time_column.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "imutk/io/reader.hpp"

namespace imutk::io::detail {
namespace {

// The rows of a decimal time column as the row parser hands them over: `ticks` of 10^-digits seconds, the value
// being parsed from text with `digits` fraction digits, the first row's value as the origin.
struct Parsed {
  std::vector<double> seconds;
  std::vector<std::int64_t> raw;
  std::vector<TimeField> fields;
};

Parsed decimal_rows(const std::vector<std::int64_t>& ticks, int digits, const TimeScale& scale) {
  Parsed rows;
  for (const std::int64_t tick : ticks) {
    const double value = static_cast<double>(tick) / std::pow(10.0, digits);
    rows.seconds.push_back(((value - static_cast<double>(scale.whole)) - scale.rest) * scale.seconds_per_unit);
    rows.raw.push_back(tick * 32 + digits);
    rows.fields.push_back(TimeField::decimal);
  }
  return rows;
}

std::vector<double> decoded(const TimeColumn& column) {
  std::vector<double> out;
  column.for_each_block([&](std::span<const double> block) { out.insert(out.end(), block.begin(), block.end()); });
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

TEST(TimeColumn, SteadyDecimalClockIsOneRunAndDecodesBitForBit) {
  const TimeScale scale{0, 0.0, 1.0};
  std::vector<std::int64_t> ticks;
  for (std::int64_t i = 0; i < 20000; ++i) ticks.push_back(5 * i);  // 0.005 s steps printed with 3 decimals
  const Parsed rows = decimal_rows(ticks, 3, scale);
  TimeColumn column;
  column.set_scale(scale);
  const std::size_t half = ticks.size() / 2;  // two chunks: the runs join across them
  const auto first = std::span(rows.seconds).first(half), second = std::span(rows.seconds).subspan(half);
  column.append(encode_times(first, std::span(rows.raw).first(half), std::span(rows.fields).first(half), scale), first);
  column.append(encode_times(second, std::span(rows.raw).subspan(half), std::span(rows.fields).subspan(half), scale),
                second);
  EXPECT_EQ(column.size(), ticks.size());
  EXPECT_LT(column.stored_bytes(), 200u) << "one run, not 20000 doubles";
  EXPECT_TRUE(same_bits(decoded(column), rows.seconds));
  EXPECT_EQ(column.at(12345), rows.seconds[12345]);
}

TEST(TimeColumn, GapsStartNewRunsAndJitterKeepsTheDoubles) {
  const TimeScale scale{0, 0.25, 1.0};  // the first row read 0.25
  std::vector<std::int64_t> ticks;
  for (std::int64_t i = 0; i < 3000; ++i) ticks.push_back(25 + 10 * i + (i >= 1000 ? 500 : 0));  // a gap at row 1000
  const Parsed steady = decimal_rows(ticks, 2, scale);
  const EncodedTimes runs = encode_times(steady.seconds, steady.raw, steady.fields, scale);
  ASSERT_EQ(runs.runs.size(), 2u);
  EXPECT_EQ(runs.runs[0].count, 1000u);

  for (std::size_t i = 0; i < ticks.size(); ++i) ticks[i] += static_cast<std::int64_t>((i * 7919) % 5);  // jitter
  const Parsed jittered = decimal_rows(ticks, 2, scale);
  EXPECT_TRUE(encode_times(jittered.seconds, jittered.raw, jittered.fields, scale).runs.empty());
  TimeColumn column;
  column.set_scale(scale);
  column.append({}, jittered.seconds);
  EXPECT_TRUE(same_bits(decoded(column), jittered.seconds));
}

TEST(TimeColumn, RunIsKeptOnlyWhenItReproducesTheDoubles) {
  const TimeScale scale{0, 0.0, 1.0};
  Parsed rows = decimal_rows({0, 1, 2, 3}, 1, scale);
  rows.seconds[2] = std::nextafter(rows.seconds[2], 1.0);  // not what the tick decodes to
  EXPECT_TRUE(encode_times(rows.seconds, rows.raw, rows.fields, scale).runs.empty());
  rows = decimal_rows({0, 1, 2, 3}, 1, scale);
  rows.fields[1] = TimeField::other;  // an exponent: no tick
  EXPECT_TRUE(encode_times(rows.seconds, rows.raw, rows.fields, scale).runs.empty());
}

TEST(TimeColumn, IntegerNanosecondsKeepTheirPrecision) {
  const std::int64_t origin = 1700000000000000000;
  const TimeScale scale{origin, 0.0, 1e-9};
  std::vector<double> seconds;
  std::vector<std::int64_t> raw;
  for (std::int64_t i = 0; i < 5000; ++i) {
    raw.push_back(origin + 2500000 * i);
    seconds.push_back((static_cast<double>(raw.back() - origin) - 0.0) * 1e-9);
  }
  const std::vector<TimeField> fields(raw.size(), TimeField::integer);
  const EncodedTimes encoded = encode_times(seconds, raw, fields, scale);
  ASSERT_EQ(encoded.runs.size(), 1u);
  TimeColumn column;
  column.set_scale(scale);
  column.append(encoded, seconds);
  EXPECT_TRUE(same_bits(decoded(column), seconds));
}

TEST(TimeColumn, KeepCutsASegmentCountingFromItsFirstRow) {
  const TimeScale scale{0, 0.0, 1.0};
  std::vector<std::int64_t> ticks;
  for (std::int64_t i = 0; i < 100; ++i) ticks.push_back(i < 40 ? i : i + 30);
  const Parsed rows = decimal_rows(ticks, 1, scale);
  TimeColumn column;
  column.set_scale(scale);
  column.append(encode_times(rows.seconds, rows.raw, rows.fields, scale), rows.seconds);
  TimeColumn doubles(std::vector<double>(rows.seconds));
  column.keep(40, 60);
  doubles.keep(40, 60);
  std::vector<double> expected(rows.seconds.begin() + 40, rows.seconds.end());
  for (double& t : expected) t -= rows.seconds[40];
  EXPECT_TRUE(same_bits(decoded(column), expected));
  EXPECT_TRUE(same_bits(doubles.release(), expected));
  EXPECT_EQ(column.at(0), 0.0);
  EXPECT_TRUE(same_bits(column.release(), expected));
  EXPECT_TRUE(column.empty());
}

// Through the reader: a steady 200 Hz clock printed as loggers print it ("0", "0.005", ..., "1", "1.005") and
// one with a gap give the times that their text says, with the rate and the gap found.
TEST(TimeColumn, ReaderTimesAreTheTextsNumbers) {
  std::string text = "time,gx\n";
  for (int i = 0; i < 4000; ++i) {
    const int ms = 5 * i + (i >= 3000 ? 1000 : 0);
    std::string t = std::to_string(ms / 1000);
    if (ms % 1000 != 0) {
      std::string fraction = std::to_string(1000 + ms % 1000).substr(1);
      while (fraction.back() == '0') fraction.pop_back();
      t += "." + fraction;
    }
    text += t + "," + std::to_string(i % 7) + "\n";
  }
  ReadOptions options;
  options.keep_gaps = true;
  const ImuLog log = parse_text(text, "t.csv", options);
  ASSERT_EQ(log.time_s.size(), 4000u);
  EXPECT_EQ(log.time_s[1], 0.005);
  EXPECT_EQ(log.time_s[2999], 14.995);
  EXPECT_EQ(log.time_s[3000], 16.0);
  std::vector<double> steps;  // the median step by sorting, beside the reader's counting of the compact column
  for (std::size_t i = 0; i + 1 < log.time_s.size(); ++i) steps.push_back(log.time_s[i + 1] - log.time_s[i]);
  std::sort(steps.begin(), steps.end());
  const double median = steps[steps.size() / 2];  // 3999 steps: the middle one
  EXPECT_EQ(log.timing.median_step_s, median);
  EXPECT_EQ(log.rate_hz, 1.0 / median);
  EXPECT_EQ(log.breaks, (std::vector<std::size_t>{3000}));
}

}  // namespace
}  // namespace imutk::io::detail
