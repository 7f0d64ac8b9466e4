// The spool of a binary log on a pipe (issue 21): in memory up to its bound, beyond it a temporary file in
// $TMPDIR that is never left behind (unlinked at once, or removed with the spool when SQLite needs its name),
// and errors naming the input rather than the spool.
#include "spool.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "imutk/core/error.hpp"
#include "shared_data.hpp"

namespace imutk::io::detail {
namespace {

namespace fs = std::filesystem;

// $TMPDIR pointing at a fresh folder for one test, restored afterwards.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    if (const char* before = std::getenv("TMPDIR")) before_ = before;
    ::setenv("TMPDIR", folder_.path().c_str(), 1);
  }
  ~TemporaryFolder() {
    if (before_) ::setenv("TMPDIR", before_->c_str(), 1);
    else ::unsetenv("TMPDIR");
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  [[nodiscard]] const fs::path& path() const { return folder_.path(); }
  [[nodiscard]] std::size_t files() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path()), fs::directory_iterator()));
  }

 private:
  test::TempDir folder_;
  std::optional<std::string> before_;
};

std::string bytes_of(std::size_t count) {
  std::string bytes(count, '\0');
  for (std::size_t i = 0; i < count; ++i) bytes[i] = static_cast<char>((i * 7919) % 251);
  return bytes;
}

std::string read_back(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class SpoolTest : public ::testing::Test {
 protected:
  test::TempDir dir;    // made before $TMPDIR is changed, so outside the folder that is counted
  TemporaryFolder tmp;
  const std::string bytes = bytes_of(3'000'000);  // beyond one 1 MiB read
  fs::path input() {
    std::ofstream(dir / "in.bin", std::ios::binary) << bytes;
    return dir / "in.bin";
  }
};

TEST_F(SpoolTest, UpToTheBoundInMemory) {
  InputStream stream(input());
  const Spool spool(stream, bytes.size(), false);
  EXPECT_TRUE(spool.in_memory());
  EXPECT_EQ(spool.size(), bytes.size());
  EXPECT_EQ(read_back(spool.path()), bytes);
  EXPECT_EQ(tmp.files(), 0U);
}

TEST_F(SpoolTest, BeyondTheBoundAnUnlinkedFileInTmpdir) {
  InputStream stream(input());
  ASSERT_EQ(stream.peek(16), bytes.substr(0, 16));  // as the probe leaves it
  const Spool spool(stream, 1'500'000, false);
  EXPECT_FALSE(spool.in_memory());
  EXPECT_EQ(read_back(spool.path()), bytes) << "the bytes held in memory moved to the file, in order";
  EXPECT_EQ(tmp.files(), 0U) << "unlinked at once: nothing to leave behind even after a SIGKILL";
}

TEST_F(SpoolTest, NamedForSqliteAndRemovedWithTheSpool) {
  {
    InputStream stream(input());
    const Spool spool(stream, spool_memory_limit, true);
    EXPECT_FALSE(spool.in_memory());
    EXPECT_EQ(spool.path().parent_path(), tmp.path());
    EXPECT_EQ(tmp.files(), 1U);
    EXPECT_EQ(read_back(spool.path()), bytes);
  }
  EXPECT_EQ(tmp.files(), 0U);
}

TEST_F(SpoolTest, ErrorsNameTheInputNotTheSpool) {
  InputStream stream(input());
  const Spool spool(stream, spool_memory_limit, true);
  const std::string path = spool.path().string();
  const auto fails = [&](auto error) {
    return [error](const fs::path&) -> ImuLog { throw error; };
  };
  try {
    (void)read_spooled(spool, "-", fails(InputError(path, 0, 0, "truncated: " + path + " ends early")));
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "-");
    EXPECT_EQ(error.problem(), "truncated: - ends early");
  }
  try {
    (void)read_spooled(spool, "-", fails(UsageError(path + ": several IMU topics")));
    FAIL();
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "-: several IMU topics");
  }
  const ImuLog log = read_spooled(spool, "-", [](const fs::path& p) {
    ImuLog read;
    read.source = p.string();
    return read;
  });
  EXPECT_EQ(log.source, "-");
}

TEST_F(SpoolTest, AnUnwritableTmpdirIsAnIoErrorLeavingNothing) {
  ::setenv("TMPDIR", (tmp.path() / "absent").c_str(), 1);
  InputStream stream(input());
  try {
    const Spool spool(stream, 1000, false);
    FAIL() << "spooled into a folder that does not exist";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find(dir.path().string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("absent"), std::string::npos) << error.what();
  }
  EXPECT_EQ(tmp.files(), 0U);
}

}  // namespace
}  // namespace imutk::io::detail
