#include "imutk/core/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <sstream>
#include <system_error>

#include "imutk/core/error.hpp"

namespace imutk {
namespace {

// Whether `name` is "<anything>.tmp.<pid>" with pid a process that no longer exists (a live one may be writing it).
bool left_by_dead_process(const std::string& name) {
  const auto dot = name.rfind(".tmp.");
  if (dot == std::string::npos || dot == 0) return false;
  const std::string digits = name.substr(dot + 5);
  if (digits.empty() || digits.size() > 10 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  const long pid = std::stol(digits);
  if (pid > std::numeric_limits<pid_t>::max()) return true;  // beyond every process id
  return pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH);
}

std::string describe_file_type(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory: return "a folder";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "a special file";
  }
}

// fsync of a file or folder by name; `what` names it in the error.
void sync(const std::filesystem::path& path, int flags, const std::string& what) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open " + what + " to flush it: " + std::strerror(errno));
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file system without fsync (e.g. a pipe)
  const int saved = errno;
  ::close(fd);
  if (!ok) throw IoError("cannot flush " + what + " to disk: " + std::strerror(saved));
}

// The file a write to `path` lands on: a symlink is followed to its final target (which may not exist yet, as the
// shell's `>` creates it), so that the rename replaces the target and not the link.
std::filesystem::path resolve_links(const std::filesystem::path& path) {
  constexpr int kMaxLinks = 40;  // the kernel's own limit (ELOOP)
  std::filesystem::path current = path;
  for (int hops = 0; hops <= kMaxLinks; ++hops) {
    std::error_code ec;
    if (!std::filesystem::is_symlink(std::filesystem::symlink_status(current, ec))) return current;
    const std::filesystem::path target = std::filesystem::read_symlink(current, ec);
    if (ec) throw IoError("cannot read the link " + current.string() + ": " + ec.message());
    current = target.is_absolute() ? target : current.parent_path() / target;
  }
  throw IoError("cannot write " + path.string() + ": too many levels of symbolic links");
}

// Asked of the path as given, so that the kernel follows /proc's links (/dev/stdout onto a pipe reads "pipe:[N]",
// which is no path to resolve by hand).
bool is_stream_target(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  return std::filesystem::is_character_file(status) || std::filesystem::is_fifo(status);
}

}  // namespace

void remove_stale_temporaries(const std::filesystem::path& folder) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (!left_by_dead_process(it->path().filename().string())) continue;
    std::error_code ignored;
    const auto status = it->symlink_status(ignored);
    if (std::filesystem::is_regular_file(status))
      std::filesystem::remove(it->path(), ignored);
    else if (std::filesystem::is_directory(status) &&
             std::filesystem::is_regular_file(it->path() / staging_marker, ignored))
      std::filesystem::remove_all(it->path(), ignored);
  }
}

void remove_stale_temporaries_beside(const std::filesystem::path& output) {
  if (output.empty() || output == "-" || is_stream_target(output)) return;
  std::filesystem::path target;
  try {
    target = resolve_links(output);
  } catch (const IoError&) {
    return;  // the write itself reports the link
  }
  remove_stale_temporaries(target.has_parent_path() ? target.parent_path() : std::filesystem::path("."));
}

void check_output_target(const std::filesystem::path& path) {
  if (is_stream_target(path)) return;
  std::error_code ec;
  const auto status = std::filesystem::status(resolve_links(path), ec);
  if (!std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return;
  throw IoError("cannot write " + path.string() + ": it is " + describe_file_type(status.type()) +
                ", not a regular file");
}

AtomicFile::AtomicFile(std::filesystem::path path) : requested_(std::move(path)) {
  if (is_stream_target(requested_)) {
    // A device or a pipe (/dev/null, /dev/stdout, a FIFO) is a stream, not a file to replace: written in place.
    direct_ = true;
    path_ = requested_;
    out_.open(path_, std::ios::binary);
    if (!out_) throw IoError("cannot write " + requested_.string() + ": " + std::strerror(errno));
    return;
  }
  check_output_target(requested_);
  path_ = resolve_links(requested_);
  if (path_.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
    if (ec) throw IoError("cannot create folder " + path_.parent_path().string() + ": " + ec.message());
  }
  remove_stale_temporaries(path_.has_parent_path() ? path_.parent_path() : std::filesystem::path("."));
  temporary_ = path_;
  temporary_ += ".tmp." + std::to_string(::getpid());
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError("cannot write " + temporary_.string() + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !direct_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw IoError("cannot write " + requested_.string() + " (disk full or file closed?)");
  out_.close();
  if (direct_) {
    if (out_.fail()) throw IoError("cannot write " + requested_.string());
    committed_ = true;
    return;
  }
  // Data on disk before the rename, and the rename itself after it: a crash leaves the old file or the new one.
  sync(temporary_, O_RDONLY, temporary_.string());
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw IoError("cannot rename " + temporary_.string() + " to " + path_.string() + ": " + ec.message());
  committed_ = true;
  const std::filesystem::path folder = path_.has_parent_path() ? path_.parent_path() : std::filesystem::path(".");
  sync(folder, O_RDONLY | O_DIRECTORY, "folder " + folder.string());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

std::string read_file(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) throw IoError("cannot read " + path.string() + ": it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open " + path.string() + ": " + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw IoError("cannot read " + path.string());
  return std::move(content).str();
}

}  // namespace imutk
