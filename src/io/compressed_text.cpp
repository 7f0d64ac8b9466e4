// Text logs compressed with gzip (zlib) or zstd, decompressed with the library's streaming decoder straight into
// the text parser's blocks: neither the compressed file nor the text is ever held whole. The input is read once
// in order, so a pipe (`zstdcat`-less `cat log.csv.zst |`) works like a file.
#include "compressed_text.hpp"

#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "text_stream.hpp"

namespace imutk::io {
namespace {

constexpr std::size_t piece = std::size_t{1} << 20;
// A stated text length is believed up to this ratio to the compressed size (delimited numbers compress 3-10x);
// beyond it, the length is treated as unstated and the columns grow instead of being reserved from it.
constexpr std::uint64_t max_ratio = 64;

// gzip (RFC 1952) members, one after another as gzip -d reads them; bytes after the last member that do not start
// another are ignored, as gzip does.
class GzipStream final : public detail::TextStream {
 public:
  explicit GzipStream(detail::InputStream& input) : input_(input), buffer_(piece) {
    if (inflateInit2(&z_, 16 + MAX_WBITS) != Z_OK) throw std::bad_alloc();
    // ISIZE, the last 4 bytes: the length of the (last member's) text modulo 2^32; a value below the compressed
    // size means a text of 4 GiB or more, whose length is not stated. Only a regular file has a last 4 bytes.
    const std::uint64_t compressed = input.regular_size();
    unsigned char size[4] = {0, 0, 0, 0};
    if (compressed >= 18 && input.read_at(compressed - 4, reinterpret_cast<char*>(size), 4)) {
      const std::uint64_t stated = size[0] | size[1] << 8 | size[2] << 16 | std::uint64_t{size[3]} << 24;
      if (stated >= compressed && stated <= compressed * max_ratio) stated_ = stated;
    }
  }
  GzipStream(const GzipStream&) = delete;
  GzipStream& operator=(const GzipStream&) = delete;
  ~GzipStream() override { inflateEnd(&z_); }

  std::size_t read(char* out, std::size_t room) override {  // room > 0
    z_.next_out = reinterpret_cast<Bytef*>(out);
    z_.avail_out = static_cast<uInt>(std::min<std::size_t>(room, UINT_MAX));
    while (z_.avail_out == std::min<std::size_t>(room, UINT_MAX) && !finished_) {
      if (z_.avail_in == 0 && !refill()) {
        if (in_member_) throw InputError(input_.name(), 0, 0, "truncated gzip file (the compressed stream ends early)");
        finished_ = true;
        break;
      }
      if (!in_member_) {  // between members: another one, or the end
        if (z_.avail_in < 2 && !top_up()) {
          finished_ = true;
          break;
        }
        if (z_.next_in[0] != 0x1f || z_.next_in[1] != 0x8b) {
          finished_ = true;
          break;
        }
        inflateReset(&z_);
        in_member_ = true;
      }
      const int status = inflate(&z_, Z_NO_FLUSH);
      if (status == Z_STREAM_END) {
        in_member_ = false;
      } else if (status != Z_OK && status != Z_BUF_ERROR) {
        throw InputError(input_.name(), 0, 0,
                         "gzip data is corrupt after " + std::to_string(done_) +
                             " decompressed bytes: " + (z_.msg != nullptr ? z_.msg : "invalid data"));
      }
    }
    const std::size_t got = std::min<std::size_t>(room, UINT_MAX) - z_.avail_out;
    done_ += got;
    return got;
  }

  [[nodiscard]] std::uint64_t stated_size() const override { return stated_; }

 private:
  detail::InputStream& input_;
  std::vector<char> buffer_;
  z_stream z_{};
  std::uint64_t stated_ = 0;
  std::size_t done_ = 0;
  bool in_member_ = true, finished_ = false;

  bool refill() {
    const std::size_t got = input_.read(buffer_.data(), buffer_.size());
    z_.next_in = reinterpret_cast<Bytef*>(buffer_.data());
    z_.avail_in = static_cast<uInt>(got);
    return got > 0;
  }
  // At least two bytes of input (a member's magic), moving the one left to the front; false at the end.
  bool top_up() {
    if (z_.avail_in == 1) {
      buffer_[0] = static_cast<char>(*z_.next_in);
      const std::size_t got = input_.read(buffer_.data() + 1, buffer_.size() - 1);
      z_.next_in = reinterpret_cast<Bytef*>(buffer_.data());
      z_.avail_in = static_cast<uInt>(got + 1);
      return got > 0;
    }
    return refill() && (z_.avail_in >= 2 || top_up());
  }
};

class ZstdStream final : public detail::TextStream {
 public:
  explicit ZstdStream(detail::InputStream& input)
      : input_(input), context_(ZSTD_createDCtx(), &ZSTD_freeDCtx), buffer_(ZSTD_DStreamInSize()) {
    if (!context_) throw std::bad_alloc();
    const std::string_view head = input.peek(18);  // the longest frame header (RFC 8878, 3.1.1): magic + 14 bytes
    const unsigned long long stated = ZSTD_getFrameContentSize(head.data(), head.size());
    const std::uint64_t compressed = input.regular_size();
    if (stated != ZSTD_CONTENTSIZE_UNKNOWN && stated != ZSTD_CONTENTSIZE_ERROR && compressed > 0 &&
        stated <= compressed * max_ratio)
      stated_ = stated;
  }

  std::size_t read(char* out, std::size_t room) override {
    ZSTD_outBuffer output{out, room, 0};
    while (output.pos == 0) {
      if (in_.pos == in_.size && !refill()) {
        if (last_hint_ != 0 || consumed_ == 0)
          throw InputError(input_.name(), 0, 0, "truncated zstd file (the last frame ends early)");
        return 0;
      }
      last_hint_ = ZSTD_decompressStream(context_.get(), &output, &in_);
      if (ZSTD_isError(last_hint_))
        throw InputError(input_.name(), 0, 0,
                         "zstd data is corrupt near compressed byte " + std::to_string(consumed_ - in_.size + in_.pos) +
                             ": " + ZSTD_getErrorName(last_hint_));
    }
    return output.pos;
  }

  [[nodiscard]] std::uint64_t stated_size() const override { return stated_; }

 private:
  detail::InputStream& input_;
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context_;
  std::vector<char> buffer_;
  ZSTD_inBuffer in_{nullptr, 0, 0};
  std::size_t consumed_ = 0, last_hint_ = 0;
  std::uint64_t stated_ = 0;

  bool refill() {
    const std::size_t got = input_.read(buffer_.data(), buffer_.size());
    in_ = {buffer_.data(), got, 0};
    consumed_ += got;
    return got > 0;
  }
};

}  // namespace

namespace detail {

ImuLog read_compressed_stream(InputStream& input, const ReadOptions& options) {
  // By the magic bytes, else by the name (a damaged file is then reported by the decoder its name implies).
  const std::string_view head = input.peek(4);
  const bool zstd = head == std::string_view("\x28\xb5\x2f\xfd", 4) ||
                    (!head.starts_with("\x1f\x8b") && input.name().ends_with(".zst"));
  if (!zstd) {
    GzipStream stream(input);
    return parse_text_stream(stream, input.name(), options);
  }
  ZstdStream stream(input);
  return parse_text_stream(stream, input.name(), options);
}

}  // namespace detail

ImuLog read_compressed_text(const std::filesystem::path& path, const ReadOptions& options) {
  detail::InputStream input(path);
  return detail::read_compressed_stream(input, options);
}

}  // namespace imutk::io
