#include "text_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {

TextSource::TextSource(const std::filesystem::path& path) : path_(path.string()) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw IoError("cannot open " + path_ + ": " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd_, &info) != 0 || S_ISDIR(info.st_mode)) {
    const std::string reason = S_ISDIR(info.st_mode) ? "it is a folder" : std::strerror(errno);
    ::close(fd_);
    throw IoError("cannot read " + path_ + ": " + reason);
  }
  size_ = static_cast<std::size_t>(info.st_size);
  ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
}

TextSource::~TextSource() {
  if (fd_ >= 0) ::close(fd_);
}

std::string_view TextSource::read(std::size_t offset, std::size_t length, std::vector<char>& buffer) const {
  offset = std::min(offset, size_);
  length = std::min(length, size_ - offset);
  if (fd_ < 0) return text_.substr(offset, length);
  if (buffer.size() < length) buffer.resize(length);
  return {buffer.data(), read_into(offset, buffer.data(), length)};
}

std::size_t TextSource::read_into(std::size_t offset, char* out, std::size_t length) const {
  offset = std::min(offset, size_);
  length = std::min(length, size_ - offset);
  if (fd_ < 0) {
    if (length > 0) std::memcpy(out, text_.data() + offset, length);
    return length;
  }
  std::size_t done = 0;
  while (done < length) {
    const ssize_t got = ::pread(fd_, out + done, length - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw IoError("cannot read " + path_ + ": " + std::strerror(errno));
    if (got == 0) throw IoError("cannot read " + path_ + ": it shrank while being read");
    done += static_cast<std::size_t>(got);
  }
  return length;
}

}  // namespace imutk::io::detail
