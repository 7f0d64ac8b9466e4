// Text logs compressed with gzip (zlib) or zstd, decompressed with the library's streaming decoder straight into
// the text parser's blocks: neither the compressed file nor the text is ever held whole.
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "text_stream.hpp"

namespace imutk::io {
namespace {

constexpr std::size_t piece = std::size_t{1} << 20;
// A stated text length is believed up to this ratio to the compressed size (delimited numbers compress 3-10x);
// beyond it, the length is treated as unstated and the columns grow instead of being reserved from it.
constexpr std::uint64_t max_ratio = 64;

std::uint64_t size_of(const std::string& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return error ? 0 : size;  // not a regular file: opening it reports the problem
}

class GzipStream final : public detail::TextStream {
 public:
  explicit GzipStream(const std::string& path)
      : path_(path), file_(gzopen(path.c_str(), "rb"), &gzclose), compressed_(size_of(path)) {
    if (!file_) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
    gzbuffer(file_.get(), piece);
    // ISIZE, the last 4 bytes: the length of the (last member's) text modulo 2^32; a value below the compressed
    // size means a text of 4 GiB or more, whose length is not stated.
    if (const std::unique_ptr<std::FILE, decltype(&std::fclose)> raw(std::fopen(path.c_str(), "rb"), &std::fclose);
        raw && compressed_ >= 18 && std::fseek(raw.get(), -4, SEEK_END) == 0) {
      unsigned char size[4] = {0, 0, 0, 0};
      if (std::fread(size, 1, 4, raw.get()) == 4) {
        const std::uint64_t stated = size[0] | size[1] << 8 | size[2] << 16 | std::uint64_t{size[3]} << 24;
        if (stated >= compressed_ && stated <= compressed_ * max_ratio) stated_ = stated;
      }
    }
  }

  std::size_t read(char* out, std::size_t room) override {
    const int got = gzread(file_.get(), out, static_cast<unsigned>(std::min<std::size_t>(room, INT_MAX)));
    int code = 0;
    if (got < 0) {
      const char* why = gzerror(file_.get(), &code);
      throw InputError(path_, 0, 0,
                       "gzip data is corrupt after " + std::to_string(done_) + " decompressed bytes: " + why);
    }
    done_ += static_cast<std::size_t>(got);
    // zlib reports a stream cut short only as a missing end; gzread then returns 0 with Z_BUF_ERROR.
    if (got == 0 && (gzerror(file_.get(), &code), code == Z_BUF_ERROR))
      throw InputError(path_, 0, 0, "truncated gzip file (the compressed stream ends early)");
    return static_cast<std::size_t>(got);
  }

  [[nodiscard]] std::uint64_t stated_size() const override { return stated_; }

 private:
  std::string path_;
  std::unique_ptr<gzFile_s, decltype(&gzclose)> file_;
  std::uint64_t compressed_, stated_ = 0;
  std::size_t done_ = 0;
};

class ZstdStream final : public detail::TextStream {
 public:
  explicit ZstdStream(const std::string& path)
      : path_(path),
        file_(std::fopen(path.c_str(), "rb"), &std::fclose),
        context_(ZSTD_createDCtx(), &ZSTD_freeDCtx),
        input_(ZSTD_DStreamInSize()) {
    if (!file_) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
    if (!context_) throw std::bad_alloc();
    refill();
    const unsigned long long stated = ZSTD_getFrameContentSize(input_.data(), in_.size);
    const std::uint64_t compressed = size_of(path);
    if (stated != ZSTD_CONTENTSIZE_UNKNOWN && stated != ZSTD_CONTENTSIZE_ERROR && stated <= compressed * max_ratio)
      stated_ = stated;
  }

  std::size_t read(char* out, std::size_t room) override {
    ZSTD_outBuffer output{out, room, 0};
    while (output.pos == 0) {
      if (in_.pos == in_.size && !refill()) {
        if (last_hint_ != 0 || consumed_ == 0)
          throw InputError(path_, 0, 0, "truncated zstd file (the last frame ends early)");
        return 0;
      }
      last_hint_ = ZSTD_decompressStream(context_.get(), &output, &in_);
      if (ZSTD_isError(last_hint_))
        throw InputError(path_, 0, 0,
                         "zstd data is corrupt near compressed byte " + std::to_string(consumed_ - in_.size + in_.pos) +
                             ": " + ZSTD_getErrorName(last_hint_));
    }
    return output.pos;
  }

  [[nodiscard]] std::uint64_t stated_size() const override { return stated_; }

 private:
  std::string path_;
  std::unique_ptr<std::FILE, decltype(&std::fclose)> file_;
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context_;
  std::vector<char> input_;
  ZSTD_inBuffer in_{nullptr, 0, 0};
  std::size_t consumed_ = 0, last_hint_ = 0;
  std::uint64_t stated_ = 0;

  bool refill() {
    const std::size_t got = std::fread(input_.data(), 1, input_.size(), file_.get());
    if (std::ferror(file_.get())) throw IoError("cannot read '" + path_ + "': " + std::strerror(errno));
    in_ = {input_.data(), got, 0};
    consumed_ += got;
    return got > 0;
  }
};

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
  if (zstd) {
    ZstdStream stream(name);
    return detail::parse_text_stream(stream, name, options);
  }
  GzipStream stream(name);
  return detail::parse_text_stream(stream, name, options);
}

}  // namespace imutk::io
