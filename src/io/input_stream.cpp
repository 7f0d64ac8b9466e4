#include "input_stream.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {

InputStream::InputStream(const std::filesystem::path& path) : name_(path.string()) {
  if (path == "-") {
    fd_ = STDIN_FILENO;
    owned_ = false;
  } else {
    do fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) throw IoError("cannot open '" + name_ + "': " + std::strerror(errno));
  }
  struct stat info {};
  const bool known = ::fstat(fd_, &info) == 0;
  if (!known || S_ISDIR(info.st_mode)) {
    const std::string why = !known ? std::strerror(errno) : "it is a folder";
    if (owned_) ::close(fd_);
    throw IoError("cannot read '" + name_ + "': " + why);
  }
  if (S_ISREG(info.st_mode) && info.st_size > 0) {
    regular_size_ = static_cast<std::uint64_t>(info.st_size);
    ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
  }
}

InputStream::~InputStream() {
  if (owned_ && fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::size_t InputStream::raw_read(char* out, std::size_t room) {
  if (ended_ || room == 0) return 0;
  for (;;) {
    const ssize_t got = ::read(fd_, out, room);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw IoError("cannot read '" + name_ + "': " + std::strerror(errno));
    ended_ = got == 0;
    return static_cast<std::size_t>(got);
  }
}

std::string_view InputStream::peek(std::size_t length) {
  while (head_.size() < length && !ended_) {
    const std::size_t have = head_.size();
    head_.resize(length);
    head_.resize(have + raw_read(head_.data() + have, length - have));
  }
  return std::string_view(head_).substr(0, std::min(length, head_.size()));
}

std::size_t InputStream::read(char* out, std::size_t room) {
  if (head_used_ < head_.size()) {
    const std::size_t n = std::min(room, head_.size() - head_used_);
    std::memcpy(out, head_.data() + head_used_, n);
    head_used_ += n;
    return n;
  }
  return raw_read(out, room);
}

bool InputStream::read_at(std::uint64_t offset, char* out, std::size_t length) const {
  if (regular_size_ == 0 || offset > regular_size_ || length > regular_size_ - offset) return false;
  std::size_t done = 0;
  while (done < length) {
    const ssize_t got = ::pread(fd_, out + done, length - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    done += static_cast<std::size_t>(got);
  }
  return true;
}

bool is_stream_input(const std::filesystem::path& path) {
  if (path == "-") return true;
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && !S_ISDIR(info.st_mode) && !(S_ISREG(info.st_mode) && info.st_size > 0);
}

}  // namespace imutk::io::detail
