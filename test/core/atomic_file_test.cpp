#include "imutk/core/atomic_file.hpp"

#include <gtest/gtest.h>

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


// Finding 17 of issue 13: a run killed while writing left "<out>.tmp.<pid>" for ever. The next write of the same
// output removes temporaries whose process is gone, and leaves those of a live process (this one) alone.
TEST(AtomicFile, StaleTemporariesOfTheSameOutputAreRemoved) {
  test::TempDir dir;
  const auto target = dir / "out.json";
  // A pid above the kernel's limit (4194304 at most) belongs to no process.
  const auto stale = dir / "out.json.tmp.99999999";
  const auto other = dir / "other.json.tmp.99999999";
  for (const auto& path : {stale, other}) write_file_atomically(path, "half");
  std::filesystem::copy_file(stale, dir / "out.json.tmp.1");  // pid 1 (init) is alive
  write_file_atomically(target, "{}");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(other)) << "another output's temporary is not ours to remove";
  EXPECT_TRUE(std::filesystem::exists(dir / "out.json.tmp.1")) << "a live process's temporary stays";
  EXPECT_EQ(read_file(target), "{}");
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

}  // namespace
}  // namespace imutk
