#include "mat_header.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <string>
#include <utility>
#include <vector>

#include <zlib.h>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {
namespace {

// Where V5Walk reads: the file, or a compressed variable's inflated bytes.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  [[nodiscard]] virtual std::uint64_t size() const = 0;
  // `length` bytes at `offset`, which the caller has checked lie inside.
  virtual std::string at(std::uint64_t offset, std::size_t length) = 0;
};

// Reads pieces of the file at given offsets (headers only: the data is never loaded).
class Bytes final : public ByteSource {
 public:
  Bytes(const std::filesystem::path& path, std::string source) : in_(path, std::ios::binary), source_(std::move(source)) {
    std::error_code error;
    size_ = std::filesystem::file_size(path, error);
    if (!in_ || error) throw IoError("cannot read " + source_);
  }
  [[nodiscard]] std::uint64_t size() const override { return size_; }
  std::string at(std::uint64_t offset, std::size_t length) override {
    std::string bytes(length, '\0');
    in_.seekg(static_cast<std::streamoff>(offset));
    if (!in_.read(bytes.data(), static_cast<std::streamsize>(length))) throw IoError("cannot read " + source_);
    return bytes;
  }

 private:
  std::ifstream in_;
  std::string source_;
  std::uint64_t size_ = 0;
};

// The inflated bytes of a miCOMPRESSED element (zlib), read forward only, as the walk reads: each read starts at
// or after the previous one. matio inflates such a variable and then trusts the sizes inside it, so they are
// checked against its true inflated length, counted first by inflating it once to nowhere. Neither pass holds more
// than a read's bytes.
class Inflated final : public ByteSource {
 public:
  Inflated(ByteSource& file, std::uint64_t offset, std::uint64_t length, const std::string& source)
      : file_(file), offset_(offset), length_(length), source_(source) {
    start();
    std::string discard;
    while (more(discard)) {
    }
    size_ = produced_;
    start();
  }

  [[nodiscard]] std::uint64_t size() const override { return size_; }
  std::string at(std::uint64_t offset, std::size_t length) override {
    if (offset < window_start_) throw std::logic_error("Inflated::at read backwards");
    if (offset > window_start_ + window_.size()) {  // skip what lies between
      std::string discard;
      while (produced_ < offset && more(discard)) {
      }
      const std::uint64_t kept = produced_ > offset ? produced_ - offset : 0;
      window_ = discard.substr(discard.size() - static_cast<std::size_t>(std::min<std::uint64_t>(discard.size(), kept)));
      window_start_ = produced_ - window_.size();
    } else {
      window_.erase(0, static_cast<std::size_t>(offset - window_start_));
      window_start_ = offset;
    }
    while (window_.size() < length && more(window_)) {
    }
    if (window_start_ != offset || window_.size() < length)  // the walk checked the offset against size()
      throw std::logic_error("Inflated::at read past the inflated bytes");
    return window_.substr(0, length);
  }

 private:
  static constexpr std::size_t piece = std::size_t{64} << 10;
  ByteSource& file_;
  std::uint64_t offset_, length_;
  const std::string& source_;
  // zlib's state, ended by its own destructor, so that a throw from the counting pass in the constructor (a
  // corrupt stream) does not leak it.
  struct Stream {
    z_stream z{};
    bool live = false;
    Stream() = default;
    Stream(const Stream&) = delete;
    Stream& operator=(const Stream&) = delete;
    ~Stream() {
      if (live) inflateEnd(&z);
    }
  } stream_;
  z_stream& z_ = stream_.z;
  bool ended_ = false;
  std::uint64_t read_ = 0, produced_ = 0, size_ = 0;
  std::string input_, window_;
  std::uint64_t window_start_ = 0;

  void start() {
    if (stream_.live) inflateEnd(&z_);
    stream_.live = false;
    z_ = z_stream{};
    if (inflateInit(&z_) != Z_OK) throw std::bad_alloc();
    stream_.live = true;
    ended_ = false;
    read_ = produced_ = 0;
    window_.clear();
    window_start_ = 0;
  }

  // Appends up to one piece of inflated bytes to `out` (replacing it when it is the discard buffer's turn);
  // false once the stream has ended. A stream that is corrupt or ends early is the file's damage.
  bool more(std::string& out) {
    if (ended_) return false;
    if (z_.avail_in == 0) {
      if (read_ == length_) {
        ended_ = true;  // matio reports a stream cut short; the sizes checked are those of what does inflate
        return false;
      }
      input_ = file_.at(offset_ + read_, static_cast<std::size_t>(std::min<std::uint64_t>(piece, length_ - read_)));
      read_ += input_.size();
      z_.next_in = reinterpret_cast<Bytef*>(input_.data());
      z_.avail_in = static_cast<uInt>(input_.size());
    }
    if (&out != &window_) out.clear();
    const std::size_t had = out.size();
    out.resize(had + piece);
    z_.next_out = reinterpret_cast<Bytef*>(out.data() + had);
    z_.avail_out = static_cast<uInt>(piece);
    const int status = inflate(&z_, Z_NO_FLUSH);
    out.resize(had + piece - z_.avail_out);
    produced_ += piece - z_.avail_out;
    if (status == Z_STREAM_END) ended_ = true;
    else if (status != Z_OK && status != Z_BUF_ERROR)
      throw InputError(source_, 0, 0, "the .mat file is truncated or damaged: a compressed variable at byte " +
                                          std::to_string(offset_ - 8) + " does not inflate" +
                                          (z_.msg != nullptr ? std::string(": ") + z_.msg : std::string()));
    return true;
  }
};

std::uint32_t word(const std::string& bytes, std::size_t at, bool big_endian) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + (big_endian ? i : 3 - i)]);
  return value;
}

// Bytes per element of v4 precision P (MAT-File Format, "Level 4 MAT-Files": double, single, int32, int16,
// uint16, uint8).
constexpr std::uint64_t element_bytes[] = {8, 4, 4, 2, 2, 1};

// The v4 type word MOPT read in the given byte order, when it is valid: M 0 (little endian) or 1 (big endian)
// matching that order, O 0, P 0-5, T 0-2 (full, text, sparse).
bool valid_v4_type(std::uint32_t type, bool big_endian, unsigned& precision) {
  if (type > 9999) return false;
  const unsigned m = type / 1000, o = type / 100 % 10, p = type / 10 % 10, t = type % 10;
  precision = p;
  return m == (big_endian ? 1u : 0u) && o == 0 && p <= 5 && t <= 2;
}

void check_v4(ByteSource& file, const std::string& source) {
  const auto fail = [&](std::size_t matrix, const std::string& problem) {
    throw InputError(source, 0, 0,
                     std::string("not a MATLAB .mat file: as a v4 file, matrix ")
                         .append(std::to_string(matrix + 1))
                         .append(" ")
                         .append(problem));
  };
  std::uint64_t offset = 0;
  for (std::size_t matrix = 0; offset < file.size(); ++matrix) {
    if (file.size() - offset < 20) fail(matrix, "has a header cut short");
    const std::string header = file.at(offset, 20);
    unsigned precision = 0;
    bool big_endian = false;
    if (!valid_v4_type(word(header, 0, false), false, precision)) {
      big_endian = true;
      if (!valid_v4_type(word(header, 0, true), true, precision)) fail(matrix, "has no valid type word");
    }
    const std::uint64_t rows = word(header, 4, big_endian), cols = word(header, 8, big_endian);
    const std::uint32_t imaginary = word(header, 12, big_endian);
    const std::uint64_t name_length = word(header, 16, big_endian);
    if (imaginary > 1) fail(matrix, std::string("has an imaginary flag of ").append(std::to_string(imaginary)));
    if (name_length < 1 || name_length > 4096) fail(matrix, std::string("has a name of ").append(std::to_string(name_length)).append(" bytes"));
    if (rows > 0xFFFFFFFFull / 2 || cols > 0xFFFFFFFFull / 2) fail(matrix, "has a negative size");
    // Up to 2^31 x 2^31 x 8 x 2 bytes: beyond 64 bits, so compared in long double.
    const long double data = static_cast<long double>(rows) * static_cast<long double>(cols) *
                             static_cast<long double>(element_bytes[precision]) * (imaginary + 1);
    const std::uint64_t remaining = file.size() - offset - 20;
    if (name_length > remaining || data > static_cast<long double>(remaining - name_length))
      fail(matrix, std::string("(")
                       .append(std::to_string(rows))
                       .append("x")
                       .append(std::to_string(cols))
                       .append(") needs more bytes than the file holds"));
    if (file.at(offset + 20 + name_length - 1, 1).front() != '\0') fail(matrix, "has a name that does not end in NUL");
    offset += 20 + name_length + static_cast<std::uint64_t>(data);
  }
}

// v5 data elements (MAT-File Format, "Data Element Format"): an 8-byte tag (type, byte count) and the data padded
// to 8 bytes (miCOMPRESSED: not padded), or a small element with type and count in its first 4 bytes and up to 4
// bytes of data. matio trusts every count: a 1 KB file naming a 1.2 GB sub-element costs it seconds and gigabytes.
struct Element {
  std::uint32_t type = 0;
  std::uint64_t data = 0, end = 0;  // file offsets of the data and of the next element
};

class V5Walk {
 public:
  V5Walk(ByteSource& file, bool big_endian, const std::string& source)
      : file_(file), big_endian_(big_endian), source_(source) {}

  // Every top-level variable, and the one inside each compressed element (inflated: its sizes bounded by what it
  // inflates to, not by the file).
  void check() {
    for (std::uint64_t offset = 128; offset < file_.size();) {
      const Element element = at(offset, file_.size());
      if (element.type == matrix_type) check_matrix(element, 1);
      if (element.type == compressed_type && element.end > element.data) {
        Inflated inflated(file_, element.data, element.end - element.data, source_);
        V5Walk inner(inflated, big_endian_, source_);
        for (std::uint64_t at_inner = 0; at_inner < inflated.size();) {
          const Element variable = inner.at(at_inner, inflated.size());
          if (variable.type == matrix_type) inner.check_matrix(variable, 1);
          at_inner = variable.end;
        }
      }
      offset = element.end;
    }
  }

 private:
  static constexpr std::uint32_t matrix_type = 14, compressed_type = 15;
  static constexpr std::uint32_t sparse_class = 5;
  static constexpr int max_depth = 16;

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(source_, 0, 0, "the .mat file is truncated or damaged: " + problem);
  }

  Element at(std::uint64_t offset, std::uint64_t limit) {
    if (limit - offset < 8) fail("a data element at byte " + std::to_string(offset) + " is cut short");
    const std::string tag = file_.at(offset, 8);
    const std::uint32_t first = word(tag, 0, big_endian_);
    if ((first >> 16) != 0) {
      if ((first >> 16) > 4) fail("a small data element at byte " + std::to_string(offset) + " holds over 4 bytes");
      return {first & 0xFFFF, offset + 4, offset + 8};
    }
    const std::uint64_t bytes = word(tag, 4, big_endian_);
    const std::uint64_t stored = first == compressed_type ? bytes : (bytes + 7) / 8 * 8;
    if (stored > limit - offset - 8)
      fail("a data element at byte " + std::to_string(offset) + " needs " + std::to_string(stored) +
           " bytes, more than " + (limit != file_.size() ? "the variable holding it" : compressed() ? "the compressed "
           "variable inflates to" : "the file holds"));
    return {first, offset + 8, offset + 8 + stored};
  }

  // Array flags, dimensions, name, then the parts or children, each within the matrix; the dimensions' product
  // bounded by the matrix's bytes (every element takes at least one; sparse matrices excepted).
  void check_matrix(const Element& matrix, int depth) {
    if (depth > max_depth) fail("variables nested deeper than " + std::to_string(max_depth) + " levels");
    if (matrix.data == matrix.end) return;  // an empty matrix element
    const Element flags = at(matrix.data, matrix.end);
    const std::uint32_t array_class =
        flags.end - flags.data >= 4 ? word(file_.at(flags.data, 4), 0, big_endian_) & 0xFF : 0;
    const Element dims = at(flags.end, matrix.end);
    long double elements = 1;
    for (std::uint64_t d = dims.data; d + 4 <= dims.end && d < dims.data + 4 * 32; d += 4)
      elements *= static_cast<std::int32_t>(word(file_.at(d, 4), 0, big_endian_));
    if (elements < 0) fail("a variable has a negative dimension");
    if (array_class != sparse_class && elements > static_cast<long double>(matrix.end - matrix.data))
      fail("a variable's dimensions need more elements than its bytes can hold");
    for (std::uint64_t offset = dims.end; offset < matrix.end;) {
      const Element part = at(offset, matrix.end);
      if (part.type == matrix_type) check_matrix(part, depth + 1);
      offset = part.end;
    }
  }

  [[nodiscard]] bool compressed() const { return dynamic_cast<const Inflated*>(&file_) != nullptr; }

  ByteSource& file_;
  bool big_endian_;
  const std::string& source_;
};

}  // namespace

namespace {

// The contents that passed in this process, by size and hash: a placement study reads dozens of variables from one
// compressed MAT file, and the check inflates every variable of it each time (the thesis study: 36 recordings from
// dadots.mat, 0.9 s of its 1 s). Keyed by the bytes, not the path, so that a file rewritten in place (a fuzzer's
// scratch file) is checked again; files above cached_below are checked every time (hashing them costs a read).
constexpr std::uintmax_t cached_below = std::uintmax_t{64} << 20;

class PassedContents {
 public:
  using Key = std::pair<std::size_t, std::size_t>;  // size, hash
  static std::optional<Key> key(const std::filesystem::path& path) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error || size >= cached_below) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) return std::nullopt;
    return Key{bytes.size(), std::hash<std::string>{}(bytes)};
  }
  bool contains(const Key& key) {
    const std::lock_guard lock(mutex_);
    return std::find(keys_.begin(), keys_.end(), key) != keys_.end();
  }
  void add(const Key& key) {
    const std::lock_guard lock(mutex_);
    if (keys_.size() < 64) keys_.push_back(key);
  }

 private:
  std::mutex mutex_;
  std::vector<Key> keys_;
};

PassedContents& passed_contents() {
  static PassedContents contents;
  return contents;
}

}  // namespace

void check_mat_header(const std::filesystem::path& path, const std::string& source) {
  const auto key = PassedContents::key(path);
  if (key && passed_contents().contains(*key)) return;
  check_mat_structure(path, source);
  if (key) passed_contents().add(*key);
}

void check_mat_structure(const std::filesystem::path& path, const std::string& source) {
  Bytes file(path, source);
  if (file.size() == 0) throw InputError(source, 0, 0, "empty file (not a MATLAB .mat file)");
  if (file.size() >= 128) {
    const std::string header = file.at(0, 128);
    const std::string_view endian(header.data() + 126, 2);
    if (endian == "IM" || endian == "MI") {
      const bool big_endian = endian == "MI";
      const unsigned version = static_cast<unsigned char>(header[big_endian ? 124 : 125]) << 8 |
                               static_cast<unsigned char>(header[big_endian ? 125 : 124]);
      if (version == 0x0100) return V5Walk(file, big_endian, source).check();
      if (version == 0x0200) {
        if (file.size() >= 520 && file.at(512, 8) == std::string("\x89HDF\r\n\x1a\n", 8)) return;
        throw InputError(source, 0, 0, "not a MATLAB .mat file: a v7.3 header without the HDF5 file behind it");
      }
      char text[80];
      std::snprintf(text, sizeof text, "not a MATLAB .mat file: unknown version 0x%04x in its header", version);
      throw InputError(source, 0, 0, text);
    }
  }
  check_v4(file, source);
}

}  // namespace imutk::io::detail
