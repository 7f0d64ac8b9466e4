#include "imutk/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <future>
#include <iterator>

#include "imutk/core/error.hpp"
#include "shared_data.hpp"

namespace imutk {
namespace {

TEST(AtomicFile, NothingAppearsUntilCommit) {
  test::TempDir dir;
  const auto target = dir / "out.json";
  {
    AtomicFile file(target);
    file.stream() << "{}";
    EXPECT_FALSE(std::filesystem::exists(target));
  }
  EXPECT_FALSE(std::filesystem::exists(target)) << "an abandoned file must not be renamed into place";
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "the temporary file must be removed";
}

TEST(AtomicFile, CommitReplacesAnExistingFile) {
  test::TempDir dir;
  const auto target = dir / "sub" / "report.md";
  write_file_atomically(target, "old");
  write_file_atomically(target, "new content");
  EXPECT_EQ(read_file(target), "new content");
}

TEST(AtomicFile, UnwritableFolderIsAnIoError) {
  EXPECT_THROW(AtomicFile("/proc/imutk-cannot-write/x.txt"), IoError);
  EXPECT_THROW(read_file("/nonexistent/imutk/file"), IoError);
}


// Finding 17 of issue 13 and issue 21: a run killed while writing left "<out>.tmp.<pid>" for ever. Any write into the
// folder, and every command at start-up (remove_stale_temporaries_beside, apps/common), removes the temporaries
// whose process is gone, of any output, and leaves those of a live process (here init's) and other files alone.
// A file written as a killed run leaves it (not through AtomicFile, whose writes clean the folder).
void leave(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << content;
}

TEST(AtomicFile, StaleTemporariesOfDeadProcessesAreRemoved) {
  test::TempDir dir;
  const auto target = dir / "out.json";
  // A pid above the kernel's limit (4194304 at most) belongs to no process.
  const auto stale = dir / "out.json.tmp.99999999";
  const auto other = dir / "other.csv.tmp.99999999";
  for (const auto& path : {stale, other}) leave(path, "half");
  leave(dir / "out.json.tmp.1", "half");  // pid 1 (init) is alive
  leave(dir / "notes.tmp.txt", "mine");
  write_file_atomically(target, "{}");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_FALSE(std::filesystem::exists(other));
  EXPECT_TRUE(std::filesystem::exists(dir / "out.json.tmp.1")) << "a live process's temporary stays";
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.tmp.txt"));
  EXPECT_EQ(read_file(target), "{}");
}

TEST(AtomicFile, StartUpCleaningRemovesFilesAndMarkedStagingFoldersOnly) {
  test::TempDir dir;
  leave(dir / "out.csv.tmp.99999999", std::string(1000, 'x'));
  leave(dir / "report.tmp.99999999" / staging_marker, "");
  leave(dir / "report.tmp.99999999" / "results.json", "{}");
  leave(dir / "photos.tmp.99999999" / "a.jpg", "mine");  // a folder without the marker
  remove_stale_temporaries_beside(dir / "new-output.json");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.csv.tmp.99999999"));
  EXPECT_FALSE(std::filesystem::exists(dir / "report.tmp.99999999"));
  EXPECT_TRUE(std::filesystem::exists(dir / "photos.tmp.99999999" / "a.jpg"));
  remove_stale_temporaries_beside("/dev/null");  // a device's folder is not cleaned (nothing to check but no throw)
  remove_stale_temporaries_beside("-");
}

// Finding 18: reading a folder said "malformed JSON" further on; it is an I/O error naming the folder.
TEST(AtomicFile, ReadingAFolderIsAnIoErrorNamingIt) {
  test::TempDir dir;
  try {
    (void)read_file(dir.path());
    ADD_FAILURE() << "no error";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("it is a folder"), std::string::npos) << error.what();
  }
}

// Issue 21 (critical): an output onto /dev/null, run as root, turned the device into a regular file. A device is
// written in place; the file stays a character device.
TEST(AtomicFile, ACharacterDeviceIsWrittenInPlaceNotReplaced) {
  ASSERT_TRUE(std::filesystem::is_character_file("/dev/null"));
  write_file_atomically("/dev/null", "discarded\n");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null")) << "/dev/null was replaced";
  for (const auto& entry : std::filesystem::directory_iterator("/dev"))
    EXPECT_FALSE(entry.path().filename().string().starts_with("null.tmp.")) << entry.path();
}

TEST(AtomicFile, AFifoIsWrittenToNotReplaced) {
  test::TempDir dir;
  const auto fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto reader = std::async(std::launch::async, [&] {
    std::ifstream in(fifo, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  });
  write_file_atomically(fifo, "through the pipe");
  EXPECT_EQ(reader.get(), "through the pipe");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo)) << "the FIFO was replaced by a regular file";
}

TEST(AtomicFile, ASymlinkIsFollowedAndItsTargetReplaced) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "real");
  write_file_atomically(dir / "real" / "out.json", "old");
  std::filesystem::create_symlink("real/out.json", dir / "link.json");  // relative to the link's folder
  std::filesystem::create_symlink("link.json", dir / "link-to-link.json");
  write_file_atomically(dir / "link-to-link.json", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link-to-link.json"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  EXPECT_EQ(read_file(dir / "real" / "out.json"), "new");
  // A dangling link is followed as the shell's '>' would: its target is created.
  std::filesystem::create_symlink("real/created.json", dir / "dangling.json");
  write_file_atomically(dir / "dangling.json", "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "dangling.json"));
  EXPECT_EQ(read_file(dir / "real" / "created.json"), "made");
}

TEST(AtomicFile, ALinkLoopIsAnIoError) {
  test::TempDir dir;
  std::filesystem::create_symlink("b", dir / "a");
  std::filesystem::create_symlink("a", dir / "b");
  EXPECT_THROW(write_file_atomically(dir / "a", "x"), IoError);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "a"));
}

TEST(AtomicFile, ASocketOrFolderIsAnIoErrorAndStaysWhatItWas) {
  test::TempDir dir;
  const auto socket_path = dir / "sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  try {
    write_file_atomically(socket_path, "x");
    ADD_FAILURE() << "no error";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("a socket, not a regular file"), std::string::npos) << error.what();
  }
  ::close(fd);
  EXPECT_TRUE(std::filesystem::is_socket(socket_path));
  std::filesystem::create_directories(dir / "folder");
  EXPECT_THROW(write_file_atomically(dir / "folder", "x"), IoError);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "folder"));
}

}  // namespace
}  // namespace imutk
