#pragma once
// Sequential reads of a binary file through a window of a few MiB, so a reader holds at most one window (or one
// record larger than it) of the file at a time.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "text_source.hpp"

namespace imutk::io::detail {

class FileWindow {
 public:
  explicit FileWindow(const std::filesystem::path& path) : file_(path) {}
  [[nodiscard]] std::uint64_t size() const noexcept { return file_.size(); }
  // Bytes [offset, offset + length), which the caller has checked lie within the file; valid until the next call.
  [[nodiscard]] std::string_view view(std::uint64_t offset, std::size_t length) {
    if (offset < start_ || offset + length > start_ + bytes_.size()) {
      start_ = offset;
      bytes_ = file_.read(offset, std::max(length, window_size), buffer_);
    }
    return std::string_view(bytes_).substr(static_cast<std::size_t>(offset - start_), length);
  }
  // Bytes [offset, offset + length) read straight into `buffer` (no copy through the window).
  [[nodiscard]] std::string_view read_into(std::uint64_t offset, std::size_t length, std::vector<char>& buffer) const {
    return file_.read(static_cast<std::size_t>(offset), length, buffer);
  }

 private:
  static constexpr std::size_t window_size = std::size_t{4} << 20;
  TextSource file_;
  std::vector<char> buffer_;
  std::string_view bytes_;
  std::uint64_t start_ = 0;
};

}  // namespace imutk::io::detail
