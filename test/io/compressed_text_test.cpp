// Compressed text streamed through the parser in blocks: logs longer than a block must give exactly what the
// plain text gives, errors included (the same line numbers, across blocks and past comment lines), whether the
// container states the text's length (gzip ISIZE, a zstd frame's content size) or not.
#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

namespace fs = std::filesystem;

// 600 000 rows at 100 Hz (about 13 MB, beyond one 8 MiB block), a comment and a blank line among them.
std::string long_log(std::size_t bad_line = 0, std::size_t gap_line = 0) {
  std::ostringstream text;
  text << "time [s],gx [deg/s],gy [deg/s]\n";
  std::size_t line = 1;
  for (std::size_t i = 0; i < 600'000; ++i) {
    if (i == 150'000) text << "# operator note: the robot was bumped\n", ++line;
    if (i == 300'000) text << "\n", ++line;
    ++line;
    const double t = static_cast<double>(i) * 0.01 + (line >= gap_line && gap_line > 0 ? 5.0 : 0.0);
    text << t << ',' << (line == bad_line ? std::string("1.2.3") : std::to_string(0.001 * static_cast<double>(i % 977)))
         << ',' << -static_cast<double>(i % 101) << '\n';
  }
  return text.str();
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void write_gzip(const fs::path& path, const std::string& text) {
  gzFile file = gzopen(path.c_str(), "wb1");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(file), Z_OK);
}

// With the content size in the frame header (as the zstd tool writes files) or without it (as it writes a pipe).
void write_zstd(const fs::path& path, const std::string& text, bool stated) {
  std::string out(ZSTD_compressBound(text.size()), '\0');
  ZSTD_CCtx* context = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(context, ZSTD_c_contentSizeFlag, stated ? 1 : 0);
  const std::size_t size = ZSTD_compress2(context, out.data(), out.size(), text.data(), text.size());
  ZSTD_freeCCtx(context);
  ASSERT_FALSE(ZSTD_isError(size));
  out.resize(size);
  write(path, out);
}

struct Files {
  test::TempDir dir;
  fs::path plain = dir / "log.csv", gz = dir / "log.csv.gz", zst = dir / "log.csv.zst",
           unstated = dir / "unstated.csv.zst";
  explicit Files(const std::string& text) {
    write(plain, text);
    write_gzip(gz, text);
    write_zstd(zst, text, true);
    write_zstd(unstated, text, false);
  }
};

// gzip's own reading: members one after another are one text (a line may continue across them), and bytes after
// the last member that start no other (tape padding) are ignored. The decoder is now zlib's inflate over the
// already-open input (a pipe cannot be reopened by gzopen), so this is checked against the plain text.
TEST(CompressedText, GzipMembersFollowOneAnother) {
  test::TempDir dir;
  const std::string text = long_log();
  const std::size_t cut = text.size() / 3 + 7;  // inside a line
  write_gzip(dir / "a.gz", text.substr(0, cut));
  write_gzip(dir / "b.gz", text.substr(cut));
  std::ifstream a(dir / "a.gz", std::ios::binary), b(dir / "b.gz", std::ios::binary);
  std::ostringstream joined;
  joined << a.rdbuf() << b.rdbuf() << std::string(16, '\0');
  write(dir / "two.csv.gz", joined.str());
  write(dir / "plain.csv", text);
  const ImuLog plain = read_log(dir / "plain.csv"), log = read_log(dir / "two.csv.gz");
  ASSERT_EQ(log.samples(), plain.samples());
  for (std::size_t c = 0; c < plain.channels.size(); ++c) EXPECT_EQ(log.channels[c].samples, plain.channels[c].samples);
}

TEST(CompressedText, LongLogsGiveThePlainTextsNumbers) {
  const Files files(long_log());
  const ImuLog plain = read_log(files.plain);
  ASSERT_EQ(plain.samples(), 600'000U);
  for (const fs::path& path : {files.gz, files.zst, files.unstated}) {
    const ImuLog log = read_log(path);
    ASSERT_EQ(log.channels.size(), plain.channels.size()) << path;
    for (std::size_t c = 0; c < plain.channels.size(); ++c) {
      EXPECT_EQ(log.channels[c].name, plain.channels[c].name);
      EXPECT_EQ(log.channels[c].units, plain.channels[c].units);
      EXPECT_EQ(log.channels[c].samples, plain.channels[c].samples) << path << " " << log.channels[c].name;
    }
    EXPECT_EQ(log.time_s, plain.time_s) << path;
    EXPECT_EQ(log.rate_hz, plain.rate_hz) << path;
  }
}

InputError error_of(const fs::path& path) {
  try {
    (void)read_log(path);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << path << " was read";
  return InputError("none");
}

// A bad number in a later block, and a time gap found only after parsing (its line found from the rows).
TEST(CompressedText, ErrorsNameThePlainTextsLine) {
  for (const std::string& text : {long_log(550'001), long_log(0, 520'007)}) {
    const Files files(text);
    const InputError plain = error_of(files.plain);
    ASSERT_GT(plain.line(), 500'000U) << plain.what();
    for (const fs::path& path : {files.gz, files.zst, files.unstated}) {
      const InputError error = error_of(path);
      EXPECT_EQ(error.line(), plain.line()) << error.what();
      EXPECT_EQ(error.problem(), plain.problem()) << error.what();
      EXPECT_EQ(error.file(), path.string());
    }
  }
}

}  // namespace
}  // namespace imutk::io
