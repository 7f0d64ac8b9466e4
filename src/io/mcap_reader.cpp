// MCAP (https://mcap.dev/spec, major version 0) with ROS 2 CDR messages. The file is read record by record from
// the start, so it need not be indexed; the summary section is read too (it may define channels without messages),
// and its Statistics record, when there is one, sizes the columns before the first message.
// Work is shared by two tasks of core/parallel: the scanning task reads the file in order, checks every record length
// against the bytes that remain and hands on blocks (a chunk as stored, or about 1 MiB of top-level records);
// preparing a chunk (zstd or lz4 decompression, then one walk over its records that decodes each message's CDR
// ahead and computes the CRC span by span, while the bytes are still in the CPU cache) is done by whichever task is
// free, the earliest chunk first; the decoding task hands the blocks' messages to the columns in file order. At most
// `pool_size` blocks are in memory.
#include "mcap_reader.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "byte_cursor.hpp"
#include "crc32.hpp"
#include "file_window.hpp"
#include "imutk/core/parallel.hpp"
#include "ros2_imu.hpp"

namespace imutk::io {
namespace {

using detail::ByteCursor;

constexpr std::string_view magic{"\x89MCAP0\r\n", 8};
constexpr std::size_t record_header_size = 9;  // opcode u8, content length u64
constexpr std::size_t batch_size = std::size_t{1} << 20;
constexpr std::size_t pool_size = 4;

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

// Messages per channel id from the summary's Statistics record, so that the columns are reserved once. Empty when
// the file has no summary or anything in it does not add up; the full pass then reports what is wrong.
std::map<std::uint16_t, std::uint64_t> summary_message_counts(detail::FileWindow& file, const std::string& source) {
  std::map<std::uint16_t, std::uint64_t> counts;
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

// Byte offsets in a message record's content: channel id u16, sequence u32, log time u64, publish time u64, data.
constexpr std::size_t message_log_time_at = 6;
constexpr std::size_t message_data_at = 22;

// A run of records as they are laid out in the file (opcode, length, content): a chunk's records, or top-level
// records copied from the file.
struct Block {
  // A schema, channel or message record of a chunk, found by the preparing task; a message is decoded there too
  // when its bytes allow (whether its channel is an IMU one is known only in file order, to the decoding task).
  struct Entry {
    std::size_t at = 0;  // offset of the record in `view`
    bool decoded = false;
    std::uint16_t channel = 0;
    std::int64_t log_time = 0;
    detail::ImuMessage imu;
  };

  enum class State { raw, preparing, ready };
  State state = State::ready;
  std::vector<char> raw;           // a chunk record's content as read from the file
  std::vector<char> decompressed;  // its records; resized, never cleared, so reuse fills no bytes
  std::vector<char> records;       // top-level records
  std::string_view view;           // the records to decode
  std::string chunk;               // "chunk at byte N", or empty for top-level records
  std::uint64_t base = 0;          // top-level: file offset of records[0]; chunk: of its content
  std::uint64_t end = 0;           // file offset reached, for progress
  std::exception_ptr error;        // reading or preparing failed here; rethrown in order by the decoder
  bool last = false;
  std::vector<Entry> entries;  // a chunk's records found ahead, in order; cleared, never shrunk
  std::size_t walked = 0;      // the bytes of `view` they cover (all, unless a record's length is wrong)

  void reset() {
    state = State::ready;
    records.clear();
    entries.clear();
    walked = 0;
    view = {};
    chunk.clear();
    base = end = 0;
    error = nullptr;
    last = false;
  }
};

// Whether a zstd frame can decompress to `size` bytes: the size its header states, or, when the header states none
// (streamed compression), no more than 32768 times its bytes (a 128 KiB RLE block takes at least 4 bytes: RFC 8878,
// 3.1.1.2). The decompression then checks the size exactly.
bool zstd_size_fits(std::string_view frame, std::uint64_t size) {
  const unsigned long long stated = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (stated == ZSTD_CONTENTSIZE_UNKNOWN) return size / 32768 <= frame.size();
  return stated == size;
}

// Walks a chunk's records as the decoder will, noting the ones it reads and decoding each message ahead, and
// returns the CRC-32 of the bytes (0 unless `crc_wanted`), summed span by span behind the walk so that each span is
// still in the cache: one pass over the decompressed bytes instead of two. Stops at a record whose length does
// not fit, which the decoder then reports.
std::uint32_t read_ahead(std::string_view records, bool crc_wanted, std::vector<Block::Entry>& entries,
                         std::size_t& walked) {
  constexpr std::size_t crc_span = std::size_t{64} << 10;
  std::uint32_t crc = 0;
  std::size_t position = 0, summed = 0;
  const auto sum_to = [&](std::size_t end) {
    if (crc_wanted) crc = detail::crc32(crc, records.data() + summed, end - summed);
    summed = end;
  };
  while (records.size() - position >= record_header_size) {
    const auto opcode = static_cast<std::uint8_t>(records[position]);
    std::uint64_t length = 0;
    std::memcpy(&length, records.data() + position + 1, sizeof length);
    if (length > records.size() - position - record_header_size) break;
    if (opcode == schema || opcode == channel || opcode == message) {
      const std::string_view content = records.substr(position + record_header_size, static_cast<std::size_t>(length));
      Block::Entry& entry = entries.emplace_back();
      entry.at = position;
      entry.decoded = opcode == message && content.size() >= message_data_at &&
                      detail::try_decode_ros2_imu(content.substr(message_data_at), entry.imu);
      if (entry.decoded) {
        std::memcpy(&entry.channel, content.data(), sizeof entry.channel);
        std::memcpy(&entry.log_time, content.data() + message_log_time_at, sizeof entry.log_time);
      }
    }
    position += record_header_size + static_cast<std::size_t>(length);
    if (position - summed >= crc_span) sum_to(position);
  }
  walked = position;
  sum_to(records.size());
  return crc;
}

// Decompresses and checks chunks; one per task, so that its decompression contexts are reused.
class ChunkPreparer {
 public:
  ChunkPreparer() : zstd_(ZSTD_createDCtx(), &ZSTD_freeDCtx), lz4_(nullptr, &LZ4F_freeDecompressionContext) {
    LZ4F_dctx* context = nullptr;
    if (!zstd_ || LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION))) throw std::bad_alloc();
    lz4_.reset(context);
  }

  // Never throws: a failure is left in block.error for the decoder to meet in file order.
  void prepare(Block& block, const std::string& source) noexcept {
    try {
      ByteCursor record(std::string_view(block.raw.data(), block.raw.size()), source, block.chunk, block.base);
      block.view = records_of(record, block);
    } catch (...) {
      block.error = std::current_exception();
    }
  }

 private:
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> zstd_;
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> lz4_;

  // The chunk's records: a view into the record itself when uncompressed, else decompressed into the block's
  // buffer; its records found and decoded ahead into the block.
  std::string_view records_of(ByteCursor& record, Block& block) {
    std::vector<char>& out = block.decompressed;
    record.skip(16, "chunk message start and end times");
    const auto uncompressed_size = record.number<std::uint64_t>("chunk uncompressed size");
    const auto uncompressed_crc = record.number<std::uint32_t>("chunk uncompressed CRC");
    const std::string_view compression = record.prefixed<std::uint32_t>("chunk compression");
    const std::string_view compressed = record.prefixed<std::uint64_t>("chunk records");
    // A corrupt size must not allocate gigabytes: no chunk exceeds 4 GiB, and a zstd frame states its size, or,
    // written by a streaming compressor (rosbag2 does), cannot expand beyond what its smallest blocks allow.
    if (uncompressed_size > (std::uint64_t{1} << 32) ||
        (compression.empty() && compressed.size() != uncompressed_size) ||
        (compression == "zstd" && !zstd_size_fits(compressed, uncompressed_size)))
      record.fail("chunk uncompressed size " + std::to_string(uncompressed_size) + " does not match its data");
    std::string_view records = compressed;
    if (!compression.empty()) {
      out.resize(static_cast<std::size_t>(uncompressed_size));
      records = std::string_view(out.data(), out.size());
    }
    if (compression == "zstd") {
      const std::size_t got =
          ZSTD_decompressDCtx(zstd_.get(), out.data(), out.size(), compressed.data(), compressed.size());
      if (ZSTD_isError(got) || got != uncompressed_size)
        record.fail(std::string("zstd chunk does not decompress: ") +
                    (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "wrong size"));
    } else if (compression == "lz4") {
      decompress_lz4(record, compressed, out);
    } else if (!compression.empty()) {
      record.fail("unsupported chunk compression '" + std::string(compression) + "'");
    }
    // The CRC is detail::crc32: folded on 512-bit registers it took 0.067 s of CPU for the 3.07 GB of the 12 h
    // bench file's chunks, libdeflate's 0.22 s, Debian's zlib crc32_z 0.67 s (in cache, one core, load 5-6).
    if (read_ahead(records, uncompressed_crc != 0, block.entries, block.walked) != uncompressed_crc &&
        uncompressed_crc != 0)
      record.fail("chunk CRC mismatch (corrupt chunk)");
    return records;
  }

  void decompress_lz4(ByteCursor& record, std::string_view compressed, std::vector<char>& out) {
    LZ4F_resetDecompressionContext(lz4_.get());
    std::size_t in_done = 0, out_done = 0;
    while (in_done < compressed.size()) {
      std::size_t in = compressed.size() - in_done, room = out.size() - out_done;
      const std::size_t hint =
          LZ4F_decompress(lz4_.get(), out.data() + out_done, &room, compressed.data() + in_done, &in, nullptr);
      if (LZ4F_isError(hint)) record.fail(std::string("lz4 chunk does not decompress: ") + LZ4F_getErrorName(hint));
      in_done += in;
      out_done += room;
      if (hint == 0) break;
      if (in == 0 && room == 0) record.fail("lz4 chunk is longer than its uncompressed size");
    }
    if (out_done != out.size()) record.fail("lz4 chunk decompresses to fewer bytes than its stated size");
  }
};

// Reads the file in order into blocks.
class Scanner {
 public:
  Scanner(detail::FileWindow& file, const std::string& source) : file_(file), source_(source) {}

  // Fills `block` with the next run of records; false once the file has been read (that block is the last).
  bool next(Block& block) {
    try {
      if (!started_) start();
      if (read(block)) return true;
      if (file_.view(file_.size() - magic.size(), magic.size()) != magic)
        throw InputError(source_, 0, 0, "truncated: no trailing MCAP magic at the end of the file");
    } catch (...) {
      block.reset();
      block.error = std::current_exception();
    }
    block.last = true;
    return false;
  }

 private:
  detail::FileWindow& file_;
  const std::string& source_;
  std::uint64_t offset_ = magic.size();
  bool started_ = false;

  void start() {
    started_ = true;
    if (file_.size() < 2 * magic.size() || file_.view(0, magic.size()) != magic)
      throw InputError(source_, 0, 0, "not an MCAP file (no leading magic)");
  }

  // A chunk, or the top-level records up to the next chunk (at most about batch_size); false at the footer,
  // with the records before it in the block.
  bool read(Block& block) {
    const std::uint64_t size = file_.size();
    block.base = offset_;
    for (;;) {
      if (size - offset_ < record_header_size)
        throw InputError(source_, 0, 0,
                         "truncated at byte " + std::to_string(offset_) + ": the file ends without a Footer record");
      ByteCursor head(file_.view(offset_, record_header_size), source_, "record", offset_);
      const auto opcode = head.number<std::uint8_t>("opcode");
      const auto length = head.number<std::uint64_t>("record length");
      if (length > size - offset_ - record_header_size)
        throw InputError(source_, 0, 0,
                         record_name(opcode) + " at byte " + std::to_string(offset_) + " claims " +
                             std::to_string(length) + " bytes but only " +
                             std::to_string(size - offset_ - record_header_size) + " remain (truncated file?)");
      const std::uint64_t next = offset_ + record_header_size + length;
      if (opcode == footer) {
        finish_records(block);
        return false;
      }
      if (opcode == chunk) {
        if (!block.records.empty()) return finish_records(block);
        block.state = Block::State::raw;
        block.chunk = "chunk at byte " + std::to_string(offset_);
        block.base = offset_ + record_header_size;
        (void)file_.read_into(block.base, static_cast<std::size_t>(length), block.raw);
        block.raw.resize(static_cast<std::size_t>(length));
        block.end = offset_ = next;
        return true;
      }
      if (opcode == schema || opcode == channel || opcode == message) {
        const std::string_view bytes = file_.view(offset_, static_cast<std::size_t>(record_header_size + length));
        block.records.insert(block.records.end(), bytes.begin(), bytes.end());
        offset_ = next;
        if (block.records.size() >= batch_size) return finish_records(block);
        continue;
      }
      offset_ = next;
      if (!block.records.empty()) return finish_records(block);  // records the decoder skips end the run, so
      block.base = offset_;                                      // that its offsets stay contiguous
    }
  }

  bool finish_records(Block& block) {
    block.view = std::string_view(block.records.data(), block.records.size());
    block.end = offset_;
    return true;
  }
};

// The blocks between the two tasks: free ones, and those handed on in file order.
class Pipeline {
 public:
  // Nothing here allocates once constructed, so the scanning task cannot fail outside its blocks.
  explicit Pipeline(std::size_t blocks) : blocks_(blocks) {
    for (auto& block : blocks_) free_.push_back(&block);
    queue_.reserve(blocks);
  }

  // The scanning task: reads while a block is free, otherwise prepares chunks; returns when the file has been
  // read and no chunk is left to prepare, or when stopped.
  void scan(Scanner& scanner, ChunkPreparer& preparer, const std::string& source) {
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return stopped_ || scanned_ || !free_.empty() || first_raw(); });
      if (stopped_) return;
      if (!scanned_ && !free_.empty()) {
        Block* block = free_.back();
        free_.pop_back();
        lock.unlock();
        block->reset();
        const bool more = scanner.next(*block);
        lock.lock();
        queue_.push_back(block);
        scanned_ = !more;
      } else if (Block* block = first_raw()) {
        prepare(*block, preparer, source, lock);
      } else {
        return;  // scanned, and every chunk is prepared or being prepared
      }
      changed_.notify_all();
    }
  }

  // The decoding task: the next block in file order, prepared (here, if the other task has not started on it);
  // while the other task prepares it, this one prepares a later chunk.
  Block* next(ChunkPreparer& preparer, const std::string& source) {
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return !queue_.empty() && (queue_.front()->state != Block::State::preparing ||
                                                           first_raw()); });
      Block* front = queue_.front();
      if (front->state == Block::State::ready) {
        queue_.erase(queue_.begin());
        return front;
      }
      prepare(front->state == Block::State::raw ? *front : *first_raw(), preparer, source, lock);
      changed_.notify_all();
    }
  }

  void recycle(Block* block) {
    const std::lock_guard lock(mutex_);
    free_.push_back(block);
    changed_.notify_all();
  }

  void stop() {
    const std::lock_guard lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Block> blocks_;
  std::vector<Block*> free_;
  std::vector<Block*> queue_;  // in file order
  bool scanned_ = false, stopped_ = false;

  Block* first_raw() const {
    for (Block* block : queue_)
      if (block->state == Block::State::raw) return block;
    return nullptr;
  }

  static void prepare(Block& block, ChunkPreparer& preparer, const std::string& source,
                      std::unique_lock<std::mutex>& lock) {
    block.state = Block::State::preparing;
    lock.unlock();
    preparer.prepare(block, source);
    lock.lock();
    block.state = Block::State::ready;
  }
};

struct ChannelInfo {
  std::string of_topic;                 // " of <topic>", for errors
  detail::ImuSeries* series = nullptr;  // null: not read
};

// One file: its summary counts, then the two tasks.
class McapFile {
 public:
  McapFile(const std::filesystem::path& path, detail::ImuCollector& collector, const ReadOptions& options)
      : source_(path.string()), file_(path), collector_(collector), options_(options) {}

  void read() {
    counts_ = summary_message_counts(file_, source_);
    // Without a count: an uncompressed sensor_msgs/Imu message record takes about 350 bytes; compressed files
    // get less, which only means the columns grow.
    collector_.expect_messages(static_cast<std::size_t>(file_.size() / 350));
    Pipeline pipeline(pool_size);
    Scanner scanner(file_, source_);
    ChunkPreparer decoding_preparer, scanning_preparer;
    // Two tasks, each waiting for the other: so two workers even on one core (threads = 2, not the core count).
    parallel_for(
        2,
        [&](std::size_t task, std::size_t) {
          if (task == 0) return pipeline.scan(scanner, scanning_preparer, source_);
          try {
            decode_all(pipeline, decoding_preparer);
          } catch (...) {
            pipeline.stop();  // the scanning task returns, and the error reaches the caller
            throw;
          }
        },
        2);
  }

 private:
  void decode_all(Pipeline& pipeline, ChunkPreparer& preparer) {
    const double size = static_cast<double>(std::max<std::uint64_t>(file_.size(), 1));
    for (;;) {
      Block* block = pipeline.next(preparer, source_);
      if (block->error) std::rethrow_exception(block->error);
      decode(*block);
      // Without a summary, the first chunk tells how many messages the file holds better than its size does.
      if (counts_.empty() && !projected_ && !block->chunk.empty()) {
        collector_.project(static_cast<double>(block->end) / size);
        projected_ = true;
      }
      if (options_.progress) options_.progress(static_cast<double>(block->end) / size, "reading MCAP");
      if (block->last) {
        pipeline.stop();
        return;
      }
      pipeline.recycle(block);
    }
  }

  std::string source_;
  detail::FileWindow file_;  // read by the scanning task only, once read() has started it
  detail::ImuCollector& collector_;
  const ReadOptions& options_;
  std::map<std::uint16_t, std::uint64_t> counts_;  // channel id -> messages, from the summary
  bool projected_ = false;                          // without counts: sized from the first chunk
  std::map<std::uint16_t, std::string> schemas_;   // id -> name (schema encoding ros2msg or ros2idl)
  std::map<std::uint16_t, ChannelInfo> channels_;
  std::vector<const ChannelInfo*> by_id_ = std::vector<const ChannelInfo*>(1 << 16);  // the same, by id, for
                                                                                      // the per-message lookup

  // The messages decoded ahead go straight to their columns; definitions, and any message the walk could not
  // decode (the bytes after a bad record length included), take the records' own path, which names the problem.
  void decode(const Block& block) {
    for (const Block::Entry& entry : block.entries) {
      const ChannelInfo* channel = entry.decoded ? by_id_[entry.channel] : nullptr;
      if (channel == nullptr)
        decode_records(block, entry.at, 1);
      else if (channel->series)
        channel->series->add(entry.imu.stamp_ns, entry.log_time, entry.imu.values);
    }
    decode_records(block, block.walked, block.view.size());
  }

  // At most `count` records of the block from byte `from` of its view.
  void decode_records(const Block& block, std::size_t from, std::size_t count) {
    const std::string inside = block.chunk + ", inside the chunk";
    const std::string record_at_chunk = block.chunk + ", record at chunk byte ";
    ByteCursor records(block.view, source_, block.chunk.empty() ? "records" : inside,
                       block.chunk.empty() ? block.base : 0);
    records.skip(from, "records");
    for (; count > 0 && !records.done(); --count) {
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
    if (opcode == message) return read_message(record);
    if (opcode == schema) {
      const auto id = record.number<std::uint16_t>("schema id");
      schemas_[id] = std::string(record.prefixed<std::uint32_t>("schema name"));
      return;
    }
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
        count == counts_.end() ? 0 : static_cast<std::size_t>(std::min(count->second, file_.size() / 16));
    ChannelInfo& info = channels_[id];
    info = {" of " + topic, collector_.topic(topic, listed, imu, detail::ImuChannels::all, messages)};
    by_id_[id] = &info;
  }

  void read_message(ByteCursor& record) {
    const auto id = record.number<std::uint16_t>("message channel id");
    const ChannelInfo* channel = by_id_[id];
    if (!channel) record.fail("message on channel " + std::to_string(id) + ", which is not defined");
    if (!channel->series) return;
    record.skip(4, "message sequence");
    const auto log_time = record.number<std::uint64_t>("message log time");
    record.skip(8, "message publish time");
    ByteCursor data(record.take(record.remaining(), "message data"), source_, "message ", channel->series->size() + 1,
                    channel->of_topic);
    const detail::ImuMessage imu = detail::decode_ros2_imu(data);
    channel->series->add(imu.stamp_ns, static_cast<std::int64_t>(log_time), imu.values);
  }
};

}  // namespace

namespace detail {

void read_mcap_file(const std::filesystem::path& path, ImuCollector& collector, const ReadOptions& options) {
  try {
    McapFile(path, collector, options).read();
  } catch (const InputError& error) {
    collector.fail_reading(error);
  }
}

}  // namespace detail

ImuLog read_mcap(const std::filesystem::path& path, const ReadOptions& options) {
  detail::ImuCollector collector(options, path.string(), "mcap", "--topic");
  detail::read_mcap_file(path, collector, options);
  return collector.finish();
}

}  // namespace imutk::io
