#include "imutk/io/log_formats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <string>

#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

std::string upper(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

void write(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(LogFormats, EveryFormatHasOneRowAndNoExtensionOrMagicIsShared) {
  std::set<LogFormat> formats;
  std::set<std::string_view> names, extensions, magics;
  for (const LogFormatInfo& f : log_formats()) {
    EXPECT_TRUE(formats.insert(f.format).second) << f.name;
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.description.empty()) << f.name;
    EXPECT_FALSE(f.extensions.empty()) << f.name;
    EXPECT_EQ(&log_format_info(f.format), &f) << f.name;
    for (std::string_view e : f.extensions) {
      EXPECT_TRUE(extensions.insert(e).second) << e;
      EXPECT_EQ(e.front(), '.') << e;
      EXPECT_TRUE(std::none_of(e.begin(), e.end(), [](unsigned char c) { return std::isupper(c); })) << e;
    }
    for (std::string_view m : f.magics) EXPECT_TRUE(magics.insert(m).second) << f.name;
  }
  for (LogFormat format : {LogFormat::text, LogFormat::mat, LogFormat::ros1_bag, LogFormat::mcap,
                           LogFormat::ros2_sqlite, LogFormat::ulog, LogFormat::compressed_text})
    EXPECT_EQ(formats.count(format), 1u) << static_cast<int>(format);
  EXPECT_EQ(log_formats().front().format, LogFormat::text);
}

// A file of each extension whose bytes carry no magic probes to the extension's format, in either case.
TEST(LogFormats, AFileOfEachExtensionProbesToItsFormat) {
  test::TempDir dir;
  for (const LogFormatInfo& f : log_formats())
    for (std::string_view e : f.extensions)
      for (const std::string& name : {"log" + std::string(e), "LOG" + upper(e)}) {
        write(dir / name, "t,x\n0,1\n");
        EXPECT_EQ(probe_format(dir / name), f.format) << name;
      }
  write(dir / "log.unknown", "t,x\n0,1\n");
  EXPECT_EQ(probe_format(dir / "log.unknown"), LogFormat::text);
  write(dir / "log", "t,x\n0,1\n");
  EXPECT_EQ(probe_format(dir / "log"), LogFormat::text);
}

// The magic wins over the extension: each format's first bytes in a file named as another format's.
TEST(LogFormats, EachMagicProbesToItsFormatWhateverTheName) {
  test::TempDir dir;
  for (const LogFormatInfo& f : log_formats())
    for (std::string_view m : f.magics) {
      for (const char* name : {"log.csv", "log.ulg", "log"}) {
        write(dir / name, std::string(m) + "rest of the file");
        EXPECT_EQ(probe_format(dir / name), f.format) << f.name << " in " << name;
      }
      EXPECT_EQ(log_format_of(m.substr(0, m.size() - 1), "log"), LogFormat::text) << f.name << ": a cut magic";
    }
  std::filesystem::create_directory(dir / "bag");
  write(dir / "bag" / "metadata.yaml", "rosbag2_bagfile_information: {}\n");
  EXPECT_EQ(probe_format(dir / "bag"), LogFormat::ros2_sqlite);
}

TEST(LogFormats, SuffixesAndHelpComeFromTheTable) {
  std::vector<std::string> expected;
  const std::string help = log_formats_help();
  for (const LogFormatInfo& f : log_formats()) {
    EXPECT_NE(help.find(f.description), std::string::npos) << f.name;
    for (std::string_view e : f.extensions) {
      expected.emplace_back(e);
      EXPECT_NE(help.find(e), std::string::npos) << e;
    }
  }
  EXPECT_EQ(log_suffixes(), expected);
}

}  // namespace
}  // namespace imutk::io
