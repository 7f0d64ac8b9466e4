#include "ros1_bag_check.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imutk/core/error.hpp"
#include "text_source.hpp"

namespace imutk::io::detail {
namespace {

constexpr std::string_view version_line = "#ROSBAG V2.0\n";
// Record types: the op field of a record header.
constexpr std::uint8_t op_message_data = 0x02;
constexpr std::uint8_t op_bag_header = 0x03;
constexpr std::uint8_t op_index_data = 0x04;
constexpr std::uint8_t op_chunk = 0x05;
constexpr std::uint8_t op_chunk_info = 0x06;
constexpr std::uint8_t op_connection = 0x07;

// A record header holds a topic name and a few numbers, a connection record's data a message definition; lengths
// near these limits are corrupt ones, which rosbag would allocate.
constexpr std::uint64_t max_header_bytes = std::uint64_t{1} << 20;
constexpr std::uint64_t max_connection_bytes = std::uint64_t{16} << 20;
// rosbag decompresses a whole chunk into memory; its writers close a chunk after 768 KiB of messages, so a chunk
// is larger only by one message that is.
constexpr std::uint64_t max_chunk_bytes = std::uint64_t{1} << 30;
// How far the chunk codecs can expand: LZ4 at most 255 output bytes per input byte (a match length grows by 255 per
// length byte); bzip2 about 1.4 million (a block holds at most 900 000 bytes after its first run-length stage,
// each 5 of them a run of up to 255, so 45.9 MB, and takes at least some 25 bytes), rounded up.
constexpr std::uint64_t lz4_max_ratio = 255;
constexpr std::uint64_t bz2_max_ratio = 2'000'000;
constexpr std::size_t piece_bytes = std::size_t{1} << 20;
// roslz4 decompresses a whole block at a time into the output it is given; frames declare blocks of at most 4 MiB.
constexpr std::size_t lz4_window_bytes = std::size_t{4} << 20;

std::uint32_t le32(const char* bytes) {
  std::uint32_t value;
  std::memcpy(&value, bytes, sizeof value);  // the project builds for little-endian hosts
  return value;
}

// The name=value fields of a record header (or of a connection record's data), each after its 4-byte length.
class Fields {
 public:
  // Empty when `bytes` is a well-formed field list, else what is wrong with it. The fields view `bytes`.
  std::string parse(std::string_view bytes) {
    fields_.clear();
    for (std::size_t at = 0; at < bytes.size();) {
      const std::size_t left = bytes.size() - at;
      const std::string where = "the field at its byte " + std::to_string(at);
      if (left < 4) return where + " is cut short (" + std::to_string(left) + " bytes, its length needs 4)";
      const std::uint32_t length = le32(bytes.data() + at);
      if (length > left - 4)
        return where + " claims " + std::to_string(length) + " bytes, " + std::to_string(left - 4) + " remain";
      const std::string_view field = bytes.substr(at + 4, length);
      const std::size_t equals = field.find('=');
      if (equals == std::string_view::npos) return where + " has no '=' between name and value";
      fields_.emplace_back(field.substr(0, equals), field.substr(equals + 1));
      at += 4 + length;
    }
    return {};
  }
  // The last field of that name, the one rosbag's ros::Header map keeps (a second "op" must not turn the message
  // this check saw into the connection record rosbag would skip over).
  [[nodiscard]] std::optional<std::string_view> find(std::string_view name) const {
    for (auto field = fields_.rbegin(); field != fields_.rend(); ++field)
      if (field->first == name) return field->second;
    return std::nullopt;
  }

 private:
  std::vector<std::pair<std::string_view, std::string_view>> fields_;
};

// A record of the file: <header_len><header><data_len><data>.
struct Record {
  std::uint64_t offset = 0;
  std::uint8_t op = 0;
  std::uint64_t data_offset = 0;
  std::uint32_t data_length = 0;
  [[nodiscard]] std::uint64_t end() const { return data_offset + data_length; }
};

// Walks the records of one chunk's uncompressed bytes as they arrive, noting where its message records start.
class ChunkRecords {
 public:
  using Failure = std::function<void(std::uint64_t offset, const std::string& problem)>;  // must throw
  ChunkRecords(std::uint32_t size, Failure fail) : size_(size), fail_(std::move(fail)) {}

  void feed(std::string_view bytes) {
    if (bytes.size() > size_ - position_)
      fail(size_, "it decompresses to more than the " + std::to_string(size_) + " bytes its header declares");
    while (!bytes.empty()) {
      const auto count = static_cast<std::size_t>(std::min<std::uint64_t>(need_, bytes.size()));
      if (part_ != Part::data) pending_.append(bytes.data(), count);
      bytes.remove_prefix(count);
      position_ += count;
      need_ -= count;
      while (need_ == 0) complete_part();  // an empty header or data completes at once
    }
  }
  // Checks that the bytes fed were the declared size and ended with a whole record.
  void finish() const {
    if (position_ != size_)
      fail(position_, "it decompresses to " + std::to_string(position_) + " bytes, its header declares " +
                          std::to_string(size_));
    if (part_ != Part::header_length || !pending_.empty())
      fail(record_start_, "the record starting there is cut short by the end of the chunk");
  }
  [[nodiscard]] std::uint64_t size() const noexcept { return size_; }
  [[nodiscard]] bool message_starts_at(std::uint32_t offset) const {
    return std::binary_search(message_starts_.begin(), message_starts_.end(), offset);
  }

 private:
  enum class Part { header_length, header, data_length, data };

  void complete_part() {
    switch (part_) {
      case Part::header_length: {
        const std::uint32_t length = le32(pending_.data());
        pending_.clear();
        if (length > max_header_bytes || length > size_ - position_)
          fail(record_start_, "a record header of " + std::to_string(length) + " bytes, " +
                                  std::to_string(size_ - position_) + " remain in the chunk");
        part_ = Part::header;
        need_ = length;
        return;
      }
      case Part::header: {
        if (const std::string problem = fields_.parse(pending_); !problem.empty())
          fail(record_start_, "record header: " + problem);
        const auto op = fields_.find("op");
        if (!op || op->size() != 1) fail(record_start_, "a record header without its one-byte op field");
        if (static_cast<std::uint8_t>((*op)[0]) == op_message_data)
          message_starts_.push_back(static_cast<std::uint32_t>(record_start_));
        pending_.clear();
        part_ = Part::data_length;
        need_ = 4;
        return;
      }
      case Part::data_length: {
        const std::uint32_t length = le32(pending_.data());
        pending_.clear();
        if (length > size_ - position_)
          fail(record_start_, "record data of " + std::to_string(length) + " bytes, " +
                                  std::to_string(size_ - position_) + " remain in the chunk");
        part_ = Part::data;
        need_ = length;
        return;
      }
      case Part::data:
        part_ = Part::header_length;
        need_ = 4;
        record_start_ = position_;
        return;
    }
  }
  [[noreturn]] void fail(std::uint64_t offset, const std::string& problem) const {
    fail_(offset, problem);
    throw InputError(problem);  // not reached: fail_ throws with the file and chunk named
  }

  std::uint64_t size_;
  Failure fail_;
  Part part_ = Part::header_length;
  std::uint64_t need_ = 4;
  std::uint64_t position_ = 0;
  std::uint64_t record_start_ = 0;
  std::string pending_;
  Fields fields_;
  std::vector<std::uint32_t> message_starts_;  // ascending
};

class BagCheck {
 public:
  BagCheck(const std::filesystem::path& path, const std::string& source) : file_(path), source_(source) {}

  // The file's sections in their order: bag header, chunks with their index records, connections, chunk infos.
  void run() {
    const BagHeader header = check_bag_header();
    const auto index_records = check_chunks(header);
    const std::uint64_t position = check_connections(header.index_position, header.connections);
    check_chunk_infos(position, header.chunks, index_records);
  }

 private:
  struct BagHeader {
    Record record;
    std::uint64_t index_position = 0;  // where the connection records start
    std::uint32_t connections = 0, chunks = 0;
  };
  using IndexRecords = std::map<std::uint64_t, std::uint32_t>;  // chunk position -> index records after it

  BagHeader check_bag_header() {
    const std::uint64_t size = file_.size();
    if (file_.read(0, version_line.size(), buffer_) != version_line)
      fail(0, "does not start with \"#ROSBAG V2.0\": not a ROS bag of format 2.0 (`rosbag fix` converts older ones)");
    BagHeader bag{read_record(version_line.size())};
    const Record& header = bag.record;
    if (header.op != op_bag_header) fail(header.offset, "the first record is not the bag header (op 3)");
    if (const auto encryptor = fields_.find("encryptor");
        encryptor && !encryptor->empty() && *encryptor != "rosbag/NoEncryptor")
      fail(header.offset, "an encrypted bag (" + std::string(*encryptor) + "): decrypt it with `rosbag decrypt`");
    bag.index_position = number<std::uint64_t>(header, "index_pos");
    bag.connections = number<std::uint32_t>(header, "conn_count");
    bag.chunks = number<std::uint32_t>(header, "chunk_count");
    if (bag.index_position == 0)
      fail(header.offset, "the bag has no index (its recording did not finish): `rosbag reindex` writes one");
    if (bag.index_position < header.end() || bag.index_position > size)
      fail(header.offset, "its index_pos " + std::to_string(bag.index_position) + " lies outside the file's records (" +
                              std::to_string(header.end()) + " to " + std::to_string(size) + ")");
    return bag;
  }

  // Chunks, each followed by one index record per connection in it, up to the index.
  IndexRecords check_chunks(const BagHeader& bag) {
    IndexRecords index_records;
    std::optional<ChunkRecords> chunk;
    std::uint64_t chunk_position = 0;
    std::uint64_t position = bag.record.end();
    while (position < bag.index_position) {
      const Record record = read_record(position);
      if (record.op == op_chunk) {
        chunk_position = record.offset;
        chunk.reset();
        check_chunk(record, chunk);
        index_records[record.offset] = 0;
      } else if (record.op == op_index_data) {
        if (!chunk) fail(record.offset, "an index record that follows no chunk");
        check_index(record, *chunk, chunk_position);
        ++index_records[chunk_position];
      }  // other record types are not read by rosbag here, and the format lets a reader skip them
      position = record.end();
    }
    if (position != bag.index_position)
      fail(bag.record.offset, "its index_pos " + std::to_string(bag.index_position) +
                                  " is not where a record starts (one runs to byte " + std::to_string(position) + ")");
    return index_records;
  }

  // The connection records at the index; returns where they end.
  std::uint64_t check_connections(std::uint64_t position, std::uint32_t connections) {
    for (std::uint32_t i = 0; i < connections; ++i) {
      if (position == file_.size()) fail(position, ends_after(i, connections, "connection"));
      const Record record = read_record(position);
      if (record.op != op_connection) fail(record.offset, "connection record " + std::to_string(i + 1) + " expected");
      (void)number<std::uint32_t>(record, "conn");
      if (!fields_.find("topic")) fail(record.offset, "a connection record without a topic");
      check_connection_data(record);
      position = record.end();
    }
    return position;
  }

  // The chunk infos after the connections, each naming a chunk and the index records that follow it.
  void check_chunk_infos(std::uint64_t position, std::uint32_t chunks, const IndexRecords& index_records) {
    std::set<std::uint64_t> listed;  // chunks a chunk info has named
    for (std::uint32_t i = 0; i < chunks; ++i) {
      if (position == file_.size()) fail(position, ends_after(i, chunks, "chunk info"));
      const Record record = read_record(position);
      if (record.op != op_chunk_info) fail(record.offset, "chunk info record " + std::to_string(i + 1) + " expected");
      if (const auto version = number<std::uint32_t>(record, "ver"); version != 1)
        fail(record.offset, "chunk info version " + std::to_string(version) + " (rosbag reads version 1)");
      const auto target = number<std::uint64_t>(record, "chunk_pos");
      const auto count = number<std::uint32_t>(record, "count");
      const auto found = index_records.find(target);
      if (found == index_records.end())
        fail(record.offset, "its chunk_pos " + std::to_string(target) + " is not where a chunk starts");
      if (record.data_length != std::uint64_t{count} * 8)
        fail(record.offset, "its data of " + std::to_string(record.data_length) + " bytes is not " +
                                std::to_string(count) + " connection counts of 8 bytes");
      if (found->second != count)
        fail(record.offset, "it lists " + std::to_string(count) + " connections in the chunk at byte " +
                                std::to_string(target) + ", which " + std::to_string(found->second) +
                                " index records follow");
      // rosbag reads a chunk's index once per chunk info naming it: many naming one chunk would multiply it.
      if (!listed.insert(target).second)
        fail(record.offset, "a second chunk info for the chunk at byte " + std::to_string(target));
      position = record.end();
    }
  }

  // Reads the record at `offset` (its header into fields_) after checking its lengths against the file.
  Record read_record(std::uint64_t offset) {
    const std::uint64_t left = file_.size() - offset;
    if (left < 8)
      fail(offset, "a record is cut short by the end of the file (" + std::to_string(left) +
                       " bytes, its two lengths alone need 8)");
    const std::uint32_t header_length = le32(file_.read(offset, 4, buffer_).data());
    if (header_length > max_header_bytes || header_length > left - 8)
      fail(offset, "a record header of " + std::to_string(header_length) + " bytes, " + std::to_string(left - 8) +
                       " remain in the file");
    header_.assign(file_.read(offset + 4, header_length + 4, buffer_));
    Record record;
    record.offset = offset;
    record.data_offset = offset + 8 + header_length;
    record.data_length = le32(header_.data() + header_length);
    header_.resize(header_length);
    if (const std::string problem = fields_.parse(header_); !problem.empty()) fail(offset, "record header: " + problem);
    const auto op = fields_.find("op");
    if (!op || op->size() != 1) fail(offset, "a record header without its one-byte op field");
    record.op = static_cast<std::uint8_t>((*op)[0]);
    if (record.data_length > file_.size() - record.data_offset)
      fail(offset, "record data of " + std::to_string(record.data_length) + " bytes, " +
                       std::to_string(file_.size() - record.data_offset) + " remain in the file");
    return record;
  }

  template <typename T>
  T number(const Record& record, std::string_view name) const {
    const auto value = fields_.find(name);
    if (!value || value->size() != sizeof(T))
      fail(record.offset, "its header lacks the " + std::to_string(sizeof(T)) + "-byte field " + std::string(name));
    T result;
    std::memcpy(&result, value->data(), sizeof(T));
    return result;
  }

  void check_chunk(const Record& record, std::optional<ChunkRecords>& chunk) {
    const auto compression = fields_.find("compression");
    if (!compression) fail(record.offset, "a chunk header without its compression field");
    const std::string codec(*compression);
    const auto size = number<std::uint32_t>(record, "size");
    const std::uint64_t stored = record.data_length;
    const std::string declares = "the chunk declares " + std::to_string(size) + " bytes uncompressed";
    if (codec == "none" && size != stored)
      fail(record.offset, declares + " but stores " + std::to_string(stored) + " uncompressed");
    if (codec != "none" && codec != "lz4" && codec != "bz2")
      fail(record.offset, "a chunk compressed with " + codec + " (rosbag reads none, bz2 and lz4)");
    const std::uint64_t ratio = codec == "lz4" ? lz4_max_ratio : bz2_max_ratio;
    if (codec != "none" && size > stored * ratio)
      fail(record.offset, declares + " from " + std::to_string(stored) + " bytes of " + codec +
                              ", more than " + codec + " can expand");
    if (size > max_chunk_bytes)
      fail(record.offset, declares + ", more than the " + std::to_string(max_chunk_bytes >> 20) +
                              " MiB limit for one chunk (rosbag decompresses a chunk whole)");
    const std::uint64_t chunk_offset = record.offset;
    chunk.emplace(size, [this, chunk_offset](std::uint64_t at, const std::string& problem) {
      fail(chunk_offset, "chunk, its uncompressed byte " + std::to_string(at) + ": " + problem);
    });
    if (codec == "none") {
      for (std::uint64_t done = 0; done < stored;) {
        const auto piece = file_.read(record.data_offset + done, std::min<std::uint64_t>(piece_bytes, stored - done),
                                      buffer_);
        chunk->feed(piece);
        done += piece.size();
      }
    } else if (codec == "lz4") {
      check_lz4_frame(record);
      decompress_lz4(record, *chunk);
    } else {
      decompress_bz2(record, *chunk);
    }
    chunk->finish();
  }

  // The block sizes of an LZ4 frame as roslz4 reads it (frame header without content size or dictionary,
  // independent blocks without checksums, content checksum): roslz4 copies a block into a buffer of the frame's
  // maximum block size without comparing the two, so a larger one must never reach it.
  void check_lz4_frame(const Record& record) {
    const std::uint64_t start = record.data_offset;
    const std::uint64_t end = record.end();
    const auto fail_at = [&](std::uint64_t at, const std::string& problem) {
      fail(record.offset, "chunk, lz4 frame byte " + std::to_string(at - start) + ": " + problem);
    };
    if (end - start < 7) fail_at(start, "the frame header is cut short");
    const std::string_view header = file_.read(start, 7, buffer_);
    const auto flags = static_cast<std::uint8_t>(header[4]);
    const auto descriptor = static_cast<std::uint8_t>(header[5]);
    const int block_id = (descriptor >> 4) & 7;
    if (le32(header.data()) != 0x184D2204 || flags != 0x64 || (descriptor & 0x8F) != 0 || block_id < 4)
      fail_at(start, "not an lz4 frame as rosbag writes it (magic number, flags " + std::to_string(flags) +
                         ", block descriptor " + std::to_string(descriptor) + ")");
    const std::uint64_t max_block = std::uint64_t{1} << (8 + 2 * block_id);
    std::uint64_t at = start + 7;
    while (true) {
      if (end - at < 4) fail_at(at, "a block size is cut short by the end of the chunk");
      const std::uint32_t block = le32(file_.read(at, 4, buffer_).data()) & 0x7FFFFFFF;
      at += 4;
      if (block == 0) break;  // the end mark
      if (block > max_block || block > end - at)
        fail_at(at - 4, "a block of " + std::to_string(block) + " bytes, the frame allows " + std::to_string(max_block) +
                            " and " + std::to_string(end - at) + " remain");
      at += block;
    }
    if (end - at != 4)
      fail_at(at, std::to_string(end - at) + " bytes follow the end mark, where its 4-byte checksum ends the chunk");
  }

  void decompress_lz4(const Record& record, ChunkRecords& chunk) {
    roslz4_stream stream{};
    if (roslz4_decompressStart(&stream) != ROSLZ4_OK) throw std::bad_alloc();
    struct End {
      roslz4_stream& stream;
      ~End() { roslz4_decompressEnd(&stream); }
    } end{stream};
    // A block decompresses to at most the frame's block size and at most the chunk's: no larger window is needed.
    const std::string_view window = window_for(std::min<std::uint64_t>(lz4_window_bytes, chunk.size()));
    std::uint64_t done = 0;
    for (int status = ROSLZ4_OK; status != ROSLZ4_STREAM_END;) {
      if (stream.input_left == 0) {
        if (done == record.data_length) fail(record.offset, "chunk: its lz4 data ends before the lz4 stream does");
        const auto piece = file_.read(record.data_offset + done,
                                      std::min<std::uint64_t>(piece_bytes, record.data_length - done), buffer_);
        done += piece.size();
        stream.input_next = const_cast<char*>(piece.data());
        stream.input_left = static_cast<int>(piece.size());
      }
      stream.output_next = const_cast<char*>(window.data());
      stream.output_left = static_cast<int>(window.size());
      status = roslz4_decompress(&stream);
      const auto produced = window.size() - static_cast<std::size_t>(stream.output_left);
      if (status == ROSLZ4_OUTPUT_SMALL && produced == 0)  // a block larger than the rest of the declared size
        fail(record.offset, "chunk: it decompresses to more than the " + std::to_string(chunk.size()) +
                                " bytes its header declares");
      if (status < 0 && status != ROSLZ4_OUTPUT_SMALL)
        fail(record.offset, "chunk: its lz4 data is corrupt (roslz4 error " + std::to_string(status) + ")");
      chunk.feed(window.substr(0, produced));
    }
  }

  void decompress_bz2(const Record& record, ChunkRecords& chunk) {
    bz_stream stream{};
    if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) throw std::bad_alloc();
    struct End {
      bz_stream& stream;
      ~End() { BZ2_bzDecompressEnd(&stream); }
    } end{stream};
    const std::string_view window = window_for(std::min<std::uint64_t>(piece_bytes, chunk.size() + 1));
    std::uint64_t done = 0;
    for (int status = BZ_OK; status != BZ_STREAM_END;) {
      if (stream.avail_in == 0) {
        if (done == record.data_length) fail(record.offset, "chunk: its bz2 data ends before the bz2 stream does");
        const auto piece = file_.read(record.data_offset + done,
                                      std::min<std::uint64_t>(piece_bytes, record.data_length - done), buffer_);
        done += piece.size();
        stream.next_in = const_cast<char*>(piece.data());
        stream.avail_in = static_cast<unsigned>(piece.size());
      }
      stream.next_out = const_cast<char*>(window.data());
      stream.avail_out = static_cast<unsigned>(window.size());
      status = BZ2_bzDecompress(&stream);
      if (status != BZ_OK && status != BZ_STREAM_END)
        fail(record.offset, "chunk: its bz2 data is corrupt (libbz2 error " + std::to_string(status) + ")");
      chunk.feed(window.substr(0, window.size() - stream.avail_out));
    }
  }

  // An index record: (time, offset) entries of one connection's messages in the chunk before it.
  void check_index(const Record& record, const ChunkRecords& chunk, std::uint64_t chunk_position) {
    if (const auto version = number<std::uint32_t>(record, "ver"); version != 1)
      fail(record.offset, "index version " + std::to_string(version) + " (rosbag reads version 1 in format 2.0)");
    (void)number<std::uint32_t>(record, "conn");
    const auto count = number<std::uint32_t>(record, "count");
    constexpr std::uint64_t entry_bytes = 12;  // time (seconds, nanoseconds), offset in the uncompressed chunk
    if (record.data_length != count * entry_bytes)
      fail(record.offset, "its data of " + std::to_string(record.data_length) + " bytes is not " +
                              std::to_string(count) + " index entries of 12 bytes");
    constexpr std::uint64_t entries_per_piece = piece_bytes / entry_bytes;
    for (std::uint64_t first = 0; first < count; first += entries_per_piece) {
      const std::uint64_t entries = std::min<std::uint64_t>(entries_per_piece, count - first);
      const auto piece = file_.read(record.data_offset + first * entry_bytes, entries * entry_bytes, buffer_);
      for (std::uint64_t i = 0; i < entries; ++i) {
        const std::uint32_t offset = le32(piece.data() + i * entry_bytes + 8);
        if (!chunk.message_starts_at(offset))
          fail(record.offset, "index entry " + std::to_string(first + i + 1) + " (file byte " +
                                  std::to_string(record.data_offset + (first + i) * entry_bytes) + ") points at byte " +
                                  std::to_string(offset) +
                   " of the chunk at byte " + std::to_string(chunk_position) + ", where no message record starts");
      }
    }
  }

  // A connection record's data is itself a field list (topic, type, md5sum, message_definition, ...).
  void check_connection_data(const Record& record) {
    if (record.data_length > max_connection_bytes)
      fail(record.offset, "connection data of " + std::to_string(record.data_length) + " bytes, more than the " +
                              std::to_string(max_connection_bytes >> 20) + " MiB a message definition takes");
    const std::string data(file_.read(record.data_offset, record.data_length, buffer_));
    Fields fields;
    if (const std::string problem = fields.parse(data); !problem.empty())
      fail(record.offset, "connection data: " + problem);
  }

  // Output space for decompression, grown when needed and never cleared (a fresh one per chunk would cost more
  // than decompressing a small chunk).
  std::string_view window_for(std::uint64_t bytes) {
    if (bytes > window_size_) {
      window_ = std::make_unique_for_overwrite<char[]>(bytes);
      window_size_ = bytes;
    }
    return {window_.get(), static_cast<std::size_t>(bytes)};
  }

  static std::string ends_after(std::uint32_t read, std::uint32_t declared, const char* what) {
    return "the file ends after " + std::to_string(read) + " of the " + std::to_string(declared) + " " + what +
           " records the bag header declares";
  }

  [[noreturn]] void fail(std::uint64_t offset, const std::string& problem) const {
    throw InputError(source_, 0, 0, "ROS 1 bag, record at byte " + std::to_string(offset) + ": " + problem);
  }

  TextSource file_;
  const std::string& source_;
  std::vector<char> buffer_;
  std::unique_ptr<char[]> window_;
  std::uint64_t window_size_ = 0;
  std::string header_;
  Fields fields_;  // of the record read last; views header_
};

}  // namespace

void check_ros1_bag(const std::filesystem::path& path, const std::string& source) { BagCheck(path, source).run(); }

}  // namespace imutk::io::detail
