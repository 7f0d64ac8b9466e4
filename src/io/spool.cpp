#include "spool.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::io::detail {
namespace {

std::string errno_text() { return std::strerror(errno); }

void write_all(int fd, const char* bytes, std::size_t length, const std::string& what) {
  while (length > 0) {
    const ssize_t done = ::write(fd, bytes, length);
    if (done < 0 && errno == EINTR) continue;
    if (done < 0) throw IoError(what + ": " + errno_text());
    bytes += done;
    length -= static_cast<std::size_t>(done);
  }
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

Spool::Spool(InputStream& input, std::size_t memory_limit, bool named) : name_(input.name()) {
  try {
    if (named) {
      open_temporary(true);
    } else {
      fd_ = ::memfd_create("imutk-spool", MFD_CLOEXEC);
      if (fd_ < 0) open_temporary(false);  // no memfd (old kernel, seccomp): straight to $TMPDIR
      else in_memory_ = true;
    }
    std::vector<char> buffer(std::size_t{1} << 20);
    for (std::size_t got; (got = input.read(buffer.data(), buffer.size())) > 0;) {
      if (in_memory_ && size_ + got > memory_limit) {
        // Too big to hold: the bytes so far move to a temporary file, and the rest follows them there.
        const int memory = fd_;
        fd_ = -1;
        in_memory_ = false;
        try {
          open_temporary(false);
          std::vector<char> moved(buffer.size());
          for (std::size_t at = 0; at < size_;) {
            const ssize_t n = ::pread(memory, moved.data(), std::min(moved.size(), size_ - at), static_cast<off_t>(at));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) throw IoError("cannot spool '" + name_ + "': reading its copy in memory: " + errno_text());
            write_all(fd_, moved.data(), static_cast<std::size_t>(n), "cannot spool '" + name_ + "' to " + path_.string());
            at += static_cast<std::size_t>(n);
          }
        } catch (...) {
          ::close(memory);
          throw;
        }
        ::close(memory);
      }
      write(buffer.data(), got);
    }
    if (!named_.empty()) path_ = named_;
    else path_ = "/proc/self/fd/" + std::to_string(fd_);
  } catch (...) {
    release();  // a constructor that throws runs no destructor
    throw;
  }
}

Spool::~Spool() { release(); }

void Spool::release() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!named_.empty()) ::unlink(named_.c_str());
  named_.clear();
}

void Spool::open_temporary(bool named) {
  const char* folder = std::getenv("TMPDIR");
  std::string pattern = std::string(folder && *folder ? folder : "/tmp") + "/imutk-spool-XXXXXX";
  fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
  if (fd_ < 0) throw IoError("cannot spool '" + name_ + "': cannot create " + pattern + ": " + errno_text());
  if (named) {
    named_ = pattern;
  } else {
    ::unlink(pattern.c_str());  // the descriptor keeps the file; its name is not needed (opened via /proc/self/fd)
  }
  path_ = pattern;
}

void Spool::write(const char* bytes, std::size_t length) {
  write_all(fd_, bytes, length,
            "cannot spool '" + name_ + "'" + (in_memory_ ? std::string(" in memory") : " to " + path_.string()));
  size_ += length;
}

ImuLog read_spooled(const Spool& spool, const std::string& name,
                    const std::function<ImuLog(const std::filesystem::path&)>& read) {
  const std::string path = spool.path().string();
  try {
    ImuLog log = read(spool.path());
    log.source = name;
    return log;
  } catch (const InputError& error) {
    throw InputError(error.file() == path ? name : replace_all(error.file(), path, name), error.line(), error.column(),
                     replace_all(error.problem(), path, name));
  } catch (const UsageError& error) {
    throw UsageError(replace_all(error.what(), path, name));
  } catch (const IoError& error) {
    throw IoError(replace_all(error.what(), path, name));
  }
}

}  // namespace imutk::io::detail
