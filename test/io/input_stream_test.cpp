// Inputs that can be read only once and in order (issue 21): a FIFO, a pipe named through /proc (what
// `<(cat log.csv)` gives), standard input. Each must give what the regular file gives, and must not hang: the
// probe's bytes are handed back, the input is never reopened, and its size is never taken from stat().
#include "input_stream.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

namespace fs = std::filesystem;

// 200 000 rows (about 5 MB: beyond a pipe's buffer, the 64 KiB first look and one 1 MiB read).
std::string log_text() {
  std::ostringstream text;
  text << "time [s],gx [deg/s],gy [deg/s]\n";
  for (std::size_t i = 0; i < 200'000; ++i)
    text << static_cast<double>(i) * 0.01 << ',' << 0.001 * static_cast<double>(i % 977) << ','
         << -static_cast<double>(i % 101) << '\n';
  return text.str();
}

std::string gzip(const std::string& text) {
  std::string out(compressBound(static_cast<uLong>(text.size())) + 64, '\0');
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 1, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

std::string zstd(const std::string& text) {  // streamed: no content size in the frame, as `cat x | zstd` writes
  std::string out(ZSTD_compressBound(text.size()), '\0');
  ZSTD_CCtx* context = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(context, ZSTD_c_contentSizeFlag, 0);
  const std::size_t size = ZSTD_compress2(context, out.data(), out.size(), text.data(), text.size());
  ZSTD_freeCCtx(context);
  EXPECT_FALSE(ZSTD_isError(size));
  out.resize(size);
  return out;
}

// Writes `bytes` into the FIFO at `path` from another thread (opening a FIFO for writing waits for its reader).
class FifoWriter {
 public:
  FifoWriter(const fs::path& path, std::string bytes)
      : thread_([path, bytes = std::move(bytes)] { std::ofstream(path, std::ios::binary) << bytes; }) {}
  ~FifoWriter() { thread_.join(); }
  FifoWriter(const FifoWriter&) = delete;
  FifoWriter& operator=(const FifoWriter&) = delete;

 private:
  std::thread thread_;
};

void expect_same(const ImuLog& log, const ImuLog& reference) {
  ASSERT_EQ(log.channels.size(), reference.channels.size());
  ASSERT_EQ(log.samples(), reference.samples());
  for (std::size_t c = 0; c < log.channels.size(); ++c) {
    EXPECT_EQ(log.channels[c].name, reference.channels[c].name);
    EXPECT_EQ(log.channels[c].units, reference.channels[c].units);
    EXPECT_EQ(log.channels[c].samples, reference.channels[c].samples);
  }
  EXPECT_EQ(log.rate_hz, reference.rate_hz);
}

TEST(InputStream, FifoIsReadOnceLikeTheFile) {
  test::TempDir dir;
  const std::string text = log_text();
  std::ofstream(dir / "log.csv", std::ios::binary) << text;
  const ImuLog reference = read_log(dir / "log.csv");
  ASSERT_EQ(reference.samples(), 200'000U);
  for (const auto& [name, bytes] : {std::pair<std::string, std::string>{"plain", text}, {"gzip", gzip(text)},
                                    {"zstd", zstd(text)}}) {
    const fs::path fifo = dir / ("fifo-" + name);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const FifoWriter writer(fifo, bytes);
    const ImuLog log = read_log(fifo);  // hung forever when the probe closed the FIFO and reopened it
    SCOPED_TRACE(name);
    expect_same(log, reference);
    EXPECT_EQ(log.source, fifo.string());
  }
}

TEST(InputStream, PipeThroughProcLikeProcessSubstitution) {
  test::TempDir dir;
  const std::string text = log_text();
  std::ofstream(dir / "log.csv", std::ios::binary) << text;
  const ImuLog reference = read_log(dir / "log.csv");
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  const fs::path named = "/proc/self/fd/" + std::to_string(ends[0]);  // bash's <(...) is /dev/fd/63, the same
  std::thread writer([&] {
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t wrote = ::write(ends[1], text.data() + done, text.size() - done);
      if (wrote <= 0) break;
      done += static_cast<std::size_t>(wrote);
    }
    ::close(ends[1]);
  });
  const ImuLog log = read_log(named);  // was refused as "empty file": a pipe's st_size is 0
  writer.join();
  ::close(ends[0]);
  expect_same(log, reference);
}

TEST(InputStream, PeekedBytesAreHandedBackFirst) {
  test::TempDir dir;
  std::ofstream(dir / "x", std::ios::binary) << "0123456789";
  detail::InputStream input(dir / "x");
  EXPECT_EQ(input.regular_size(), 10U);
  EXPECT_EQ(input.peek(4), "0123");
  EXPECT_EQ(input.peek(40), "0123456789");  // fewer only at the end
  char out[16] = {};
  EXPECT_EQ(input.read(out, 3), 3U);
  EXPECT_EQ(std::string(out, 3), "012");
  EXPECT_EQ(input.read(out, 16), 7U);
  EXPECT_EQ(std::string(out, 7), "3456789");
  EXPECT_EQ(input.read(out, 16), 0U);
  EXPECT_THROW(detail::InputStream(dir.path()), IoError);
  EXPECT_THROW(detail::InputStream(dir / "absent"), IoError);
}

// A binary format on a FIFO is spooled (spool.hpp) and read as a file: a bad one is that format's error, naming
// the FIFO, not the spool's path.
TEST(InputStream, BinaryFormatOnAPipeIsSpooledNotHung) {
  test::TempDir dir;
  const fs::path fifo = dir / "bag";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const FifoWriter writer(fifo, std::string("\x89MCAP0\r\n", 8) + std::string(100, '\0'));
  try {
    (void)read_log(fifo);
    FAIL() << "a broken MCAP file on a FIFO was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), fifo.string()) << error.what();
    EXPECT_EQ(std::string(error.what()).find("/proc/"), std::string::npos) << error.what();
  }
}

TEST(InputStream, EmptyPipeAndEmptyFileAreEmptyLogs) {
  test::TempDir dir;
  std::ofstream(dir / "empty.csv").close();
  EXPECT_THROW((void)read_log(dir / "empty.csv"), InputError);
  const fs::path fifo = dir / "empty-fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const FifoWriter writer(fifo, "");
  EXPECT_THROW((void)read_log(fifo), InputError);
}

}  // namespace
}  // namespace imutk::io
