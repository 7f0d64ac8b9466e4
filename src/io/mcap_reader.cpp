// MCAP (https://mcap.dev/spec, major version 0) with ROS 2 CDR messages. The file is read record by record from
// the start, so it need not be indexed; the summary section is read too (it may define channels without messages).
// Two stages on two threads, like the CSV reader's parallel parse: one reads the file, checks every record length
// against the bytes that remain, and decompresses and CRC-checks each chunk (zstd, lz4 frames); the other decodes
// the messages. Between them at most a few blocks of records (a chunk, or about 1 MiB of top-level records) are in
// memory.
#include <libdeflate.h>
#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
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
constexpr std::size_t batch_size = std::size_t{1} << 20;

enum Opcode : std::uint8_t {
  header = 1, footer = 2, schema = 3, channel = 4, message = 5, chunk = 6, statistics = 11
};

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
    default: return "message record at byte ";
  }
}

// A run of records as they are laid out in the file (opcode, length, content): a chunk's records, or top-level
// records copied from the file.
struct Block {
  std::vector<char> raw;       // a chunk record as read from the file
  std::vector<char> records;   // decompressed chunk records, or top-level records
  std::string_view view;       // the records: into `records`, or into `raw` for an uncompressed chunk
  std::string chunk;           // "chunk at byte N", or empty for top-level records
  std::uint64_t base = 0;      // top-level: file offset of records[0]
  std::uint64_t end = 0;       // file offset reached, for progress
  std::exception_ptr error;    // the reading stage failed here; rethrown in order by the decoding stage
  bool last = false;
};

class BlockQueue {
 public:
  // Blocks while full; false when the consumer has stopped.
  bool push(Block block) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return stopped_ || blocks_.size() < capacity; });
    if (stopped_) return false;
    blocks_.push_back(std::move(block));
    changed_.notify_all();
    return true;
  }
  // Used blocks go back to the reading stage, so their buffers (and pages) are reused instead of reallocated.
  void recycle(Block block) {
    std::lock_guard lock(mutex_);
    if (spare_.size() < capacity + 2) spare_.push_back(std::move(block));
  }
  Block fresh() {
    std::lock_guard lock(mutex_);
    if (spare_.empty()) return {};
    Block block = std::move(spare_.back());
    spare_.pop_back();
    block.records.clear();
    block.view = {};
    block.chunk.clear();
    block.base = block.end = 0;
    block.error = nullptr;
    block.last = false;
    return block;
  }
  Block pop() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !blocks_.empty(); });
    Block block = std::move(blocks_.front());
    blocks_.pop_front();
    changed_.notify_all();
    return block;
  }
  void stop() {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
  }

 private:
  static constexpr std::size_t capacity = 3;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Block> blocks_;
  std::vector<Block> spare_;
  bool stopped_ = false;
};

// The reading stage.
class BlockReader {
 public:
  BlockReader(const std::filesystem::path& path, const std::string& source, BlockQueue& queue)
      : source_(source), file_(path), queue_(queue) {}

  void run() {
    try {
      read();
    } catch (...) {
      Block failed;
      failed.error = std::current_exception();
      failed.last = true;
      queue_.push(std::move(failed));
    }
  }

 private:
  const std::string& source_;
  detail::FileWindow file_;
  BlockQueue& queue_;
  Block batch_;

  bool flush(std::uint64_t end, bool last = false) {
    if (batch_.records.empty() && !last) return true;
    batch_.view = std::string_view(batch_.records.data(), batch_.records.size());
    batch_.end = end;
    batch_.last = last;
    const bool open = queue_.push(std::move(batch_));
    batch_ = queue_.fresh();
    return open;
  }

  void read() {
    const std::uint64_t size = file_.size();
    if (size < 2 * magic.size() || file_.view(0, magic.size()) != magic)
      throw InputError(source_, 0, 0, "not an MCAP file (no leading magic)");
    std::uint64_t offset = magic.size();
    for (;;) {
      if (size - offset < record_header_size)
        throw InputError(source_, 0, 0,
                         "truncated at byte " + std::to_string(offset) + ": the file ends without a Footer record");
      ByteCursor head(file_.view(offset, record_header_size), source_, "record", offset);
      const auto opcode = head.number<std::uint8_t>("opcode");
      const auto length = head.number<std::uint64_t>("record length");
      if (length > size - offset - record_header_size)
        throw InputError(source_, 0, 0,
                         record_name(opcode) + " at byte " + std::to_string(offset) + " claims " +
                             std::to_string(length) + " bytes but only " +
                             std::to_string(size - offset - record_header_size) + " remain (truncated file?)");
      const std::uint64_t next = offset + record_header_size + length;
      if (opcode == footer) break;
      if (opcode == chunk) {
        if (!flush(offset)) return;
        const std::string where = "chunk at byte " + std::to_string(offset);
        Block block = queue_.fresh();
        ByteCursor record(file_.read_into(offset + record_header_size, static_cast<std::size_t>(length), block.raw),
                          source_, where, offset + record_header_size);
        block.chunk = where;
        block.end = next;
        block.view = read_chunk(record, block.records);
        if (!queue_.push(std::move(block))) return;
      } else if (opcode == schema || opcode == channel || opcode == message) {
        if (batch_.records.empty()) batch_.base = offset;
        const std::string_view bytes = file_.view(offset, static_cast<std::size_t>(record_header_size + length));
        batch_.records.insert(batch_.records.end(), bytes.begin(), bytes.end());
        if (batch_.records.size() >= batch_size && !flush(next)) return;
      } else if (!batch_.records.empty() && !flush(offset)) {
        return;  // a record the decoder does not need ends the run, so offsets stay contiguous
      }
      offset = next;
    }
    if (file_.view(size - magic.size(), magic.size()) != magic)
      throw InputError(source_, 0, 0, "truncated: no trailing MCAP magic at the end of the file");
    flush(size, true);
  }

  // The chunk's records: a view into the record itself when uncompressed, else decompressed into `out`.
  std::string_view read_chunk(ByteCursor& record, std::vector<char>& out) {
    record.skip(16, "chunk message start and end times");
    const auto uncompressed_size = record.number<std::uint64_t>("chunk uncompressed size");
    const auto uncompressed_crc = record.number<std::uint32_t>("chunk uncompressed CRC");
    const std::string compression(record.prefixed<std::uint32_t>("chunk compression"));
    const std::string_view compressed = record.prefixed<std::uint64_t>("chunk records");
    // A corrupt size must not allocate gigabytes: zstd frames state their size, and no chunk exceeds 4 GiB.
    if (uncompressed_size > (std::uint64_t{1} << 32) ||
        (compression.empty() && compressed.size() != uncompressed_size) ||
        (compression == "zstd" &&
         ZSTD_getFrameContentSize(compressed.data(), compressed.size()) != uncompressed_size))
      record.fail("chunk uncompressed size " + std::to_string(uncompressed_size) + " does not match its data");
    std::string_view records = compressed;
    if (!compression.empty()) {
      out.resize(static_cast<std::size_t>(uncompressed_size));
      records = std::string_view(out.data(), out.size());
    }
    if (compression == "zstd") {
      const std::size_t got = ZSTD_decompress(out.data(), out.size(), compressed.data(), compressed.size());
      if (ZSTD_isError(got) || got != uncompressed_size)
        record.fail(std::string("zstd chunk does not decompress: ") +
                    (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "wrong size"));
    } else if (compression == "lz4") {
      decompress_lz4(record, compressed, out);
    } else if (!compression.empty()) {
      record.fail("unsupported chunk compression '" + compression + "'");
    }
    // CRC-32 (the zlib/IEEE polynomial) through libdeflate, whose carry-less-multiply version is about 3x zlib's.
    if (uncompressed_crc != 0 && libdeflate_crc32(0, records.data(), records.size()) != uncompressed_crc)
      record.fail("chunk CRC mismatch (corrupt chunk)");
    return records;
  }

  static void decompress_lz4(ByteCursor& record, std::string_view compressed, std::vector<char>& out) {
    LZ4F_dctx* raw = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) throw std::bad_alloc();
    const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> context(
        raw, &LZ4F_freeDecompressionContext);
    std::size_t in_done = 0, out_done = 0;
    while (in_done < compressed.size()) {
      std::size_t in = compressed.size() - in_done, room = out.size() - out_done;
      const std::size_t hint =
          LZ4F_decompress(context.get(), out.data() + out_done, &room, compressed.data() + in_done, &in, nullptr);
      if (LZ4F_isError(hint)) record.fail(std::string("lz4 chunk does not decompress: ") + LZ4F_getErrorName(hint));
      in_done += in;
      out_done += room;
      if (hint == 0) break;
      if (in == 0 && room == 0) record.fail("lz4 chunk is longer than its uncompressed size");
    }
    if (out_done != out.size()) record.fail("lz4 chunk decompresses to fewer bytes than its stated size");
  }
};

// Messages per channel id from the summary's Statistics record, so that the columns are reserved once. Empty when
// the file has no summary or anything in it does not add up; the full pass then reports what is wrong.
std::map<std::uint16_t, std::uint64_t> summary_message_counts(const std::filesystem::path& path,
                                                              const std::string& source) {
  std::map<std::uint16_t, std::uint64_t> counts;
  detail::FileWindow file(path);
  constexpr std::size_t footer_size = record_header_size + 20;  // summary start, summary offset start, CRC
  const std::uint64_t size = file.size();
  if (size < 2 * magic.size() + footer_size) return counts;
  const std::uint64_t footer_at = size - magic.size() - footer_size;
  try {
    ByteCursor footer(file.view(footer_at, footer_size), source, "footer");
    if (footer.number<std::uint8_t>("opcode") != Opcode::footer || footer.number<std::uint64_t>("length") != 20)
      return counts;
    const auto summary_start = footer.number<std::uint64_t>("summary start");
    if (summary_start < magic.size() || summary_start >= footer_at || footer_at - summary_start > (64u << 20))
      return counts;
    std::vector<char> buffer;
    ByteCursor summary(file.read_into(summary_start, static_cast<std::size_t>(footer_at - summary_start), buffer),
                       source, "summary");
    while (!summary.done()) {
      const auto opcode = summary.number<std::uint8_t>("opcode");
      ByteCursor record(summary.prefixed<std::uint64_t>("record"), source, "summary record");
      if (opcode != Opcode::statistics) continue;
      record.skip(8 + 2 + 4 + 4 + 4 + 4 + 8 + 8, "statistics counts and times");
      ByteCursor map(record.prefixed<std::uint32_t>("channel message counts"), source, "channel message counts");
      while (!map.done()) {
        const auto id = map.number<std::uint16_t>("channel id");
        counts[id] = map.number<std::uint64_t>("message count");
      }
      break;
    }
  } catch (const InputError&) {
    counts.clear();
  }
  return counts;
}

struct ChannelInfo {
  std::string topic;
  std::string of_topic;                 // " of <topic>", for errors
  detail::ImuSeries* series = nullptr;  // null: not read
};

// The decoding stage.
class McapReader {
 public:
  McapReader(const std::filesystem::path& path, const ReadOptions& options)
      : source_(path.string()),
        path_(path),
        collector_(options, source_, "mcap", "--topic"),
        options_(options),
        file_size_(std::filesystem::file_size(path)),
        counts_(summary_message_counts(path, source_)) {
    // Without a count: an uncompressed sensor_msgs/Imu message record takes about 350 bytes; compressed files
    // get less, which only means the columns grow.
    collector_.expect_messages(static_cast<std::size_t>(file_size_ / 350));
  }

  ImuLog read() {
    BlockQueue queue;
    BlockReader reader(path_, source_, queue);
    std::thread reading([&] { reader.run(); });
    struct Join {
      BlockQueue& queue;
      std::thread& thread;
      ~Join() {
        queue.stop();
        thread.join();
      }
    } join{queue, reading};
    const double size = static_cast<double>(std::max<std::uint64_t>(file_size_, 1));
    for (;;) {
      Block block = queue.pop();
      if (block.error) std::rethrow_exception(block.error);
      decode(block);
      if (options_.progress) options_.progress(static_cast<double>(block.end) / size, "reading MCAP");
      if (block.last) break;
      queue.recycle(std::move(block));
    }
    return collector_.finish();
  }

 private:
  std::string source_;
  std::filesystem::path path_;
  detail::ImuCollector collector_;
  const ReadOptions& options_;
  std::uint64_t file_size_;
  std::map<std::uint16_t, std::uint64_t> counts_;  // channel id -> messages, from the summary
  std::map<std::uint16_t, std::string> schemas_;  // id -> name (schema encoding ros2msg or ros2idl)
  std::map<std::uint16_t, ChannelInfo> channels_;

  void decode(const Block& block) {
    const std::string inside = block.chunk + ", inside the chunk";
    const std::string record_at_chunk = block.chunk + ", record at chunk byte ";
    ByteCursor records(block.view, source_,
                       block.chunk.empty() ? "records" : inside, block.chunk.empty() ? block.base : 0);
    while (!records.done()) {
      const std::size_t start = records.offset();
      const auto opcode = records.number<std::uint8_t>("opcode");
      const auto length = records.number<std::uint64_t>("record length");
      const std::string_view content = records.take(length, "record");
      if (opcode != schema && opcode != channel && opcode != message) continue;
      if (block.chunk.empty()) {
        ByteCursor record(content, source_, record_at(opcode), block.base + start, "");
        read_record(opcode, record);
      } else {
        ByteCursor record(content, source_, record_at_chunk, start, "");
        read_record(opcode, record);
      }
    }
  }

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
      const bool imu = type == detail::ros2_imu_type && encoding == "cdr";
      const std::string listed = type == detail::ros2_imu_type && !imu ? type + " in " + encoding : type;
      // A count is trusted only as far as the file could hold it (even compressed, a message takes some bytes).
      const auto count = counts_.find(id);
      const std::size_t messages =
          count == counts_.end() ? 0 : static_cast<std::size_t>(std::min(count->second, file_size_ / 16));
      channels_[id] = {topic, " of " + topic,
                       collector_.topic(topic, listed, imu, detail::ImuChannels::all, messages)};
    } else {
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
};

}  // namespace

ImuLog read_mcap(const std::filesystem::path& path, const ReadOptions& options) {
  return McapReader(path, options).read();
}

}  // namespace imutk::io
