#include "text_source.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "imutk/core/error.hpp"
#include "shared_data.hpp"

namespace imutk::io::detail {
namespace {

TEST(TextSource, ReadsPiecesOfFileAndMemoryAlike) {
  test::TempDir dir;
  std::string content(3 * 65536 + 17, 'x');
  for (std::size_t i = 0; i < content.size(); ++i) content[i] = static_cast<char>('a' + i % 26);
  std::ofstream(dir / "f.txt", std::ios::binary) << content;
  const TextSource file(dir / "f.txt");
  const TextSource memory{std::string_view(content)};
  ASSERT_EQ(file.size(), content.size());
  std::vector<char> buffer;
  for (const std::size_t offset : {std::size_t{0}, std::size_t{100}, content.size() - 5}) {
    EXPECT_EQ(file.read(offset, 70000, buffer), std::string_view(content).substr(offset, 70000)) << offset;
    EXPECT_EQ(memory.read(offset, 70000, buffer), std::string_view(content).substr(offset, 70000)) << offset;
  }
  EXPECT_TRUE(file.read(content.size() + 10, 5, buffer).empty());
}

TEST(TextSource, EmptyFile) {
  test::TempDir dir;
  std::ofstream(dir / "empty.txt").close();
  const TextSource file(dir / "empty.txt");
  EXPECT_EQ(file.size(), 0u);
}

TEST(TextSource, MissingFileOrFolderIsIoError) {
  test::TempDir dir;
  EXPECT_THROW(TextSource(dir / "absent.csv"), IoError);
  EXPECT_THROW(TextSource(dir.path()), IoError);
}

}  // namespace
}  // namespace imutk::io::detail
