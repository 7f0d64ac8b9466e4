// The record walk that guards rosbag_storage: hand-made ROS 1 bags (format 2.0, built here record by record, with
// chunks compressed by the same roslz4 and libbz2 that rosbag uses), each corrupted in one way, must be refused
// as bad input naming the file and the byte offset of the record at fault; the intact ones must pass.
#include "ros1_bag_check.hpp"

#include <bzlib.h>
#include <gtest/gtest.h>
#include <roslz4/lz4s.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "imutk/core/error.hpp"
#include "shared_data.hpp"

namespace imutk::io::detail {
namespace {

namespace fs = std::filesystem;

template <typename T>
std::string little(T value) {
  std::string bytes(sizeof(T), '\0');
  std::memcpy(bytes.data(), &value, sizeof(T));
  return bytes;
}
std::string field(const std::string& name, const std::string& value) {
  return little(static_cast<std::uint32_t>(name.size() + 1 + value.size())) + name + "=" + value;
}
std::string op(std::uint8_t code) { return field("op", std::string(1, static_cast<char>(code))); }
std::string record(const std::string& header, const std::string& data) {
  return little(static_cast<std::uint32_t>(header.size())) + header + little(static_cast<std::uint32_t>(data.size())) +
         data;
}

std::string compress(const std::string& codec, std::string content) {
  if (codec == "none") return content;
  std::string out(content.size() * 2 + 1024, '\0');
  auto size = static_cast<unsigned>(out.size());
  const int status =
      codec == "lz4"
          ? roslz4_buffToBuffCompress(content.data(), static_cast<unsigned>(content.size()), out.data(), &size, 6)
          : BZ2_bzBuffToBuffCompress(out.data(), &size, content.data(), static_cast<unsigned>(content.size()), 9, 0, 30);
  EXPECT_EQ(status, 0) << codec;
  out.resize(size);
  return out;
}

// A bag as rosbag writes one: version line, bag header, one chunk (a connection record and three messages of
// pseudo-random bytes), its index record, then the connection record and the chunk info. Offsets kept for
// corrupting them.
struct Bag {
  std::string bytes;
  std::size_t chunk = 0, index = 0, connection = 0, chunk_info = 0;
  std::size_t chunk_size_field = 0;  // the value of the chunk header's size field
  std::size_t chunk_data = 0;        // where the chunk's stored (compressed) bytes start
  std::vector<std::uint32_t> messages;  // their offsets in the uncompressed chunk
};

// `second_message_fields` are appended to the second message's header.
Bag make_bag(const std::string& codec, const std::string& second_message_fields = "") {
  const std::string connection_header = op(7) + field("conn", little<std::uint32_t>(0)) + field("topic", "/imu");
  const std::string connection_data = field("topic", "/imu") + field("type", "sensor_msgs/Imu") +
                                      field("md5sum", "6a62c6daae103f4ff57a132d6f95cec2") +
                                      field("message_definition", "float64 x\n");
  const std::string connection = record(connection_header, connection_data);
  Bag bag;
  std::string content = connection;
  std::uint32_t noise = 12345;
  for (int i = 0; i < 3; ++i) {
    bag.messages.push_back(static_cast<std::uint32_t>(content.size()));
    std::string payload(400, '\0');  // pseudo-random, 1200 bytes in all: bzip2 cannot shrink them
    for (char& c : payload) c = static_cast<char>((noise = noise * 1103515245 + 12345) >> 24);
    content += record(op(2) + field("conn", little<std::uint32_t>(0)) + field("time", little<std::uint64_t>(i)) +
                          (i == 1 ? second_message_fields : ""),
                      payload);
  }
  const std::string stored = compress(codec, content);
  std::string index_data;
  for (int i = 0; i < 3; ++i) index_data += little<std::uint64_t>(i) + little(bag.messages[i]);

  const auto bag_header = [&](std::uint64_t index_position) {
    return record(op(3) + field("index_pos", little(index_position)) + field("conn_count", little<std::uint32_t>(1)) +
                      field("chunk_count", little<std::uint32_t>(1)),
                  std::string(64, ' '));
  };
  bag.bytes = "#ROSBAG V2.0\n" + bag_header(0);
  bag.chunk = bag.bytes.size();
  const std::string chunk_header = op(5) + field("compression", codec) +
                                   field("size", little(static_cast<std::uint32_t>(content.size())));
  bag.chunk_size_field = bag.chunk + 4 + chunk_header.size() - 4;
  bag.chunk_data = bag.chunk + 4 + chunk_header.size() + 4;
  bag.bytes += record(chunk_header, stored);
  bag.index = bag.bytes.size();
  bag.bytes += record(op(4) + field("ver", little<std::uint32_t>(1)) + field("conn", little<std::uint32_t>(0)) +
                          field("count", little<std::uint32_t>(3)),
                      index_data);
  bag.connection = bag.bytes.size();
  bag.bytes += connection;
  bag.chunk_info = bag.bytes.size();
  bag.bytes += record(op(6) + field("ver", little<std::uint32_t>(1)) + field("chunk_pos", little<std::uint64_t>(bag.chunk)) +
                          field("start_time", little<std::uint64_t>(0)) + field("end_time", little<std::uint64_t>(2)) +
                          field("count", little<std::uint32_t>(1)),
                      little<std::uint32_t>(0) + little<std::uint32_t>(3));
  bag.bytes.replace(13, bag_header(0).size(), bag_header(bag.connection));
  return bag;
}

void put32(std::string& bytes, std::size_t at, std::uint32_t value) { bytes.replace(at, 4, little(value)); }

class Ros1BagCheck : public testing::TestWithParam<const char*> {
 protected:
  // The check's verdict on `bytes`: empty when it passes, else the error message.
  std::string verdict(const std::string& bytes) {
    const fs::path path = dir_ / "test.bag";
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    try {
      check_ros1_bag(path, path.string());
      return {};
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
      return error.what();
    }
  }
  // Expects `bytes` refused at the record at `offset` with a message containing `what`.
  void expect_refused(const std::string& bytes, std::size_t offset, const std::string& what) {
    const std::string message = verdict(bytes);
    ASSERT_FALSE(message.empty()) << "accepted; expected: " << what;
    EXPECT_NE(message.find("record at byte " + std::to_string(offset) + ":"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
  test::TempDir dir_;
};

TEST_P(Ros1BagCheck, AnIntactBagPasses) { EXPECT_EQ(verdict(make_bag(GetParam()).bytes), ""); }

TEST_P(Ros1BagCheck, AnOversizedHeaderLengthIsRefused) {
  Bag bag = make_bag(GetParam());
  put32(bag.bytes, bag.chunk, 0x89ABCDEF);  // the fuzzer's find: rosbag allocated 2.3 GB for it
  expect_refused(bag.bytes, bag.chunk, "a record header of 2309737967 bytes");
}

TEST_P(Ros1BagCheck, DataBeyondTheEndOfTheFileIsRefused) {
  Bag bag = make_bag(GetParam());
  const std::size_t data_length_at = bag.bytes.size() - 8 - 4;  // the chunk info's data_len (its data: 8 bytes)
  put32(bag.bytes, data_length_at, 9);
  expect_refused(bag.bytes, bag.chunk_info, "record data of 9 bytes, 8 remain in the file");
}

TEST_P(Ros1BagCheck, AChunkLargerThanTheFileIsRefused) {
  Bag bag = make_bag(GetParam());
  put32(bag.bytes, bag.chunk_data - 4, static_cast<std::uint32_t>(bag.bytes.size()));
  expect_refused(bag.bytes, bag.chunk, "record data of " + std::to_string(bag.bytes.size()) + " bytes");
}

TEST_P(Ros1BagCheck, AnAbsurdUncompressedSizeIsRefusedBeforeDecompressing) {
  Bag bag = make_bag(GetParam());
  put32(bag.bytes, bag.chunk_size_field, 0x50000000);  // 1.25 GiB
  const std::string codec = GetParam();
  expect_refused(bag.bytes, bag.chunk,
                 codec == "none"  ? "but stores"
                 : codec == "lz4" ? "more than lz4 can expand"
                                  : "more than the 1024 MiB limit for one chunk");
}

// (An uncompressed chunk's size must equal its stored length: checked above.)
class Ros1BagCheckCompressed : public Ros1BagCheck {};

TEST_P(Ros1BagCheckCompressed, AnUncompressedSizeThatIsNotTheContentsIsRefused) {
  for (const int change : {-1, +1}) {
    Bag bag = make_bag(GetParam());
    std::uint32_t size;
    std::memcpy(&size, bag.bytes.data() + bag.chunk_size_field, sizeof size);
    put32(bag.bytes, bag.chunk_size_field, static_cast<std::uint32_t>(size + change));
    expect_refused(bag.bytes, bag.chunk, change < 0 ? "decompresses to more than" : "its header declares");
  }
}

TEST_P(Ros1BagCheck, AnIndexEntryThatMissesAMessageIsRefused) {
  Bag bag = make_bag(GetParam());
  const std::size_t second_offset = bag.connection - 12 + 8;  // the last entry's offset field
  put32(bag.bytes, second_offset, bag.messages[2] + 1);
  expect_refused(bag.bytes, bag.index, "index entry 3 (file byte " + std::to_string(bag.connection - 12) +
                                          ") points at byte " + std::to_string(bag.messages[2] + 1));
}

// rosbag keeps the last of two fields with one name: a message header ending in op=7 is a connection record to
// it, which it would skip by its header alone and then read the message's data as the next record.
TEST_P(Ros1BagCheck, TheLastOfRepeatedFieldsCounts) {
  const Bag bag = make_bag(GetParam(), op(7));
  expect_refused(bag.bytes, bag.index, "index entry 2 (file byte " + std::to_string(bag.connection - 24) +
                                           ") points at byte " + std::to_string(bag.messages[1]));
}

TEST_P(Ros1BagCheck, CountsThatTheFileCannotHoldAreRefused) {
  const Bag bag = make_bag(GetParam());
  const auto header_field = [&](const std::string& name) {
    return bag.bytes.find(name + "=") + name.size() + 1;  // the first record with that field: the bag header's
  };
  std::string connections = bag.bytes;
  put32(connections, header_field("conn_count"), 1000000);
  expect_refused(connections, bag.chunk_info, "connection record 2 expected");
  std::string chunks = bag.bytes;
  put32(chunks, header_field("chunk_count"), 1000000);
  expect_refused(chunks, bag.bytes.size(), "the file ends after 1 of the 1000000 chunk info records");
  std::string entries = bag.bytes;
  put32(entries, bag.bytes.find("count=", bag.index) + 6, 1000000);
  expect_refused(entries, bag.index, "is not 1000000 index entries of 12 bytes");
}

TEST_P(Ros1BagCheck, AFieldLongerThanItsHeaderIsRefused) {
  Bag bag = make_bag(GetParam());
  put32(bag.bytes, bag.index + 4, 1000);  // the index record's first field length
  expect_refused(bag.bytes, bag.index, "the field at its byte 0 claims 1000 bytes");
}

TEST_P(Ros1BagCheck, AChunkPositionOffAChunkIsRefused) {
  Bag bag = make_bag(GetParam());
  const std::size_t at = bag.bytes.find("chunk_pos=", bag.chunk_info) + 10;
  bag.bytes.replace(at, 8, little<std::uint64_t>(bag.chunk + 1));
  expect_refused(bag.bytes, bag.chunk_info, "is not where a chunk starts");
}

TEST_P(Ros1BagCheck, ASecondChunkInfoForOneChunkIsRefused) {
  Bag bag = make_bag(GetParam());
  const std::string chunk_info = bag.bytes.substr(bag.chunk_info);
  bag.bytes += chunk_info;  // rosbag would read the chunk's index twice, each entry twice in memory
  put32(bag.bytes, bag.bytes.find("chunk_count=") + 12, 2);
  expect_refused(bag.bytes, bag.bytes.size() - chunk_info.size(), "a second chunk info for the chunk at byte " +
                                                                     std::to_string(bag.chunk));
}

// Cut at every byte, the record boundaries among them: never accepted, always refused at a named offset.
TEST_P(Ros1BagCheck, EveryTruncationIsRefused) {
  const Bag bag = make_bag(GetParam());
  for (std::size_t cut = 0; cut < bag.bytes.size(); ++cut) {
    const std::string message = verdict(bag.bytes.substr(0, cut));
    ASSERT_FALSE(message.empty()) << "accepted when cut at " << cut << " of " << bag.bytes.size();
    EXPECT_NE(message.find("record at byte "), std::string::npos) << message;
  }
  for (const std::size_t boundary : {bag.chunk, bag.index})
    EXPECT_NE(verdict(bag.bytes.substr(0, boundary)).find("index_pos"), std::string::npos) << boundary;
  EXPECT_NE(verdict(bag.bytes.substr(0, bag.connection)).find("ends after 0 of the 1 connection"), std::string::npos);
  EXPECT_NE(verdict(bag.bytes.substr(0, bag.chunk_info)).find("ends after 0 of the 1 chunk info"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Codecs, Ros1BagCheck, testing::Values("none", "lz4", "bz2"));
INSTANTIATE_TEST_SUITE_P(Codecs, Ros1BagCheckCompressed, testing::Values("lz4", "bz2"));

TEST(Ros1BagCheckInside, ACorruptRecordInsideAnUncompressedChunkIsRefused) {
  test::TempDir dir;
  Bag bag = make_bag("none");
  put32(bag.bytes, bag.chunk_data + bag.messages[1], 0x7FFFFFFF);  // the second message's header_len
  const fs::path path = dir / "inner.bag";
  std::ofstream(path, std::ios::binary).write(bag.bytes.data(), static_cast<std::streamsize>(bag.bytes.size()));
  try {
    check_ros1_bag(path, path.string());
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("record at byte " + std::to_string(bag.chunk) + ": chunk, its " +
                                             "uncompressed byte " + std::to_string(bag.messages[1]) + ":"),
              std::string::npos)
        << error.what();
  }
}

TEST(Ros1BagCheckInside, AnLz4BlockLargerThanItsFrameAllowsIsRefused) {
  test::TempDir dir;
  Bag bag = make_bag("lz4");
  put32(bag.bytes, bag.chunk_data + 7, (std::uint32_t{1} << 20) + 1);  // the first block's size; the frame: 1 MiB
  const fs::path path = dir / "block.bag";
  std::ofstream(path, std::ios::binary).write(bag.bytes.data(), static_cast<std::streamsize>(bag.bytes.size()));
  try {
    check_ros1_bag(path, path.string());
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("lz4 frame byte 7: a block of 1048577 bytes"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace imutk::io::detail
