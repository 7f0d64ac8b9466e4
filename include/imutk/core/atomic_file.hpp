#pragma once
// Output files are written under a temporary name in the same folder and renamed on commit,
// so a failure never leaves half a file where the user expects a result. The rename is for regular files only:
// a symlink is followed to its target (the target is replaced, the link stays), a character device or FIFO
// (/dev/null, /dev/stdout, a named pipe) is written directly, and any other kind of file is an IoError.
#include <filesystem>
#include <fstream>
#include <string_view>

namespace imutk {

class AtomicFile {
 public:
  // Opens "<target>.tmp.<pid>" beside the link-resolved target for writing (or the device itself); throws IoError
  // when it cannot, or when the target is a folder, block device or socket.
  explicit AtomicFile(std::filesystem::path path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  std::ostream& stream() { return out_; }
  // Flushes, closes and renames onto the final path; throws IoError on any failure.
  void commit();
  // The path as given (a link is not resolved here).
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return requested_; }

 private:
  std::filesystem::path path_;       // where the bytes land: the link-resolved target
  std::filesystem::path requested_;  // what the user named, for messages
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
  bool direct_ = false;  // a device or FIFO, written in place
};

// Throws IoError when `path` (its links followed) is something an output cannot go to: a folder, a block device, a
// socket. A missing file, a regular file, a character device and a FIFO pass. Commands call it before any work.
void check_output_target(const std::filesystem::path& path);

// A folder built under a temporary name ("<name>.tmp.<pid>", report/writer.hpp) holds a file of this name, so that
// only such folders are removed as stale temporaries, never a user's folder that happens to be named alike.
inline constexpr const char* staging_marker = ".imutk-staging";

// Removes from `folder` the temporaries of killed runs: every regular file "<name>.tmp.<pid>", and every folder of
// that name holding staging_marker, whose process pid no longer exists. Those of live processes stay. Errors are
// ignored (a temporary that cannot be removed is no reason to refuse the work). AtomicFile calls it for its target's
// folder; commands call it at start-up for each output (apps/common).
void remove_stale_temporaries(const std::filesystem::path& folder);

// remove_stale_temporaries on the folder the output lands in (its links followed); nothing for "-", a character
// device or a FIFO.
void remove_stale_temporaries_beside(const std::filesystem::path& output);

// Writes the whole content atomically (creating parent folders as needed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws IoError naming the file when it cannot.
std::string read_file(const std::filesystem::path& path);

}  // namespace imutk
