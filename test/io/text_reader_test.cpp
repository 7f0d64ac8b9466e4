#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

// n rows "t,gx,gy" at 100 Hz (t in seconds), gx = i, gy = -i/2.
std::string csv_rows(std::size_t n, const std::string& header = "t,gx,gy\n", char delimiter = ',') {
  std::ostringstream text;
  text << header;
  for (std::size_t i = 0; i < n; ++i)
    text << static_cast<double>(i) * 0.01 << delimiter << i << delimiter << -static_cast<double>(i) / 2 << "\n";
  return text.str();
}

ReadOptions small() {
  ReadOptions options;
  options.min_samples = 2;
  return options;
}

InputError input_error(const std::string& text, const ReadOptions& options = small()) {
  try {
    (void)parse_text(text, "f.csv", options);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for:\n" << text.substr(0, 200);
  return InputError("none");
}

// Issue 21: quoted header fields per RFC 4180 (a delimiter inside quotes does not split, "" is one quote), and
// quoted data fields: numbers read inside their quotes, a text column holding the delimiter skipped whole.
TEST(TextReader, QuotedFieldsFollowRfc4180) {
  const ImuLog log = parse_text(csv_rows(50, "t,\"c,d\",\"a\"\"b\"\n"), "f.csv", small());
  ASSERT_EQ(log.channels.size(), 2U);
  EXPECT_EQ(log.channels[0].name, "c,d");
  EXPECT_EQ(log.channels[1].name, "a\"b");
  EXPECT_EQ(log.channels[1].samples[3], -1.5);
  std::ostringstream quoted;
  quoted << "t;\"g;x [deg/s]\";note\n";
  for (int i = 0; i < 40; ++i) quoted << '"' << i * 0.01 << "\";\"" << i << "\";\"said \"\"a;b\"\"\"\n";
  const ImuLog semicolons = parse_text(quoted.str(), "q.csv", small());
  ASSERT_EQ(semicolons.channels.size(), 1U);
  EXPECT_EQ(semicolons.channels[0].name, "g;x");
  EXPECT_EQ(semicolons.channels[0].units, "deg/s");
  EXPECT_EQ(semicolons.channels[0].samples[39], 39.0);
  EXPECT_NEAR(semicolons.rate_hz, 100.0, 1e-6);
  EXPECT_EQ(semicolons.skipped_columns.size(), 1U);
  // A quote left open in a data row is named, not read as a shorter row.
  const InputError open = input_error("t,gx,note\n0,1,\"x\n0.01,2,y\n0.02,3,z\n");
  EXPECT_EQ(open.line(), 2U);
  EXPECT_NE(std::string(open.what()).find("closing quote"), std::string::npos) << open.what();
}

TEST(TextReader, CommaHeaderWithTimeColumn) {
  const auto log = parse_text(csv_rows(50), "f.csv", small());
  EXPECT_EQ(log.source, "f.csv");
  ASSERT_EQ(log.channels.size(), 2u);
  EXPECT_EQ(log.channels[0].name, "gx");
  EXPECT_EQ(log.channels[1].name, "gy");
  EXPECT_EQ(log.samples(), 50u);
  EXPECT_EQ(log.channels[0].samples[49], 49.0);
  EXPECT_EQ(log.channels[1].samples[7], -3.5);
  EXPECT_NEAR(log.rate_hz, 100.0, 1e-9);
  ASSERT_EQ(log.time_s.size(), 50u);
  EXPECT_NEAR(log.time_s[10], 0.1, 1e-15);
  EXPECT_TRUE(log.timing.has_time);
  EXPECT_EQ(log.timing.gaps, 0u);
}

TEST(TextReader, DetectsEveryDelimiter) {
  for (const char delimiter : {',', '\t', ';', ' '}) {
    std::string header = std::string("time") + delimiter + "a" + delimiter + "b\n";
    const auto log = parse_text(csv_rows(20, header, delimiter), "f", small());
    ASSERT_EQ(log.channels.size(), 2u) << "delimiter " << int(delimiter);
    EXPECT_EQ(log.channels[1].samples[4], -2.0);
    EXPECT_NEAR(log.rate_hz, 100.0, 1e-9);
  }
}

TEST(TextReader, MultipleSpacesTabsAndPaddingAroundDelimiters) {
  const auto spaces = parse_text("  t    x\t y\n0   1.5  -2\n1 \t 2.5   -3  \n", "f", small());
  ASSERT_EQ(spaces.channels.size(), 2u);
  EXPECT_EQ(spaces.channels[0].samples, (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(spaces.channels[1].samples, (std::vector<double>{-2, -3}));
  const auto padded = parse_text("t , x\n0 , +1e3\n1 ,  .5 \n", "f", small());
  EXPECT_EQ(padded.channels[0].samples, (std::vector<double>{1000, 0.5}));
}

TEST(TextReader, NoHeaderNamesColumnsAndSingleColumnJustWorks) {
  const auto log = parse_text("1,2,3\n4,5,6\n", "f", small());
  ASSERT_EQ(log.channels.size(), 3u);  // no header: no time column found by name
  EXPECT_EQ(log.channels[0].name, "c1");
  EXPECT_EQ(log.channels[2].name, "c3");
  EXPECT_EQ(log.channels[2].samples, (std::vector<double>{3, 6}));
  EXPECT_FALSE(log.timing.has_time);
  EXPECT_EQ(log.rate_hz, 0.0);

  const auto stable32 = parse_text("# a Stable32 phase file\r\n#\r\n1.5e-9\r\n-2.25e-9\r\n\r\n3e-9\r\n", "p.dat", small());
  ASSERT_EQ(stable32.channels.size(), 1u);
  EXPECT_EQ(stable32.channels[0].name, "c1");
  EXPECT_EQ(stable32.channels[0].samples, (std::vector<double>{1.5e-9, -2.25e-9, 3e-9}));
  ReadOptions options = small();
  options.time_column = "c1";
  const auto timed = parse_text("0 5\n0.5 6\n1 7\n", "f", options);
  EXPECT_NEAR(timed.rate_hz, 2.0, 1e-12);
  EXPECT_EQ(timed.channels[0].name, "c2");
}

TEST(TextReader, EurocHeaderWithHashAndUnits) {
  std::string text = "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],a_RS_S_x [m s^-2]\n";
  const long long start = 1403636579758555392LL;
  for (int i = 0; i < 30; ++i)
    text += std::to_string(start + i * 5000000LL) + "," + std::to_string(0.01 * i) + ",-0.1,9.81\n";
  const auto log = parse_text(text, "imu0.csv", small());
  ASSERT_EQ(log.channels.size(), 3u);
  EXPECT_EQ(log.channels[0].name, "w_RS_S_x");
  EXPECT_EQ(log.channels[0].units, "rad s^-1");
  EXPECT_EQ(log.channels[2].units, "m s^-2");
  // Integer nanoseconds since the epoch lose nothing: exact 5 ms steps, zero jitter.
  EXPECT_EQ(log.time_s[1], 0.005);
  EXPECT_EQ(log.time_s[29], 145000000 * 1e-9);
  EXPECT_LT(log.timing.jitter_rms_s, 1e-15);  // parsed as doubles, 1.4e18 ns would jitter by ~1e-7 s
  EXPECT_NEAR(log.rate_hz, 200.0, 1e-9);
}

TEST(TextReader, CommentLinesAnywhereAndCommentNotTakenAsHeader) {
  const auto log = parse_text("# recorded on the bench\nt,x\n0,1\n# pause\n\n1,2\n   \n2,3\n", "f", small());
  EXPECT_EQ(log.channels[0].samples, (std::vector<double>{1, 2, 3}));
  // A comment that is not "#<time name>" stays a comment even with the right number of fields.
  const auto plain = parse_text("# x, y\n1,2\n3,4\n", "f", small());
  EXPECT_EQ(plain.channels[0].name, "c1");
}

TEST(TextReader, TimeUnitsFromBracketsNameSuffixAndOption) {
  EXPECT_NEAR(parse_text("time [ms],x\n0,1\n5,2\n10,3\n", "f", small()).rate_hz, 200.0, 1e-9);
  EXPECT_NEAR(parse_text("time_us,x\n0,1\n5000,2\n10000,3\n", "f", small()).rate_hz, 200.0, 1e-9);
  ReadOptions options = small();
  options.time_unit = TimeUnit::ms;
  EXPECT_NEAR(parse_text("t,x\n0,1\n5,2\n10,3\n", "f", options).rate_hz, 200.0, 1e-9);
  options.time_unit = TimeUnit::s;  // the option overrides the header
  EXPECT_NEAR(parse_text("time [ms],x\n0,1\n5,2\n10,3\n", "f", options).rate_hz, 0.2, 1e-12);
  const auto error = input_error("time [min],x\n0,1\n1,2\n");
  EXPECT_EQ(error.line(), 1u);
  EXPECT_NE(error.problem().find("min"), std::string::npos);
}

TEST(TextReader, TimeColumnChosenByOptionOrNone) {
  ReadOptions options = small();
  options.time_column = "stamp";
  const auto log = parse_text("stamp,t,x\n0,7,1\n0.1,8,2\n0.2,9,3\n", "f", options);
  EXPECT_NEAR(log.rate_hz, 10.0, 1e-9);
  ASSERT_EQ(log.channels.size(), 2u);  // "t" is an ordinary channel now
  EXPECT_EQ(log.channels[0].name, "t");
  options.time_column = "none";
  const auto untimed = parse_text("t,x\n0,1\n1,2\n", "f", options);
  EXPECT_EQ(untimed.channels.size(), 2u);
  EXPECT_FALSE(untimed.timing.has_time);
  options.time_column = "#timestamp";  // EuRoC's name as written in the file
  EXPECT_NEAR(parse_text("#timestamp [ns],x\n0,1\n1000000,2\n", "f", options).rate_hz, 1000.0, 1e-9);
  options.time_column = "clock";
  const auto error = input_error("t,x\n0,1\n1,2\n", options);
  EXPECT_NE(error.problem().find("'clock'"), std::string::npos);
  EXPECT_NE(error.problem().find("t, x"), std::string::npos);
}

TEST(TextReader, ColumnSelectionInOrderAndUnknownColumnListsAvailable) {
  ReadOptions options = small();
  options.columns = {"gy", "gx"};
  const auto log = parse_text(csv_rows(10), "f", options);
  ASSERT_EQ(log.channels.size(), 2u);
  EXPECT_EQ(log.channels[0].name, "gy");
  EXPECT_EQ(log.channels[1].samples[3], 3.0);
  options.columns = {"gz"};
  const auto error = input_error(csv_rows(10), options);
  EXPECT_NE(error.problem().find("'gz'"), std::string::npos) << error.what();
  EXPECT_NE(error.problem().find("t, gx, gy"), std::string::npos) << error.what();
  options.columns = {"gx", "gx"};
  EXPECT_THROW((void)parse_text(csv_rows(10), "f", options), UsageError);
}

TEST(TextReader, UnselectedColumnsAreNotParsed) {
  ReadOptions options = small();
  options.columns = {"x"};
  const auto log = parse_text("t,x,note\n0,1,ok\n1,2,n/a\n", "f", options);
  EXPECT_EQ(log.channels[0].samples, (std::vector<double>{1, 2}));
}

TEST(TextReader, TextColumnsSkippedByDefaultAndReported) {
  const auto log = parse_text("t,date,x\n0,2024-01-01,1\n1,2024-01-01,2\n", "f", small());
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.channels[0].name, "x");
  EXPECT_EQ(log.skipped_columns, (std::vector<std::string>{"date"}));
  const auto error = input_error("t,date,x\n0,2024,1\n1,2024-01-02,2\n");  // numeric in the first row: a channel
  EXPECT_EQ(error.line(), 3u);
  EXPECT_EQ(error.column(), 2u);
}

TEST(TextReader, ScalesAndUnits) {
  ReadOptions options = small();
  options.scale = 0.5;
  options.channel_scale["gy"] = 1.0 / 131.0;
  options.units = "deg/s";
  const auto log = parse_text(csv_rows(10, "t,gx [counts],gy [counts]\n"), "f", options);
  EXPECT_EQ(log.channels[0].samples[4], 2.0);
  EXPECT_EQ(log.channels[1].samples[4], -2.0 / 131.0);
  EXPECT_EQ(log.channels[0].units, "deg/s");
  EXPECT_EQ(log.channels[1].units, "deg/s");
  const auto header_units = parse_text(csv_rows(10, "t,gx [counts],gy\n"), "f", small());
  EXPECT_EQ(header_units.channels[0].units, "counts");
  EXPECT_EQ(header_units.channels[1].units, "");
  options.channel_scale["gz"] = 2.0;
  const auto error = input_error(csv_rows(10), options);
  EXPECT_NE(error.problem().find("gz"), std::string::npos) << error.what();
}

TEST(TextReader, NonNumericFieldNamesLineColumnAndText) {
  auto text = csv_rows(20);
  text += "0.2,12,abc\n";
  const auto error = input_error(text);
  EXPECT_EQ(error.file(), "f.csv");
  EXPECT_EQ(error.line(), 22u);
  EXPECT_EQ(error.column(), 3u);
  EXPECT_NE(error.problem().find("\"abc\""), std::string::npos) << error.what();
  EXPECT_NE(error.problem().find("gy"), std::string::npos) << error.what();
  EXPECT_EQ(input_error("t,x\n0,1\n1,2x\n").column(), 2u);
  EXPECT_NE(input_error("t,x,y\n0,1,2\n1,,3\n").problem().find("empty field"), std::string::npos);
}

TEST(TextReader, NanAndInfAreRejected) {
  for (const char* bad : {"nan", "NaN", "inf", "-Infinity", "1e400"}) {
    const auto error = input_error(std::string("t,x\n0,1\n1,") + bad + "\n2,3\n");
    EXPECT_EQ(error.line(), 3u) << bad;
    EXPECT_EQ(error.column(), 2u) << bad;
    EXPECT_NE(error.problem().find("finite"), std::string::npos) << error.what();
  }
  EXPECT_EQ(input_error("t,x\nnan,1\n1,2\n").column(), 1u);  // in the time column too
}

TEST(TextReader, RaggedRows) {
  const auto short_row = input_error("t,x,y\n0,1,2\n1,2\n2,3,4\n");
  EXPECT_EQ(short_row.line(), 3u);
  EXPECT_NE(short_row.problem().find("ragged"), std::string::npos) << short_row.what();
  const auto long_row = input_error("t,x,y\n0,1,2\n1,2,3,4\n");
  EXPECT_EQ(long_row.line(), 3u);
  EXPECT_EQ(long_row.column(), 4u);
  EXPECT_EQ(input_error("1 2 3\n4 5\n").line(), 2u);
}

TEST(TextReader, EmptyHeaderOnlyAndTooShort) {
  EXPECT_NE(input_error("").problem().find("empty"), std::string::npos);
  EXPECT_NE(input_error("# only\n\n").problem().find("no data"), std::string::npos);
  EXPECT_NE(input_error("t,gx,gy\n").problem().find("header only"), std::string::npos);
  EXPECT_NE(input_error("#timestamp [ns],x\n").problem().find("header only"), std::string::npos);
  const auto error = input_error(csv_rows(15), ReadOptions{});
  EXPECT_NE(error.problem().find("only 15 samples"), std::string::npos) << error.what();
  EXPECT_EQ(parse_text(csv_rows(16), "f").samples(), 16u);
}

TEST(TextReader, DuplicateColumnNames) {
  const auto error = input_error("t,x,x\n0,1,2\n1,2,3\n");
  EXPECT_EQ(error.line(), 1u);
  EXPECT_EQ(error.column(), 3u);
}

TEST(TextReader, OnlyTimeColumnIsError) {
  EXPECT_NE(input_error("t\n0\n1\n").problem().find("besides the time"), std::string::npos);
}

TEST(TextReader, GapAndBackwardStepNameTheFileLine) {
  std::string text = "# bench log\nt,x\n";
  for (int i = 0; i < 40; ++i) text += std::to_string(i < 25 ? i : i + 4) + ",1\n";
  const auto gap = input_error(text);
  EXPECT_EQ(gap.line(), 28u);  // sample 26 (index 25) is on line 3 + 25
  EXPECT_NE(gap.problem().find("gap"), std::string::npos) << gap.what();
  ReadOptions options = small();
  options.accept_gaps = true;
  const auto log = parse_text(text, "f", options);
  EXPECT_EQ(log.samples(), 25u);
  EXPECT_EQ(log.timing.gaps, 1u);
  EXPECT_EQ(log.timing.longest_gap_samples, 4u);
  EXPECT_NEAR(log.timing.longest_gap_s, 4.0, 1e-12);

  const auto backwards = input_error("t,x\n0,1\n1,1\n2,1\n1.5,1\n2.5,1\n3.5,1\n");
  EXPECT_EQ(backwards.line(), 5u);
  EXPECT_NE(backwards.problem().find("backwards"), std::string::npos) << backwards.what();
  const auto duplicate = input_error("t,x\n0,1\n1,1\n1,1\n2,1\n3,1\n");
  EXPECT_NE(duplicate.problem().find("duplicate"), std::string::npos) << duplicate.what();
}

TEST(TextReader, ByteOrderMarkAndCrLf) {
  const auto log = parse_text("\xEF\xBB\xBFtime [s];gx [deg/s]\r\n0;1\r\n0.5;2\r\n1;3\r\n", "f", small());
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.channels[0].name, "gx");
  EXPECT_EQ(log.channels[0].units, "deg/s");
  EXPECT_EQ(log.channels[0].samples, (std::vector<double>{1, 2, 3}));
  EXPECT_NEAR(log.rate_hz, 2.0, 1e-12);
}

TEST(TextReader, AcceptedBackwardStepKeepsLongestSegmentAndCanDropTime) {
  std::string text = "t,x\n";
  for (int i = 0; i < 10; ++i) text += std::to_string(i) + "," + std::to_string(i) + "\n";
  for (int i = 0; i < 30; ++i) text += std::to_string(5 + i) + "," + std::to_string(100 + i) + "\n";  // restarts at 5
  ReadOptions options = small();
  options.accept_gaps = true;
  options.keep_time = false;
  const auto log = parse_text(text, "f", options);
  EXPECT_EQ(log.timing.non_increasing, 1u);
  EXPECT_EQ(log.timing.segment_first_sample, 10u);
  ASSERT_EQ(log.samples(), 30u);
  EXPECT_EQ(log.channels[0].samples.front(), 100.0);
  EXPECT_TRUE(log.time_s.empty());
  EXPECT_NEAR(log.rate_hz, 1.0, 1e-12);
}

TEST(TextReader, RateOptionAgreesOrFails) {
  ReadOptions options = small();
  options.rate_hz = 100.5;
  EXPECT_EQ(parse_text(csv_rows(20), "f", options).rate_hz, 100.5);
  options.rate_hz = 50.0;
  EXPECT_NE(input_error(csv_rows(20), options).problem().find("1 %"), std::string::npos);
  options.rate_hz = 95.0;
  options.time_column = "none";
  EXPECT_EQ(parse_text(csv_rows(20), "f", options).rate_hz, 95.0);
}

TEST(TextReader, ManyChunksParseInParallelInOrder) {
  // Over 8 MB so that several chunks are parsed by different threads; comments in between shift lines.
  std::string text = "t,a,b\n";
  const std::size_t n = 600000;
  text.reserve(n * 30);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 100000 == 0) text += "# marker\n";
    text += std::to_string(i) + "," + std::to_string(i % 977) + "," + std::to_string(-static_cast<long>(i)) + "\n";
  }
  std::size_t progress_calls = 0;
  ReadOptions options;
  options.progress = [&](double fraction, std::string_view) {
    EXPECT_GT(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    ++progress_calls;
  };
  const auto log = parse_text(text, "big", options);
  ASSERT_EQ(log.samples(), n);
  EXPECT_GE(progress_calls, 2u);
  for (std::size_t i = 0; i < n; i += 7919) {
    ASSERT_EQ(log.channels[0].samples[i], static_cast<double>(i % 977)) << i;
    ASSERT_EQ(log.channels[1].samples[i], -static_cast<double>(i)) << i;
    ASSERT_EQ(log.time_s[i], static_cast<double>(i)) << i;
  }
  // An error far into the file is reported at its own line.
  const std::size_t bad_row = 500000;
  const std::size_t at = text.find("\n" + std::to_string(bad_row) + ",");
  std::string broken = text;
  broken.replace(at + 1, std::to_string(bad_row).size(), "x");
  const auto error = input_error(broken, options);
  EXPECT_EQ(error.line(), 1 + 6 + bad_row + 1);  // header, 6 markers before it, rows before it
  EXPECT_EQ(error.column(), 1u);
}

// The reader's text buffers grow keeping what they hold: a header longer than the first read (64 KiB), and a data
// line longer than a block (4 MiB) in the middle of the rows, whose number and the rows around it read whole.
TEST(TextReader, LinesLongerThanTheBuffersReadWhole) {
  const std::string wide_name(100000, 'g');
  std::string text = "t," + wide_name + "\n";
  for (int i = 0; i < 200000; ++i) text += std::to_string(i) + "," + std::to_string(i % 13) + ".25\n";
  text += "200000," + std::string(5 << 20, '0') + "7.5\n";  // 7.5 behind five million leading zeros
  for (int i = 200001; i < 300000; ++i) text += std::to_string(i) + "," + std::to_string(i % 13) + ".25\n";
  const auto log = parse_text(text, "long.csv");
  ASSERT_EQ(log.samples(), 300000u);
  EXPECT_EQ(log.channels[0].name, wide_name);
  EXPECT_EQ(log.channels[0].samples[199999], 199999 % 13 + 0.25);
  EXPECT_EQ(log.channels[0].samples[200000], 7.5);
  EXPECT_EQ(log.channels[0].samples[200001], 200001 % 13 + 0.25);
  EXPECT_EQ(log.time_s[299999], 299999.0);
}

TEST(TextReader, DecimalsParseCorrectlyRounded) {
  // Plain decimals of every length up to 19 digits (the reader's exact fast path) and beyond, against strtod.
  std::mt19937_64 rng(5);
  std::string text = "x\n";
  std::vector<std::string> fields;
  for (int i = 0; i < 20000; ++i) {
    const int decimals = static_cast<int>(rng() % 21);
    const double value = std::ldexp(static_cast<double>(rng() >> 11), -static_cast<int>(rng() % 60)) *
                         ((rng() & 1) ? -1.0 : 1.0);
    char buffer[400];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    fields.emplace_back(buffer);
    text += fields.back() + "\n";
  }
  const auto log = parse_text(text, "f", small());
  ASSERT_EQ(log.samples(), fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i)
    ASSERT_EQ(log.channels[0].samples[i], std::strtod(fields[i].c_str(), nullptr)) << fields[i];
}

TEST(TextReader, ReadsFilesAndStandardInput) {
  test::TempDir dir;
  std::ofstream(dir / "log.csv") << csv_rows(30);
  const auto log = read_text(dir / "log.csv", small());
  EXPECT_EQ(log.samples(), 30u);
  EXPECT_EQ(log.source, (dir / "log.csv").string());
  EXPECT_THROW((void)read_text(dir / "absent.csv"), IoError);
  try {
    std::ofstream(dir / "bad.csv") << "t,x\n0,1\n1,q\n";
    (void)read_text(dir / "bad.csv", small());
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), (dir / "bad.csv").string());
  }

  // "-" reads standard input: point fd 0 at a file for the call.
  std::FILE* input = std::freopen((dir / "log.csv").c_str(), "rb", stdin);
  ASSERT_NE(input, nullptr);
  const auto piped = read_text("-", small());
  EXPECT_EQ(piped.source, "-");
  EXPECT_EQ(piped.samples(), 30u);
  EXPECT_NEAR(piped.rate_hz, 100.0, 1e-9);
}

TEST(TextReader, StablePhaseDat) {
  IMUTK_REQUIRE_SHARED(path, "reference/stable32/phasedat/PHASE.DAT");
  const auto log = read_text(path);
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.channels[0].name, "c1");
  EXPECT_FALSE(log.timing.has_time);
  EXPECT_EQ(log.channels[0].samples[0], 0.0);
  EXPECT_EQ(log.channels[0].samples[1], 8.511601033439709e-02);
  EXPECT_EQ(log.samples(), 1001u);
  EXPECT_EQ(log.channels[0].samples[1000], 9.908740494779522e-14);
}


// Issue 13's findings in the text reader and the finishing step, each from its reproducer.
// Finding 1: a gap of 1e300 s after 20 rows 1 ms apart overflowed llround ("about 9223372036854775807 missing").
TEST(TextReaderHardening, HugeGapIsReportedWithoutOverflow) {
  std::string text = "time,gx\n";
  for (int i = 0; i < 20; ++i) text += std::to_string(i * 0.001) + "," + std::to_string(i) + "\n";
  text += "1e300,1\n";
  const std::string message = input_error(text).what();
  EXPECT_NE(message.find("about 1e+303 missing samples"), std::string::npos) << message;
  EXPECT_EQ(message.find("9223372036854775807"), std::string::npos) << message;
}

// Finding 18: time steps of 1e-300 or 1e300 s gave "dev": null with exit 0 (values of +-1e308: allan batch_test).
TEST(TextReaderHardening, RatesBeyondWhatTheDeviationsComputeAreRefused) {
  std::string fast = "time,gx\n", slow = "time,gx\n";
  for (int i = 0; i < 10; ++i) {
    fast += std::to_string(i) + "e-300," + std::to_string(i % 3) + "\n";
    slow += std::to_string(i) + "e300," + std::to_string(i % 3) + "\n";
  }
  EXPECT_NE(std::string(input_error(fast).what()).find("sample rate 1e+300 Hz is outside the supported"),
            std::string::npos)
      << input_error(fast).what();
  EXPECT_NE(std::string(input_error(slow).what()).find("sample rate 1e-300 Hz is outside"), std::string::npos);
  ReadOptions rate = small();
  rate.rate_hz = 1e300;
  EXPECT_THROW((void)parse_text(csv_rows(10, "gx,gy,gz\n"), "f.csv", rate), UsageError);
}

// Finding 8: duplicate column names were compared pairwise (100k columns: 16.6 s); a hash set finds the first
// duplicate among 100k columns at once, and names the columns involved.
TEST(TextReaderHardening, WideHeaderDuplicatesFoundInLinearTime) {
  std::string header;
  for (int i = 0; i < 99999; ++i) header.append("c").append(std::to_string(i)).append(",");
  header += "c5\n";
  std::string row;
  for (int i = 0; i < 100000; ++i) row += i == 0 ? "1" : ",1";
  const InputError duplicate = input_error(header + row + "\n" + row + "\n");
  EXPECT_NE(std::string(duplicate.what()).find("duplicate column name 'c5' (also column 6)"), std::string::npos);
  EXPECT_EQ(duplicate.column(), 100000u);
  // Beyond 100000 columns the reader refuses, naming the limit.
  std::string many = "1";
  for (int i = 0; i < 100000; ++i) many += ",1";
  const std::string message = input_error(many + "\n" + many + "\n").what();
  EXPECT_NE(message.find("100001 columns, more than the 100000 the reader accepts"), std::string::npos) << message;
}

// Finding 12: a file of NULs grew the preamble to the whole file (2 GB: 3.1 GB of memory); a file of blank
// lines reserved a row per line. NULs are refused from the first block; blank lines reserve nothing.
TEST(TextReaderHardening, BinaryAndBlankFilesCostNoMemory) {
  const std::string message = input_error(std::string(1 << 20, '\0')).what();
  EXPECT_NE(message.find("byte 1 is NUL: a binary file"), std::string::npos) << message;
  const std::string nul_in_name = input_error(std::string("time,g\0x\n0,1\n0.01,2\n", 20)).what();
  EXPECT_NE(nul_in_name.find("byte 7 is NUL"), std::string::npos) << nul_in_name;
  const ImuLog log = parse_text("t,gx\n0,1\n" + std::string(1 << 20, '\n') + "\r\n\r\n0.01,2\n0.02,3\n", "f.csv", small());
  EXPECT_EQ(log.samples(), 3u);
  EXPECT_EQ(log.channels[0].samples.capacity(), 3u);  // one row per data line, none for the 2^20 blank ones
}

// NUL bytes and line breaks in user text (a column name) show as \xNN: one line, not cut short.
TEST(TextReaderHardening, ControlCharactersInMessagesAreEscaped) {
  ReadOptions options = small();
  options.columns = {std::string("g\nx\0y", 5)};
  try {
    (void)parse_text(csv_rows(5), "f.csv", options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'g\\x0ax\\x00y' not found"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace imutk::io
