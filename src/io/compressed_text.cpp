// Text logs compressed with gzip (zlib) or zstd: decompressed with the library's streaming decoder into memory,
// then parsed like any text. The compressed file is read piece by piece and never held whole.
#include <zlib.h>
#include <zstd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io {
namespace {

constexpr std::size_t piece = std::size_t{1} << 20;

std::string gunzip(const std::string& path) {
  const std::unique_ptr<gzFile_s, decltype(&gzclose)> file(gzopen(path.c_str(), "rb"), &gzclose);
  if (!file) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
  gzbuffer(file.get(), piece);
  std::string text;
  for (;;) {
    const std::size_t used = text.size();
    text.resize(used + piece);
    const int got = gzread(file.get(), text.data() + used, static_cast<unsigned>(piece));
    if (got < 0) {
      int code = 0;
      const char* why = gzerror(file.get(), &code);
      throw InputError(path, 0, 0,
                       "gzip data is corrupt after " + std::to_string(used) + " decompressed bytes: " + why);
    }
    text.resize(used + static_cast<std::size_t>(got));
    if (got == 0) break;
  }
  int code = 0;
  gzerror(file.get(), &code);
  // zlib reports a stream cut short only as a missing end; gzread then returns 0 with Z_BUF_ERROR.
  if (code == Z_BUF_ERROR) throw InputError(path, 0, 0, "truncated gzip file (the compressed stream ends early)");
  return text;
}

std::string unzstd(const std::string& path) {
  const std::unique_ptr<std::FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
  const std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context(ZSTD_createDCtx(), &ZSTD_freeDCtx);
  std::vector<char> input(ZSTD_DStreamInSize());
  std::string text;
  std::size_t consumed = 0, last_hint = 0;
  for (;;) {
    const std::size_t got = std::fread(input.data(), 1, input.size(), file.get());
    if (std::ferror(file.get())) throw IoError("cannot read '" + path + "': " + std::strerror(errno));
    if (got == 0) break;
    ZSTD_inBuffer in{input.data(), got, 0};
    while (in.pos < in.size) {
      const std::size_t used = text.size();
      text.resize(used + piece);
      ZSTD_outBuffer out{text.data() + used, piece, 0};
      last_hint = ZSTD_decompressStream(context.get(), &out, &in);
      text.resize(used + out.pos);
      if (ZSTD_isError(last_hint))
        throw InputError(path, 0, 0,
                         "zstd data is corrupt near compressed byte " + std::to_string(consumed + in.pos) + ": " +
                             ZSTD_getErrorName(last_hint));
    }
    consumed += got;
  }
  if (last_hint != 0 || consumed == 0)
    throw InputError(path, 0, 0, "truncated zstd file (the last frame ends early)");
  return text;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

ImuLog read_compressed_text(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  unsigned char head[4] = {0, 0, 0, 0};
  if (const std::unique_ptr<std::FILE, decltype(&std::fclose)> file(std::fopen(name.c_str(), "rb"), &std::fclose);
      file)
    (void)std::fread(head, 1, sizeof head, file.get());
  const bool zstd = (head[0] == 0x28 && head[1] == 0xb5 && head[2] == 0x2f && head[3] == 0xfd) ||
                    (head[0] != 0x1f && ends_with(name, ".zst"));
  return parse_text(zstd ? unzstd(name) : gunzip(name), name, options);
}

}  // namespace imutk::io
