// MCAP (https://mcap.dev/spec, major version 0) with ROS 2 CDR messages: the file is read record by record from
// the start, chunks one at a time (decompressed with zstd or lz4 frames and their CRC checked), so it need not be
// indexed and memory holds at most one chunk. The summary section is read too: it may define channels that have
// no messages.
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "byte_cursor.hpp"
#include "file_window.hpp"
#include "imu_collector.hpp"
#include "imutk/io/reader.hpp"
#include "ros2_imu.hpp"

namespace imutk::io {
namespace {

using detail::ByteCursor;

constexpr std::string_view magic{"\x89MCAP0\r\n", 8};
constexpr std::size_t record_header_size = 9;  // opcode u8, content length u64

enum Opcode : std::uint8_t { header = 1, footer = 2, schema = 3, channel = 4, message = 5, chunk = 6 };

std::string record_name(std::uint8_t opcode) {
  switch (opcode) {
    case schema: return "schema record";
    case channel: return "channel record";
    case message: return "message record";
    case chunk: return "chunk";
    default: return "record (opcode " + std::to_string(opcode) + ")";
  }
}

// For per-record cursors, without allocating: "<name> at byte " followed by the record's offset.
std::string_view record_at(std::uint8_t opcode) {
  switch (opcode) {
    case schema: return "schema record at byte ";
    case channel: return "channel record at byte ";
    case message: return "message record at byte ";
    default: return "chunk at byte ";
  }
}

struct ChannelInfo {
  std::string topic;
  std::string of_topic;                 // " of <topic>", for errors
  detail::ImuSeries* series = nullptr;  // null: not read
  bool cdr = false;
};

class McapReader {
 public:
  McapReader(const std::filesystem::path& path, const ReadOptions& options)
      : source_(path.string()), file_(path), collector_(options, source_, "mcap", "--topic"), options_(options) {
    // An uncompressed sensor_msgs/Imu message record takes about 350 bytes; compressed files get less, which
    // only means the vectors grow.
    collector_.expect_messages(static_cast<std::size_t>(file_.size() / 350));
  }

  ImuLog read() {
    const std::uint64_t size = file_.size();
    if (size < 2 * magic.size() || file_.view(0, magic.size()) != magic)
      throw InputError(source_, 0, 0, "not an MCAP file (no leading magic)");
    std::uint64_t offset = magic.size();
    bool ended = false;
    while (!ended) {
      if (size - offset < record_header_size)
        throw InputError(source_, 0, 0,
                         "truncated at byte " + std::to_string(offset) + ": the file ends without a Footer record");
      ByteCursor head(file_.view(offset, record_header_size), source_, "record", offset);
      const auto opcode = head.number<std::uint8_t>("opcode");
      const auto length = head.number<std::uint64_t>("record length");
      if (length > size - offset - record_header_size)
        throw InputError(source_, 0, 0,
                         record_name(opcode) + " at byte " + std::to_string(offset) + " claims " + std::to_string(length) + " bytes but only " +
                             std::to_string(size - offset - record_header_size) + " remain (truncated file?)");
      const std::uint64_t content = offset + record_header_size;
      if (opcode == footer) {
        ended = true;
      } else if (opcode == chunk || opcode == schema || opcode == channel || opcode == message) {
        ByteCursor record(file_.view(content, static_cast<std::size_t>(length)), source_, record_at(opcode), offset,
                          "");
        if (opcode == chunk)
          read_chunk(record, "chunk at byte " + std::to_string(offset));
        else
          read_record(opcode, record);
      }
      offset = content + length;
      if (options_.progress && (++records_ & 0xfff) == 0)
        options_.progress(static_cast<double>(offset) / static_cast<double>(size), "reading MCAP");
    }
    if (file_.view(size - magic.size(), magic.size()) != magic)
      throw InputError(source_, 0, 0, "truncated: no trailing MCAP magic at the end of the file");
    return collector_.finish();
  }

 private:
  std::string source_;
  detail::FileWindow file_;
  detail::ImuCollector collector_;
  const ReadOptions& options_;
  std::map<std::uint16_t, std::string> schemas_;  // id -> name (schema encoding ros2msg or ros2idl)
  std::map<std::uint16_t, ChannelInfo> channels_;
  std::vector<char> decompressed_;
  std::uint64_t records_ = 0;

  void read_record(std::uint8_t opcode, ByteCursor& record) {
    if (opcode == schema) {
      const auto id = record.number<std::uint16_t>("schema id");
      schemas_[id] = std::string(record.prefixed<std::uint32_t>("schema name"));
    } else if (opcode == channel) {
      const auto id = record.number<std::uint16_t>("channel id");
      const auto schema_id = record.number<std::uint16_t>("channel schema id");
      const std::string topic(record.prefixed<std::uint32_t>("channel topic"));
      const std::string encoding(record.prefixed<std::uint32_t>("channel message encoding"));
      if (channels_.contains(id)) return;  // channels may be repeated (in chunks and the summary)
      const auto found = schemas_.find(schema_id);
      const std::string type = found == schemas_.end() ? "(schema " + std::to_string(schema_id) + ")" : found->second;
      ChannelInfo info{topic, " of " + topic, nullptr, encoding == "cdr"};
      const bool imu = type == detail::ros2_imu_type && info.cdr;
      info.series = collector_.topic(topic, imu || type != detail::ros2_imu_type ? type : type + " in " + encoding, imu,
                                     detail::ImuChannels::all);
      channels_[id] = info;
    } else if (opcode == message) {
      const auto id = record.number<std::uint16_t>("message channel id");
      const auto found = channels_.find(id);
      if (found == channels_.end()) record.fail("message on channel " + std::to_string(id) + ", which is not defined");
      if (!found->second.series) return;
      record.skip(4, "message sequence");
      const auto log_time = record.number<std::uint64_t>("message log time");
      record.skip(8, "message publish time");
      ByteCursor data(record.take(record.remaining(), "message data"), source_, "message ",
                      found->second.series->size() + 1, found->second.of_topic);
      const detail::ImuMessage imu = detail::decode_ros2_imu(data);
      found->second.series->add(imu.stamp_ns, static_cast<std::int64_t>(log_time), imu.values);
    }
  }

  void read_chunk(ByteCursor& record, const std::string& where) {
    record.skip(16, "chunk message start and end times");
    const auto uncompressed_size = record.number<std::uint64_t>("chunk uncompressed size");
    const auto uncompressed_crc = record.number<std::uint32_t>("chunk uncompressed CRC");
    const std::string compression(record.prefixed<std::uint32_t>("chunk compression"));
    const std::string_view compressed = record.prefixed<std::uint64_t>("chunk records");
    std::string_view records;
    if (compression.empty()) {
      if (compressed.size() != uncompressed_size) record.fail("chunk records length differs from its uncompressed size");
      records = compressed;
    } else {
      // A chunk never exceeds what its compression can expand to; the bound keeps a corrupt size from allocating.
      const std::uint64_t bound = compression == "zstd" ? ZSTD_getFrameContentSize(compressed.data(), compressed.size())
                                                        : uncompressed_size;
      if (uncompressed_size > (std::uint64_t{1} << 32) || (compression == "zstd" && bound != uncompressed_size))
        record.fail("chunk uncompressed size " + std::to_string(uncompressed_size) + " does not match its data");
      decompressed_.resize(static_cast<std::size_t>(uncompressed_size));
      if (compression == "zstd") {
        const std::size_t got = ZSTD_decompress(decompressed_.data(), decompressed_.size(), compressed.data(),
                                                compressed.size());
        if (ZSTD_isError(got) || got != uncompressed_size)
          record.fail(std::string("zstd chunk does not decompress: ") +
                      (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "wrong size"));
      } else if (compression == "lz4") {
        decompress_lz4(record, compressed);
      } else {
        record.fail("unsupported chunk compression '" + compression + "'");
      }
      records = std::string_view(decompressed_.data(), decompressed_.size());
    }
    if (uncompressed_crc != 0) {
      const auto crc = static_cast<std::uint32_t>(
          crc32_z(0, reinterpret_cast<const Bytef*>(records.data()), records.size()));
      if (crc != uncompressed_crc) record.fail("chunk CRC mismatch (corrupt chunk)");
    }
    const std::string inside = where + ", inside the chunk";
    const std::string record_at = where + ", record at chunk byte ";
    ByteCursor inner(records, source_, inside);
    while (!inner.done()) {
      const std::size_t start = inner.offset();
      const auto opcode = inner.number<std::uint8_t>("opcode");
      const auto length = inner.number<std::uint64_t>("record length");
      ByteCursor content(inner.take(length, "record"), source_, record_at, start, "");
      read_record(opcode, content);
    }
  }

  void decompress_lz4(ByteCursor& record, std::string_view compressed) {
    LZ4F_dctx* raw = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) throw std::bad_alloc();
    const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> context(
        raw, &LZ4F_freeDecompressionContext);
    std::size_t in_done = 0, out_done = 0;
    while (in_done < compressed.size()) {
      std::size_t in = compressed.size() - in_done, out = decompressed_.size() - out_done;
      const std::size_t hint = LZ4F_decompress(context.get(), decompressed_.data() + out_done, &out,
                                               compressed.data() + in_done, &in, nullptr);
      if (LZ4F_isError(hint)) record.fail(std::string("lz4 chunk does not decompress: ") + LZ4F_getErrorName(hint));
      in_done += in;
      out_done += out;
      if (hint == 0) break;
      if (in == 0 && out == 0) record.fail("lz4 chunk is longer than its uncompressed size");
    }
    if (out_done != decompressed_.size()) record.fail("lz4 chunk decompresses to fewer bytes than its stated size");
  }
};

}  // namespace

ImuLog read_mcap(const std::filesystem::path& path, const ReadOptions& options) {
  return McapReader(path, options).read();
}

}  // namespace imutk::io
