// The folded CRC-32 against libdeflate's on every length around the folding steps (256-byte blocks, 64- and 16-byte
// tails), at every alignment, and continued across calls as MCAP's span-by-span check uses it.
#include "crc32.hpp"

#include <gtest/gtest.h>
#include <libdeflate.h>

#include <cstdint>
#include <random>
#include <string>

namespace imutk::io::detail {
namespace {

std::string random_bytes(std::size_t size) {
  std::mt19937 random(25);
  std::string bytes(size, '\0');
  for (char& byte : bytes) byte = static_cast<char>(random());
  return bytes;
}

TEST(Crc32, MatchesLibdeflateOnEveryLengthAndAlignment) {
  const std::string bytes = random_bytes(5000);
  for (std::size_t offset = 0; offset < 8; ++offset)
    for (std::size_t size = 0; size + offset <= 1200; ++size)
      ASSERT_EQ(crc32(0, bytes.data() + offset, size), libdeflate_crc32(0, bytes.data() + offset, size))
          << "offset " << offset << ", " << size << " bytes";
  EXPECT_EQ(crc32(0, bytes.data(), bytes.size()), libdeflate_crc32(0, bytes.data(), bytes.size()));
}

TEST(Crc32, ContinuesAnEarlierCrc) {
  const std::string bytes = random_bytes(70000);
  const std::uint32_t whole = libdeflate_crc32(0, bytes.data(), bytes.size());
  for (const std::size_t split : {1u, 255u, 256u, 4097u, 65536u}) {
    const std::uint32_t first = crc32(0, bytes.data(), split);
    EXPECT_EQ(crc32(first, bytes.data() + split, bytes.size() - split), whole) << "split at " << split;
  }
}

TEST(Crc32, GivesTheStandardCheckValue) {
  // The CRC-32 check value of "123456789" (Williams, "A Painless Guide to CRC Error Detection Algorithms"), and of
  // that string repeated past the folding threshold against the byte-at-a-time definition.
  EXPECT_EQ(crc32(0, "123456789", 9), 0xCBF43926u);
  std::string long_text;
  for (int i = 0; i < 100; ++i) long_text += "123456789";
  std::uint32_t reference = 0xffffffffu;
  for (const char c : long_text) {
    reference ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) reference = (reference >> 1) ^ (0xEDB88320u & (0u - (reference & 1u)));
  }
  EXPECT_EQ(crc32(0, long_text.data(), long_text.size()), ~reference);
}

}  // namespace
}  // namespace imutk::io::detail
