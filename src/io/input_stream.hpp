#pragma once
// One opened input read once, in order: standard input, a FIFO, a process substitution (`<(cat log.csv)`), a
// `/proc` file, or a regular file. The format probe looks at its first bytes through peek(), and read() hands them
// back first, so the input is never reopened (reopening a FIFO blocks forever) and its size is never taken from
// stat() unless it is a regular file (a pipe's or a /proc file's st_size reads 0).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace imutk::io::detail {

class InputStream {
 public:
  // "-" is standard input (left open, and named "-" as before); anything else is opened read-only. Throws IoError
  // naming it.
  explicit InputStream(const std::filesystem::path& path);
  InputStream(const InputStream&) = delete;
  InputStream& operator=(const InputStream&) = delete;
  ~InputStream();

  // The first bytes (up to `length`, fewer only at the end of the input), without consuming them.
  [[nodiscard]] std::string_view peek(std::size_t length);
  // Up to `room` bytes; 0 at the end. Throws IoError naming the input.
  std::size_t read(char* out, std::size_t room);
  // A regular file with a size (not a /proc file) can also be read at offsets: its size, else 0.
  [[nodiscard]] std::uint64_t regular_size() const noexcept { return regular_size_; }
  // Reads `length` bytes at `offset` of a regular file; false when it is shorter. Does not move read().
  [[nodiscard]] bool read_at(std::uint64_t offset, char* out, std::size_t length) const;
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  int fd_ = -1;
  bool owned_ = true;
  std::uint64_t regular_size_ = 0;
  std::string head_;         // bytes peek() read ahead
  std::size_t head_used_ = 0;  // of head_, already handed out by read()
  bool ended_ = false;
  std::size_t raw_read(char* out, std::size_t room);
};

// Whether `path` must be read as a stream: "-", or anything that is not a regular file with a size.
[[nodiscard]] bool is_stream_input(const std::filesystem::path& path);

}  // namespace imutk::io::detail
