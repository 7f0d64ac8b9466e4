// Delimited text logs, read by one driver whatever the text comes from (a file, memory, a pipe, a decompressor;
// of known or unknown length): blocks of a few MiB are read in order, one task reading the next block while the
// others parse the current one's line-aligned chunks, each into its own small arrays (text_rows.hpp) that are
// then appended to the columns in text order. So every sample's memory is written once, by the append (no zeroed
// buffer, no second pass to count lines, no copy when chunks are joined), and the time column is kept compact
// (time_column.hpp). The header and the column names come first, from the first lines.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include "column_choice.hpp"
#include "column_memory.hpp"
#include "column_names.hpp"
#include "finish.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/io/reader.hpp"
#include "parse_number.hpp"
#include "text_rows.hpp"
#include "text_source.hpp"
#include "text_stream.hpp"
#include "text_tokens.hpp"

namespace imutk::io {
namespace {

using detail::content_end;
using detail::count_empty_lines;
using detail::count_newlines;
using detail::detect_delimiter;
using detail::is_blank;
using detail::is_data_line;
using detail::is_number;
using detail::Line;
using detail::line_end;
using detail::no_column;
using detail::parse_double;
using detail::split_fields;
using detail::unquoted;

// Chunks of about this many bytes are parsed by one task each: the text and its rows stay in the CPU cache.
constexpr std::size_t chunk_bytes = std::size_t{256} << 10;
// The text is read in blocks of this many bytes, two at a time (one parsed, one being read).
constexpr std::size_t block_bytes = std::size_t{4} << 20;
constexpr std::size_t preamble_bytes = std::size_t{64} << 10;
// The preamble (header and first row) may span at most this much; its lines are read whole.
constexpr std::size_t max_preamble_bytes = std::size_t{64} << 20;
// More columns than any logger writes; the limit keeps a runaway header from costing minutes.
constexpr std::size_t max_columns = 100000;

// A block of text: bytes that pread or the stream write, so they are neither zeroed first (std::vector<char>'s
// resize did, 8 MiB) nor faulted in page by page (column_memory.hpp); grown keeping the first `kept` bytes.
class Block {
 public:
  [[nodiscard]] char* data() noexcept { return bytes_.get(); }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  void grow(std::size_t size, std::size_t kept) {
    if (size <= size_) return;
    std::unique_ptr<char[]> grown(new char[size]);  // NOLINT(cppcoreguidelines-avoid-c-arrays): uninitialised
    detail::populate(grown.get(), grown.get() + size);
    if (kept > 0) std::memcpy(grown.get(), bytes_.get(), kept);
    bytes_ = std::move(grown);
    size_ = size;
  }
  void release() {
    bytes_.reset();
    size_ = 0;
  }

 private:
  std::unique_ptr<char[]> bytes_;
  std::size_t size_ = 0;
};

// One chunk of a block, parsed and waiting to join the columns.
struct Parsed {
  detail::ChunkRows rows;
  detail::EncodedTimes times;
  detail::Failure failure;
  bool ok = false;
};

class TextParser {
 public:
  TextParser(detail::TextStream& stream, std::string source, const ReadOptions& options)
      : stream_(stream), source_(std::move(source)), options_(options) {}

  ImuLog parse() {
    detail::validate_options(options_);
    decoded_.source = source_;
    read_preamble();
    choose_columns();
    read_rows();
    // The text's buffers go before the time column may be expanded (keep_time) and the columns are analysed.
    for (auto& block : blocks_) block.release();
    std::vector<Parsed>().swap(parsed_);
    return detail::finish_log(std::move(decoded_), options_, [this](std::size_t row) { return line_of_row(row); });
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& problem) const {
    throw InputError(source_, line, column, problem);
  }

  // Collects the first two data lines of `prefix` (and a '#<time name>' header comment before them); lines cut by
  // the end of a partial prefix are left out. True when both were found.
  static bool scan_preamble(std::string_view prefix, bool whole, Line& hash_header,
                            std::vector<Line>& lines, std::vector<const char*>& line_starts) {
    hash_header = Line{};
    lines.clear();
    line_starts.clear();
    const char* p = prefix.data();
    const char* stop = p + prefix.size();
    if (prefix.size() >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
    std::size_t number = 0;
    while (p < stop && lines.size() < 2) {
      const char* end = line_end(p, stop);
      if (end == stop && !whole) break;
      const char* content = content_end(p, end);
      ++number;
      const std::string_view line(p, static_cast<std::size_t>(content - p));
      if (is_data_line(p, content)) {
        lines.push_back({line, number});
        line_starts.push_back(p);
      } else if (lines.empty() && line.size() > 1 && line.front() == '#' && !is_blank(line[1])) {
        const auto first = split_fields(line.substr(1), detect_delimiter(line));
        if (!first.empty() && detail::is_time_name(detail::split_column_name(first.front()).name))
          hash_header = Line{line.substr(1), number};
      }
      p = end < stop ? end + 1 : stop;
    }
    return lines.size() == 2;
  }

  // Header (a first line that is not all numbers, or a '#' comment naming a time column such as EuRoC's
  // "#timestamp [ns],..."), delimiter, column names and units; sets data_begin_ to the first data line.
  void read_preamble() {
    // The first two data lines (the header candidate and a data row), from a prefix grown until it holds them.
    std::string_view prefix;
    Line hash_header;  // number 0: none
    std::vector<Line> lines;
    std::vector<const char*> line_starts;
    for (std::size_t length = preamble_bytes;; length *= 2) {
      if (length > max_preamble_bytes)
        fail(0, 0, "the first " + std::to_string(max_preamble_bytes >> 20) + " MB hold no header and data row (a " +
                       "line longer than that limit); not a delimited text log?");
      prefix = fill(blocks_[0], filled_, length);
      const bool whole = ended_;
      if (const auto nul = prefix.find('\0'); nul != std::string_view::npos)
        fail(0, 0, "byte " + std::to_string(nul + 1) + " is NUL: a binary file, not a delimited text log");
      if (scan_preamble(prefix, whole, hash_header, lines, line_starts) || whole) break;
    }
    const char* base = prefix.data();
    if (lines.empty()) {
      if (hash_header.number > 0) fail(hash_header.number, 0, "header only: no data rows");
      fail(0, 0, prefix.empty() ? "empty file" : "no data rows (only comments or blank lines)");
    }
    const Line& reference = lines.size() > 1 ? lines[1] : lines[0];
    layout_.delimiter = detect_delimiter(reference.text);
    const auto first = split_fields(lines[0].text, layout_.delimiter);
    const bool header_line =
        !std::all_of(first.begin(), first.end(), [](std::string_view field) { return is_number(unquoted(field)); });

    if (first.size() > max_columns)
      fail(lines[0].number, 0, std::to_string(first.size()) + " columns, more than the " + std::to_string(max_columns) +
                                   " the reader accepts; keep the columns you need (e.g. cut -d, -f1-10)");
    std::vector<std::string_view> header;
    if (header_line) {
      if (lines.size() == 1) fail(lines[0].number, 0, "header only: no data rows");
      header = first;
      header_line_ = lines[0].number;
      data_begin_ = static_cast<std::size_t>(line_starts[1] - base);
      data_first_line_ = lines[1].number;
      first_row_ = lines[1].text;
    } else {
      data_begin_ = static_cast<std::size_t>(line_starts[0] - base);
      data_first_line_ = lines[0].number;
      first_row_ = lines[0].text;
      if (hash_header.number > 0) {
        auto fields = split_fields(hash_header.text, layout_.delimiter);
        if (fields.size() == first.size()) {
          header = std::move(fields);
          header_line_ = hash_header.number;
        }
      }
    }
    layout_.width_source = header.empty() ? "the first row" : "the header";
    auto named = detail::name_columns(header, first.size(), source_, header_line_);
    table_.names = std::move(named.names);
    table_.units = std::move(named.units);
    layout_.columns = table_.names.size();
  }

  // Time column and unit, the channels and their scales, units and parse targets.
  void choose_columns() {
    table_.source = source_;
    table_.names_stated = header_line_ > 0;
    table_.header_line = header_line_;
    const auto fields = split_fields(first_row_, layout_.delimiter);
    table_.looks_like_log =
        std::any_of(fields.begin(), fields.end(), [](std::string_view field) { return is_number(unquoted(field)); });
    const auto is_text_column = [&](std::size_t i) {
      return header_line_ > 0 && i < fields.size() && !fields[i].empty() && !is_number(unquoted(fields[i]));
    };
    detail::ColumnChoice choice = detail::choose_columns(table_, options_, is_text_column);
    time_ = choice.time;
    selected_ = std::move(choice.channels);
    decoded_.skipped_columns = std::move(choice.skipped);
    name_channels();
    if (time_ == no_column) return;
    layout_.time_field = time_;
    layout_.time.seconds_per_unit =
        detail::seconds_per(detail::time_column_unit(table_, time_, table_.names[time_], options_));
    if (time_ < fields.size()) set_time_origin(unquoted(fields[time_]));
    decoded_.time_origin_s =
        (static_cast<double>(layout_.time.whole) + layout_.time.rest) * layout_.time.seconds_per_unit;
    decoded_.time_s.set_scale(layout_.time);
  }

  // The channels read, their units and scales, and which field goes into which.
  void name_channels() {
    layout_.channel.assign(layout_.columns, no_column);
    layout_.scale.assign(layout_.columns, 1.0);
    layout_.names = &table_.names;
    layout_.channels = selected_.size();
    for (std::size_t k = 0; k < selected_.size(); ++k) {
      const std::size_t field = selected_[k];
      Channel channel;
      channel.name = table_.names[field];
      channel.units = !options_.units.empty() ? options_.units : table_.units[field];
      layout_.channel[field] = k;
      layout_.scale[field] = detail::scale_for(options_, channel.name);
      decoded_.channels.push_back(std::move(channel));
    }
  }

  // Times are stored relative to the first row's, subtracted as integers where they are integers.
  void set_time_origin(std::string_view field) {
    double value = 0;
    if (parse_double(field.data(), field.data() + field.size(), value) == nullptr) return;
    std::int64_t integer = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), integer);
    if (error == std::errc() && end == field.data() + field.size())
      layout_.time.whole = integer;
    else if (parse_double(field.data(), field.data() + field.size(), value) != nullptr)
      layout_.time.rest = value;
  }

  // Refuses up front a log whose columns would not fit in this machine's memory (instead of failing part-way).
  void check_memory(std::size_t rows) const {
    const double columns = static_cast<double>(selected_.size() + (time_ != no_column ? 1 : 0));
    const double needed = static_cast<double>(rows) * columns * sizeof(double);
    const double available =
        static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
    if (available > 0 && needed > available)
      fail(0, 0,
           "up to " + std::to_string(rows) + " rows of " + std::to_string(static_cast<long>(columns)) +
               " columns need " + std::to_string(static_cast<long>(needed / 1e9)) + " GB, more than this " +
               "machine's " + std::to_string(static_cast<long>(available / 1e9)) +
               " GB of memory; select fewer columns with --columns or split the file");
  }

  // The data rows, block by block: each block's line-aligned chunks are parsed on all cores while one task reads
  // the next block (starting with the partial line this block ends in); parsed chunks join the columns in text
  // order (commit_in_order). Errors are reported in text order: a bad row before a failure to read on. Kept whole:
  // the two buffers and the cut are the loop's state, shared by the reading and the parsing tasks.
  void read_rows() {
    Block* block = &blocks_[0];
    Block* next = &blocks_[1];
    std::size_t filled = filled_, begin = data_begin_;
    line_ = data_first_line_;
    (void)fill(*block, filled, std::max(block_bytes, filled));
    const std::size_t expected = expected_rows(std::string_view(block->data(), filled).substr(begin));
    check_memory(expected);
    for (auto& channel : decoded_.channels) detail::reserve_column(channel.samples, expected);
    decoded_.time_s.expect_rows(expected);
    std::uint64_t streamed = 0;
    for (;;) {
      const std::string_view text(block->data(), filled);
      std::size_t cut = filled;
      if (!ended_) {
        const std::size_t newline = text.rfind('\n');
        if (newline == std::string_view::npos || newline < begin) {  // a line longer than the block
          if (filled - begin > max_preamble_bytes)
            fail(line_, 0, "a line longer than " + std::to_string(max_preamble_bytes >> 20) + " MB; not a text log?");
          (void)fill(*block, filled, 2 * filled);
          continue;
        }
        cut = newline + 1;
      }
      split_block(text.substr(0, cut), begin);
      std::size_t next_filled = filled - cut;
      std::exception_ptr read_failure;
      if (parsed_.size() < chunks_.size()) parsed_.resize(chunks_.size());
      ready_.assign(chunks_.size(), false);
      committed_ = 0;
      const std::size_t readers = ended_ ? 0 : 1;  // task 0 reads the next block, when there is one
      parallel_for(chunks_.size() + readers, [&](std::size_t i, std::size_t) {
        if (i < readers) {
          try {
            const std::size_t size = std::max(block_bytes, next_filled);
            next->grow(size, 0);
            std::memcpy(next->data(), block->data() + cut, next_filled);
            (void)fill(*next, next_filled, size);
          } catch (...) {
            read_failure = std::current_exception();
          }
          return;
        }
        const std::size_t chunk = i - readers;
        Parsed& parsed = parsed_[chunk];
        const auto [first, last] = chunks_[chunk];
        parsed.ok = !failed_ && parsed.rows.parse(layout_, text.substr(first, last - first), parsed.failure);
        parsed.times = {};
        if (parsed.ok && time_ != no_column)
          parsed.times = detail::encode_times(parsed.rows.seconds(), parsed.rows.raw_times(), parsed.rows.time_fields(),
                                              layout_.time);
        commit_in_order(chunk);
      });
      if (failed_) fail(failure_.line, failure_.column, failure_.problem);
      if (read_failure) std::rethrow_exception(read_failure);
      streamed += cut;
      if (const std::uint64_t stated = stream_.stated_size(); stated > 0)
        report_progress(options_.progress, std::min(1.0, static_cast<double>(streamed) / static_cast<double>(stated)),
                        "reading");
      if (readers == 0) break;
      std::swap(block, next);
      filled = next_filled;
      begin = 0;
    }
    if (rows_ == 0) fail(header_line_, 0, "no data rows");
  }

  // Marks `chunk` parsed, and appends every parsed chunk that is next in text order, unless another task is doing
  // so (it then takes this one too): no task waits for another, and the rows join the columns in order.
  void commit_in_order(std::size_t chunk) {
    std::unique_lock lock(commit_mutex_);
    ready_[chunk] = true;
    if (committing_) return;
    committing_ = true;
    while (committed_ < ready_.size() && ready_[committed_] && !failed_) {
      lock.unlock();
      commit(parsed_[committed_]);
      lock.lock();
      ++committed_;
    }
    committing_ = false;
  }

  // One chunk's rows appended to the columns, after those of the chunks before it; the line its rows start at
  // (and where they resume after comment or blank lines) is kept to name a bad row's line later. A bad row stops
  // the reading: the first in text order is the one reported.
  void commit(Parsed& parsed) {
    if (!parsed.ok) {
      failure_ = std::move(parsed.failure);
      failure_.line += line_;
      failed_ = true;
      return;
    }
    const detail::ChunkRows& rows = parsed.rows;
    for (std::size_t k = 0; k < decoded_.channels.size(); ++k)
      detail::append_to_column(decoded_.channels[k].samples, rows.channel(k));
    if (time_ != no_column) decoded_.time_s.append(parsed.times, rows.seconds());
    row_lines_.emplace_back(rows_, line_);
    for (const auto& [row, line] : rows.resumes()) row_lines_.emplace_back(rows_ + row, line_ + line);
    rows_ += rows.rows();
    line_ += rows.lines();
  }

  // Up to `length` bytes of the stream in `buffer` (holding `filled` already); fewer only at its end.
  std::string_view fill(Block& buffer, std::size_t& filled, std::size_t length) {
    buffer.grow(length, filled);
    while (filled < length && !ended_) {
      const std::size_t got = stream_.read(buffer.data() + filled, length - filled);
      ended_ = got == 0;
      filled += got;
    }
    return {buffer.data(), filled};
  }

  // Rows to reserve for the whole text, from the first block's lines and the stated length of the text (a little
  // over, so that an accurate statement means no regrowth; room reserved and never written costs no memory);
  // without one, the columns grow as needed. Notes the first block's bytes per line in layout_.row_bytes.
  std::size_t expected_rows(std::string_view first) {
    const std::size_t lines = count_newlines(first.data(), first.size()) -
                              count_empty_lines(first.data(), first.size()) +
                              (first.empty() || first.back() == '\n' ? 0 : 1);  // blank lines hold no row
    layout_.row_bytes = first.size() / std::max<std::size_t>(lines, 1);
    const std::uint64_t stated = stream_.stated_size();
    if (ended_ || stated <= first.size()) return lines;
    const double bytes_per_line =
        static_cast<double>(first.size()) / static_cast<double>(std::max<std::size_t>(lines, 1));
    return static_cast<std::size_t>(static_cast<double>(stated) / bytes_per_line * 1.02) + 1024;
  }

  // chunks_ for the block `text` from byte `begin`: line-aligned pieces of about chunk_bytes.
  void split_block(std::string_view text, std::size_t begin) {
    chunks_.clear();
    while (begin < text.size()) {
      std::size_t end = std::min(begin + chunk_bytes, text.size());
      if (end < text.size()) {
        const std::size_t newline = text.rfind('\n', end - 1);
        end = (newline != std::string_view::npos && newline >= begin ? newline : text.find('\n', end)) + 1;
      }
      chunks_.emplace_back(begin, end);
      begin = end;
    }
  }

  // The line of data row `row`, from the anchors commit() kept.
  std::size_t line_of_row(std::size_t row) const {
    const auto after = std::upper_bound(row_lines_.begin(), row_lines_.end(), row,
                                        [](std::size_t r, const auto& anchor) { return r < anchor.first; });
    if (after == row_lines_.begin()) return 0;
    const auto& [first_row, first_line] = *std::prev(after);
    return first_line + (row - first_row);
  }

  detail::TextStream& stream_;
  std::string source_;
  const ReadOptions& options_;

  detail::RowLayout layout_;
  detail::ColumnTable table_;  // names and units from the header (or c1, c2, ...)
  std::size_t header_line_ = 0;
  std::size_t data_begin_ = 0, data_first_line_ = 0;
  std::string_view first_row_;
  std::size_t time_ = no_column;
  std::vector<std::size_t> selected_;
  detail::DecodedLog decoded_;

  std::array<Block, 2> blocks_;              // the block being parsed, the next one being read
  std::size_t filled_ = 0;                   // bytes of blocks_[0] read for the preamble
  bool ended_ = false;
  std::vector<std::pair<std::size_t, std::size_t>> chunks_;  // [begin, end) of the current block's chunks
  std::size_t rows_ = 0, line_ = 0;                          // rows appended; the line after them
  std::vector<Parsed> parsed_;                               // per chunk of the current block
  std::mutex commit_mutex_;                                  // guards ready_, committed_ and committing_
  std::vector<bool> ready_;
  std::size_t committed_ = 0;  // chunks of the current block appended
  bool committing_ = false;
  std::atomic<bool> failed_{false};
  detail::Failure failure_;                                     // the first bad row, when failed_
  std::vector<std::pair<std::size_t, std::size_t>> row_lines_;  // (row, line) where runs of rows begin
};

// The bytes of a TextSource (a file, or text in memory) read in order.
class SourceStream final : public detail::TextStream {
 public:
  explicit SourceStream(const detail::TextSource& source) : source_(source) {}
  std::size_t read(char* out, std::size_t room) override {
    const std::size_t got = source_.read_into(offset_, out, room);
    offset_ += got;
    return got;
  }
  [[nodiscard]] std::uint64_t stated_size() const override { return source_.size(); }

 private:
  const detail::TextSource& source_;
  std::size_t offset_ = 0;
};

}  // namespace

ImuLog parse_text(std::string_view text, const std::string& source, const ReadOptions& options) {
  const detail::TextSource memory(text);
  SourceStream stream(memory);
  return TextParser(stream, source, options).parse();
}

namespace detail {

ImuLog parse_text_stream(TextStream& stream, const std::string& source, const ReadOptions& options) {
  return TextParser(stream, source, options).parse();
}

ImuLog read_text_stream(InputStream& input, const ReadOptions& options) {
  class Plain final : public TextStream {
   public:
    explicit Plain(InputStream& input) : input_(input) {}
    std::size_t read(char* out, std::size_t room) override { return input_.read(out, room); }
    [[nodiscard]] std::uint64_t stated_size() const override { return input_.regular_size(); }

   private:
    InputStream& input_;
  } stream(input);
  return parse_text_stream(stream, input.name(), options);
}

}  // namespace detail

ImuLog read_text(const std::filesystem::path& path, const ReadOptions& options) {
  if (detail::is_stream_input(path)) {  // stdin, a FIFO, a /proc file: read once in order, never by its size
    detail::InputStream input(path);
    return detail::read_text_stream(input, options);
  }
  const detail::TextSource file(path);
  SourceStream stream(file);
  return TextParser(stream, path.string(), options).parse();
}

}  // namespace imutk::io
