#pragma once
// Bounds-checked little-endian reading of binary records: every length and offset is checked against the bytes
// that remain before it is used, and a short read throws an InputError naming the file and where it happened.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {

class ByteCursor {
 public:
  // `where` describes the bytes for errors (e.g. "chunk at byte 4096"); `base` is the file offset of byte 0,
  // or 0 when the bytes were decompressed. Per-message cursors name themselves as where + number + suffix
  // ("message " 12 " of /imu"), formatted only on failure so that decoding allocates nothing.
  ByteCursor(std::string_view bytes, const std::string& file, std::string_view where, std::uint64_t base = 0)
      : bytes_(bytes), file_(file), where_(where), base_(base) {}
  ByteCursor(std::string_view bytes, const std::string& file, std::string_view where, std::uint64_t number,
             std::string_view suffix)
      : bytes_(bytes), file_(file), where_(where), suffix_(suffix), number_(number), numbered_(true) {}

  [[nodiscard]] std::size_t offset() const noexcept { return position_; }
  [[nodiscard]] std::size_t remaining() const noexcept { return bytes_.size() - position_; }
  [[nodiscard]] bool done() const noexcept { return position_ == bytes_.size(); }

  template <typename T>
  [[nodiscard]] T number(const char* what) {
    static_assert(std::is_arithmetic_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));  // the project builds for little-endian hosts
    return value;
  }
  [[nodiscard]] std::string_view take(std::uint64_t length, const char* what) {
    if (length > remaining())
      fail(std::string(what) + " needs " + std::to_string(length) + " bytes but only " + std::to_string(remaining()) +
           " remain");
    const std::string_view view = bytes_.substr(position_, static_cast<std::size_t>(length));
    position_ += static_cast<std::size_t>(length);
    return view;
  }
  // A string or byte array prefixed by its length of type L.
  template <typename L>
  [[nodiscard]] std::string_view prefixed(const char* what) {
    return take(number<L>(what), what);
  }
  void skip(std::uint64_t length, const char* what) { (void)take(length, what); }

  [[noreturn]] void fail(const std::string& problem) const {
    const std::string where =
        std::string(where_) + (numbered_ ? std::to_string(number_) : "") + std::string(suffix_);
    throw InputError(file_, 0, 0,
                     where + (base_ > 0 ? ", file byte " + std::to_string(base_ + position_)
                                         : ", its byte " + std::to_string(position_)) +
                         ": " + problem);
  }

 private:
  std::string_view bytes_;
  const std::string& file_;
  std::string_view where_;
  std::string_view suffix_;
  std::uint64_t number_ = 0;
  bool numbered_ = false;
  std::uint64_t base_ = 0;
  std::size_t position_ = 0;
};

}  // namespace imutk::io::detail
