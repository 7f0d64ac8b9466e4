#pragma once
// The bytes of a text log: a file read piece by piece with pread (the page cache is never mapped into the
// process, so a big log does not count twice in resident memory, and each piece is parsed while it is still in
// the CPU cache), or text already in memory.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace imutk::io::detail {

class TextSource {
 public:
  // Text in memory; it must outlive the source.
  explicit TextSource(std::string_view text) : text_(text), size_(text.size()) {}
  // A file; throws IoError naming it when it cannot be opened or is a folder.
  explicit TextSource(const std::filesystem::path& path);
  TextSource(const TextSource&) = delete;
  TextSource& operator=(const TextSource&) = delete;
  ~TextSource();

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  // Bytes [offset, offset + length) (clipped to the end): a view of the text in memory, or read into `buffer`.
  // Throws IoError when the file cannot be read. Safe to call from several threads with their own buffers.
  [[nodiscard]] std::string_view read(std::size_t offset, std::size_t length, std::vector<char>& buffer) const;
  // The same bytes copied to `out`; returns how many (fewer than `length` only at the end).
  std::size_t read_into(std::size_t offset, char* out, std::size_t length) const;

 private:
  std::string_view text_;
  std::string path_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

}  // namespace imutk::io::detail
