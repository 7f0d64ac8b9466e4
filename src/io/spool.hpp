#pragma once
// A binary log arriving on a pipe (standard input, a FIFO, `<(cat log.ulg)`): MAT, ROS bags, MCAP, ULog and SQLite
// are read at offsets, which a pipe cannot give, so its bytes are first copied into a file the reader opens by
// path. Up to `memory_limit` bytes that file is in memory (memfd); beyond, it moves to a temporary file in $TMPDIR
// (else /tmp) that is unlinked at once, so it is gone on exit, on error and after a SIGKILL. SQLite resolves the
// path it opens, which an unlinked file does not have: with `named`, the temporary file keeps its name until the
// spool is destroyed (also when an error unwinds).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "imutk/io/log.hpp"
#include "input_stream.hpp"

namespace imutk::io::detail {

inline constexpr std::size_t spool_memory_limit = std::size_t{256} << 20;

class Spool {
 public:
  // Reads `input` to its end. Throws IoError naming the input when it cannot be read or the copy cannot be
  // written (a full $TMPDIR); nothing is left behind then.
  Spool(InputStream& input, std::size_t memory_limit, bool named);
  Spool(const Spool&) = delete;
  Spool& operator=(const Spool&) = delete;
  ~Spool();

  // A path that opens the copy: /proc/self/fd/N, or the named temporary file.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] bool in_memory() const noexcept { return in_memory_; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }

 private:
  std::string name_;  // the input's, for errors
  int fd_ = -1;
  bool in_memory_ = false;
  std::size_t size_ = 0;
  std::filesystem::path named_;  // the temporary file while it has a name
  std::filesystem::path path_;
  void open_temporary(bool named);
  void release() noexcept;
  void write(const char* bytes, std::size_t length);
};

// Runs `read` on the spool's path; its log and its errors name the input instead of the spool's path.
[[nodiscard]] ImuLog read_spooled(const Spool& spool, const std::string& name,
                                  const std::function<ImuLog(const std::filesystem::path&)>& read);

}  // namespace imutk::io::detail
