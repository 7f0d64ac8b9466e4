// Delimited text logs, in two passes over line-aligned chunks of about 1 MB: pass 1 (sequential, a vectorised
// newline count) sizes every column once; pass 2 parses the chunks on all cores, each read with pread into a
// small per-thread buffer and parsed while it is in the CPU cache, straight into its rows of the final columns.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "column_choice.hpp"
#include "column_memory.hpp"
#include "column_names.hpp"
#include "finish.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/io/reader.hpp"
#include "parse_number.hpp"
#include "text_source.hpp"
#include "text_stream.hpp"
#include "text_tokens.hpp"

namespace imutk::io {
namespace {

using detail::join_names;
using detail::content_end;
using detail::count_empty_lines;
using detail::count_newlines;
using detail::default_name;
using detail::detect_delimiter;
using detail::is_blank;
using detail::is_data_line;
using detail::is_number;
using detail::Line;
using detail::line_end;
using detail::parse_double;
using detail::quoted;
using detail::quoted_end;
using detail::split_fields;
using detail::unquoted;
using detail::whitespace;

constexpr std::size_t chunk_bytes = std::size_t{1} << 20;
// Streamed text is read in blocks of this many bytes, two at a time (one parsed, one being read).
constexpr std::size_t stream_block_bytes = std::size_t{8} << 20;
constexpr std::size_t preamble_bytes = std::size_t{64} << 10;
// The preamble (header and first row) may span at most this much; its lines are read whole.
constexpr std::size_t max_preamble_bytes = std::size_t{64} << 20;
// More columns than any logger writes; the limit keeps a runaway header from costing minutes.
constexpr std::size_t max_columns = 100000;
using detail::no_column;

// The decoded time of one row, relative to the first row's time, in the file's unit. Integer timestamps
// (nanoseconds since an epoch) are subtracted as integers so that no precision is lost.
struct TimeOrigin {
  std::int64_t whole = 0;
  double rest = 0.0;
};

// A time field that reads as [-]digits not followed by '.', 'e' or 'E' is an integer.
inline const char* parse_integer_time(const char* p, const char* end, const TimeOrigin& origin, double& relative) {
  std::int64_t integer = 0;
  const auto [stop, error] = std::from_chars(p, end, integer);
  if (error == std::errc() && (stop == end || (*stop != '.' && *stop != 'e' && *stop != 'E'))) {
    std::int64_t difference = 0;
    if (!__builtin_sub_overflow(integer, origin.whole, &difference)) {
      relative = static_cast<double>(difference) - origin.rest;
      return stop;
    }
  }
  return nullptr;
}

// The number is read once as a double; only when its text has no point and no exponent (where it could be an
// integer) is it read again as one. The same results as trying the integer first, without reading decimal seconds
// twice (they were 3 % of a 12 h log's instructions).
inline const char* parse_time(const char* p, const char* end, const TimeOrigin& origin, double& relative) {
  double value = 0;
  const char* number_end = parse_double(p, end, value);
  const auto decimal = [](char c) { return c == '.' || c == 'e' || c == 'E'; };
  if (number_end == nullptr || std::find_if(p, number_end, decimal) == number_end)
    if (const char* stop = parse_integer_time(p, end, origin, relative)) return stop;
  if (number_end != nullptr) relative = (value - static_cast<double>(origin.whole)) - origin.rest;
  return number_end;
}

struct Chunk {
  std::size_t begin = 0, end = 0;  // byte offsets, line-aligned
  std::size_t lines = 0, rows = 0;  // from pass 1
  std::size_t first_line = 0, first_row = 0;
  // Streamed text: (row, line) where data resumes after a comment or blank line, since the text cannot be
  // rescanned later to find a row's line.
  std::vector<std::pair<std::size_t, std::size_t>> resumes;
};

struct Failure {
  std::size_t line = 0, column = 0;
  std::string problem;
};

// Everything pass 2 needs to place a field.
struct RowLayout {
  char delimiter = ',';
  std::size_t columns = 0;
  std::vector<double*> target;        // per field: its column's array, or nullptr when not read
  std::vector<double> scale;          // per field
  std::size_t time_field = no_column;
  double* time_target = nullptr;
  double seconds_per_unit = 1.0;
  TimeOrigin origin;
  const std::vector<std::string>* names = nullptr;
  std::string width_source;  // "the header" or "the first row", for ragged-row messages
};

class RowParser {
 public:
  explicit RowParser(const RowLayout& layout) : layout_(layout) {}

  // Parses the data row at p (a line whose first non-blank character is not '#') into row index `row` and
  // returns the start of the next line; on a problem fills `failure` and returns nullptr. The line's end is
  // found while parsing, so the text is read once.
  const char* parse(const char* p, const char* stop, std::size_t row, std::size_t line, Failure& failure) const {
    if (const char* next = parse_plain(p, stop, row)) return next;
    const char delimiter = layout_.delimiter;
    const bool tab = delimiter == '\t';
    const auto skip_blanks = [&](const char* q) {
      while (q < stop && (*q == ' ' || (*q == '\t' && !tab))) ++q;
      return q;
    };
    const auto at_end = [&](const char* q) {
      return q == stop || *q == '\n' || (*q == '\r' && (q + 1 == stop || q[1] == '\n'));
    };
    const auto separates = [&](const char* q) {
      return q == stop || *q == delimiter || *q == ' ' || *q == '\n' || *q == '\r' || (*q == '\t' && !tab);
    };
    std::size_t field = 0;
    for (;;) {
      p = skip_blanks(p);
      if (field == layout_.columns) return ragged(line, failure);
      const char* start = p;
      double* target = layout_.target[field];
      // A quoted number ("1.5", RFC 4180) is read inside its quotes; a quoted text field is skipped whole.
      const bool quoted = p < stop && *p == '"';
      const auto closed = [&](const char* end) { return end != nullptr && (!quoted || (end < stop && *end == '"')); };
      if (field == layout_.time_field) {
        double relative = 0;
        p = parse_time(p + quoted, stop, layout_.origin, relative);
        if (!closed(p) || !separates(p += quoted) || !std::isfinite(relative))
          return bad_number(start, stop, line, field, failure);
        layout_.time_target[row] = relative * layout_.seconds_per_unit;
        if (target != nullptr) target[row] = relative * layout_.seconds_per_unit * layout_.scale[field];
      } else if (target != nullptr) {
        double value = 0;
        p = parse_double(p + quoted, stop, value);
        if (!closed(p) || !separates(p += quoted) || !std::isfinite(value))
          return bad_number(start, stop, line, field, failure);
        target[row] = value * layout_.scale[field];
      } else {
        if (quoted && (p = quoted_end(p, stop)) == nullptr) return unterminated(line, field, failure);
        while (!separates(p)) ++p;
      }
      p = skip_blanks(p);
      ++field;
      if (at_end(p)) break;
      if (delimiter != whitespace) {
        if (*p != delimiter) return bad_number(start, stop, line, field - 1, failure);
        ++p;
      }
    }
    if (field != layout_.columns) return ragged_count(field, line, failure);
    if (p < stop && *p == '\r') ++p;
    return p < stop ? p + 1 : stop;
  }

 private:
  // The row as loggers write it, every field a number read into a column, fields separated by the delimiter alone:
  // one tight loop, the fields written as parse() writes them. nullptr at anything else (blanks, quotes, skipped
  // columns, a bad field), and parse() reads the row again from its start, with its messages.
  const char* parse_plain(const char* p, const char* stop, std::size_t row) const {
    const char delimiter = layout_.delimiter;
    if (delimiter == whitespace) return nullptr;
    double* const* targets = layout_.target.data();
    const double* scales = layout_.scale.data();
    const std::size_t last = layout_.columns - 1;
    for (std::size_t field = 0;; ++field) {
      double* target = targets[field];
      const char* end = nullptr;
      if (field == layout_.time_field) {
        double relative = 0;
        end = parse_time(p, stop, layout_.origin, relative);
        if (end == nullptr || !std::isfinite(relative)) return nullptr;
        layout_.time_target[row] = relative * layout_.seconds_per_unit;
        if (target != nullptr) target[row] = relative * layout_.seconds_per_unit * scales[field];
      } else {
        double value = 0;
        if (target == nullptr || (end = parse_double(p, stop, value)) == nullptr || !std::isfinite(value))
          return nullptr;
        target[row] = value * scales[field];
      }
      if (field < last) {
        if (end == stop || *end != delimiter) return nullptr;
        p = end + 1;
        continue;
      }
      if (end == stop) return stop;
      if (*end == '\n') return end + 1;
      if (*end == '\r' && (end + 1 == stop || end[1] == '\n')) return end + 1 == stop ? stop : end + 2;
      return nullptr;
    }
  }

  const char* bad_number(const char* start, const char* text_end, std::size_t line, std::size_t field,
                         Failure& failure) const {
    const char* end = content_end(start, line_end(start, text_end));
    const char* stop = start;
    while (stop < end && *stop != layout_.delimiter && !(layout_.delimiter == whitespace && is_blank(*stop))) ++stop;
    std::string_view text(start, static_cast<std::size_t>(stop - start));
    while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
    const bool number = is_number(unquoted(text));  // then it parsed as NaN or infinity
    failure.line = line;
    failure.column = field + 1;
    const std::string where = "column " + std::to_string(field + 1) + " (" + (*layout_.names)[field] + "): ";
    if (text.empty()) failure.problem = where + "empty field, expected a number";
    else if (number) failure.problem = where + quoted(text) + " is not a finite number";
    else failure.problem = where + quoted(text) + " is not a number";
    return nullptr;
  }

  const char* unterminated(std::size_t line, std::size_t field, Failure& failure) const {
    failure.line = line;
    failure.column = field + 1;
    failure.problem = "column " + std::to_string(field + 1) + " (" + (*layout_.names)[field] +
                      "): a quoted field without its closing quote on this line";
    return nullptr;
  }

  const char* ragged(std::size_t line, Failure& failure) const {
    failure.line = line;
    failure.column = layout_.columns + 1;
    failure.problem = "more fields than the " + std::to_string(layout_.columns) + " of " + layout_.width_source +
                      " (ragged row)";
    return nullptr;
  }

  const char* ragged_count(std::size_t fields, std::size_t line, Failure& failure) const {
    failure.line = line;
    failure.column = fields + 1;
    failure.problem = std::to_string(fields) + " field(s), but " + layout_.width_source + " has " +
                      std::to_string(layout_.columns) + " (ragged row)";
    return nullptr;
  }

  const RowLayout& layout_;
};

// A zero-filled column of exactly `rows` doubles, backed by huge pages where the kernel allows (fewer faults).
std::vector<double> allocate_column(std::size_t rows) {
  std::vector<double> column;
  detail::reserve_column(column, rows);
  column.resize(rows);
  return column;
}

class TextParser {
 public:
  TextParser(const detail::TextSource& text, std::string source, const ReadOptions& options)
      : text_(text), source_(std::move(source)), options_(options) {}

  ImuLog parse() {
    detail::validate_options(options_);
    decoded_.source = source_;
    read_preamble();
    choose_columns();
    split_chunks();
    allocate();
    parse_rows();
    return detail::finish_log(std::move(decoded_), options_, [this](std::size_t row) { return line_of_row(row); });
  }

  // The same rules for text that can be read only once: blocks of it are parsed on all cores while the next
  // block is being read (decompressed), into columns sized from the stated length of the text.
  ImuLog parse(detail::TextStream& stream) {
    stream_ = &stream;
    detail::validate_options(options_);
    decoded_.source = source_;
    read_preamble();
    choose_columns();
    stream_rows();
    return detail::finish_log(std::move(decoded_), options_,
                              [this](std::size_t row) { return line_of_streamed_row(row); });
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
      bool whole = false;
      if (stream_) {
        prefix = fill(stream_blocks_[0], stream_filled_, length);
        whole = stream_ended_;
      } else {
        prefix = text_.read(0, length, preamble_);
        whole = prefix.size() == text_.size();
      }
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
    name_columns(header, first.size());
  }

  // Names and units from the header (duplicates refused), else c1, c2, ... for the first row's fields.
  void name_columns(const std::vector<std::string_view>& header, std::size_t fields) {
    if (!header.empty()) {
      layout_.width_source = "the header";
      std::unordered_map<std::string, std::size_t> first_use;  // name -> column
      for (std::size_t i = 0; i < header.size(); ++i) {
        auto column = detail::split_column_name(header[i]);
        if (column.name.empty()) column.name = default_name(i);
        if (const auto [at, added] = first_use.emplace(column.name, i); !added)
          fail(header_line_, i + 1,
               "duplicate column name '" + column.name + "' (also column " + std::to_string(at->second + 1) + ")");
        table_.names.push_back(column.name);
        table_.units.push_back(column.units);
      }
    } else {
      layout_.width_source = "the first row";
      for (std::size_t i = 0; i < fields; ++i) table_.names.push_back(default_name(i));
      table_.units.assign(fields, "");
    }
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
    if (time_ == no_column) return;
    layout_.time_field = time_;
    layout_.seconds_per_unit =
        detail::seconds_per(detail::time_column_unit(table_, time_, table_.names[time_], options_));
    if (time_ < fields.size()) set_time_origin(unquoted(fields[time_]));
    decoded_.time_origin_s =
        (static_cast<double>(layout_.origin.whole) + layout_.origin.rest) * layout_.seconds_per_unit;
  }

  // Times are stored relative to the first row's, subtracted as integers where they are integers.
  void set_time_origin(std::string_view field) {
    double relative = 0;
    if (parse_time(field.data(), field.data() + field.size(), TimeOrigin{}, relative) == nullptr) return;
    double value = 0;
    std::int64_t integer = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), integer);
    if (error == std::errc() && end == field.data() + field.size()) layout_.origin.whole = integer;
    else if (parse_double(field.data(), field.data() + field.size(), value) != nullptr) layout_.origin.rest = value;
  }

  // Pass 1: line-aligned chunks and their line counts (sequential: reading and counting is cheap next to
  // parsing). Each chunk gets room for one row per line, so pass 2 can write in place; the few comment and blank
  // lines leave holes that compact() closes.
  void split_chunks() {
    const std::size_t size = text_.size();
    std::vector<char> buffer;
    std::size_t begin = data_begin_, line = data_first_line_;
    while (begin < size) {
      std::size_t length = chunk_bytes;
      std::string_view piece = text_.read(begin, length, buffer);
      while (begin + piece.size() < size && piece.rfind('\n') == std::string_view::npos)
        piece = text_.read(begin, length *= 2, buffer);  // a line longer than a chunk
      if (begin + piece.size() < size) piece = piece.substr(0, piece.rfind('\n') + 1);
      Chunk chunk;
      chunk.begin = begin;
      chunk.end = begin + piece.size();
      chunk.lines = count_newlines(piece.data(), piece.size()) + (piece.back() != '\n' ? 1 : 0);
      chunk.first_line = line;
      chunk.first_row = reserved_rows_;
      line += chunk.lines;
      reserved_rows_ += chunk.lines - count_empty_lines(piece.data(), piece.size());
      begin = chunk.end;
      chunks_.push_back(chunk);
    }
    check_memory();
  }

  // Refuses up front a log whose columns would not fit in this machine's memory (instead of failing part-way).
  void check_memory() const {
    const double columns = static_cast<double>(selected_.size() + (time_ != no_column ? 1 : 0));
    const double needed = static_cast<double>(reserved_rows_) * columns * sizeof(double);
    const double available = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
    if (available > 0 && needed > available)
      fail(0, 0, "up to " + std::to_string(reserved_rows_) + " rows of " + std::to_string(static_cast<long>(columns)) +
                     " columns need " + std::to_string(static_cast<long>(needed / 1e9)) + " GB, more than this " +
                     "machine's " + std::to_string(static_cast<long>(available / 1e9)) +
                     " GB of memory; select fewer columns with --columns or split the file");
  }

  void allocate() {
    std::vector<std::vector<double>> columns(selected_.size() + (time_ != no_column ? 1 : 0));
    parallel_for(columns.size(), [&](std::size_t i, std::size_t) { columns[i] = allocate_column(reserved_rows_); });
    layout_.target.assign(layout_.columns, nullptr);
    layout_.scale.assign(layout_.columns, 1.0);
    layout_.names = &table_.names;
    for (std::size_t k = 0; k < selected_.size(); ++k) {
      const std::size_t field = selected_[k];
      Channel channel;
      channel.name = table_.names[field];
      channel.units = !options_.units.empty() ? options_.units : table_.units[field];
      channel.samples = std::move(columns[k]);
      layout_.target[field] = channel.samples.data();
      layout_.scale[field] = detail::scale_for(options_, channel.name);
      decoded_.channels.push_back(std::move(channel));
    }
    if (time_ != no_column) {
      decoded_.time_s = std::move(columns.back());
      layout_.time_target = decoded_.time_s.data();
    }
  }

  // Pass 2: every chunk parsed straight into its rows; the earliest problem in the file is reported.
  void parse_rows() {
    std::mutex mutex;
    std::optional<Failure> earliest;
    std::atomic<std::size_t> done{0};
    std::atomic<bool> failed{false};
    std::vector<std::vector<char>> buffers(worker_count(chunks_.size()));
    std::optional<IoError> read_error;
    parallel_for(chunks_.size(), [&](std::size_t i, std::size_t worker) {
      if (failed.load(std::memory_order_relaxed)) return;
      Chunk& chunk = chunks_[i];
      std::string_view piece;
      try {
        piece = text_.read(chunk.begin, chunk.end - chunk.begin, buffers[worker]);
      } catch (const IoError& error) {
        const std::lock_guard lock(mutex);
        read_error = error;
        failed = true;
        return;
      }
      Failure failure;
      if (!parse_chunk(chunk, piece, failure)) {
        const std::lock_guard lock(mutex);
        if (!earliest || failure.line < earliest->line) earliest = std::move(failure);
        failed = true;
      }
      report_progress(options_.progress, static_cast<double>(++done) / static_cast<double>(chunks_.size()),
                      "reading");
    });
    if (read_error) throw *read_error;
    if (earliest) fail(earliest->line, earliest->column, earliest->problem);
    compact();
    if (rows_ == 0) fail(header_line_, 0, "no data rows");
  }

  // Streamed text, block by block: each block's line-aligned chunks are counted, the columns grown to hold
  // them, and the chunks parsed on all cores while one task reads the next block (starting with the partial line
  // this block ends in). Errors are reported in text order: a bad row before a failure to read on. Kept whole: the
  // two buffers, the cut and the line count are the loop's state, shared by the reading and the parsing task.
  void stream_rows() {
    std::vector<char>* block = &stream_blocks_[0];
    std::vector<char>* next = &stream_blocks_[1];
    std::size_t filled = stream_filled_, begin = data_begin_, line = data_first_line_;
    (void)fill(*block, filled, std::max(stream_block_bytes, filled));
    reserved_rows_ = expected_rows(std::string_view(block->data(), filled).substr(begin));
    check_memory();
    allocate();
    capacity_ = reserved_rows_;
    std::uint64_t streamed = 0;
    for (;;) {
      const std::string_view text(block->data(), filled);
      std::size_t cut = filled;
      if (!stream_ended_) {
        const std::size_t newline = text.rfind('\n');
        if (newline == std::string_view::npos || newline < begin) {  // a line longer than the block
          if (filled - begin > max_preamble_bytes)
            fail(line, 0, "a line longer than " + std::to_string(max_preamble_bytes >> 20) + " MB; not a text log?");
          (void)fill(*block, filled, 2 * filled);
          continue;
        }
        cut = newline + 1;
      }
      grow_columns(split_block(text.substr(0, cut), begin, line));
      std::size_t next_filled = filled - cut;
      std::exception_ptr read_failure;
      std::optional<Failure> earliest;
      std::mutex mutex;
      const std::size_t readers = stream_ended_ ? 0 : 1;  // task 0 reads the next block, when there is one
      parallel_for(chunks_.size() + readers, [&](std::size_t i, std::size_t) {
        if (i < readers) {
          try {
            const std::size_t size = std::max(stream_block_bytes, next_filled);
            if (next->size() < size) next->resize(size);
            std::memmove(next->data(), block->data() + cut, next_filled);
            (void)fill(*next, next_filled, size);
          } catch (...) {
            read_failure = std::current_exception();
          }
          return;
        }
        Chunk& chunk = chunks_[i - readers];
        Failure failure;
        if (!parse_chunk(chunk, text.substr(chunk.begin, chunk.end - chunk.begin), failure)) {
          const std::lock_guard lock(mutex);
          if (!earliest || failure.line < earliest->line) earliest = std::move(failure);
        }
      });
      if (earliest) fail(earliest->line, earliest->column, earliest->problem);
      if (read_failure) std::rethrow_exception(read_failure);
      close_block_holes();
      streamed += cut;
      if (const std::uint64_t stated = stream_->stated_size(); stated > 0)
        report_progress(options_.progress, std::min(1.0, static_cast<double>(streamed) / static_cast<double>(stated)),
                        "reading");
      if (readers == 0) break;
      std::swap(block, next);
      filled = next_filled;
      begin = 0;
    }
    for (auto& channel : decoded_.channels) channel.samples.resize(rows_);
    if (!decoded_.time_s.empty()) decoded_.time_s.resize(rows_);
    if (rows_ == 0) fail(header_line_, 0, "no data rows");
  }

  // Closes the holes comment and blank lines left in this block's rows, and records the line each run of rows
  // starts at: streamed text cannot be rescanned later to name a bad row's line.
  void close_block_holes() {
    std::vector<std::size_t> parsed_at(chunks_.size());
    for (std::size_t i = 0; i < chunks_.size(); ++i) parsed_at[i] = chunks_[i].first_row;
    rows_ = close_holes(rows_);
    for (std::size_t i = 0; i < chunks_.size(); ++i) {
      const Chunk& chunk = chunks_[i];
      row_lines_.emplace_back(chunk.first_row, chunk.first_line);
      for (const auto& [row, resumed] : chunk.resumes) row_lines_.emplace_back(chunk.first_row + row - parsed_at[i], resumed);
    }
  }

  // Up to `length` bytes of the stream in `buffer` (holding `filled` already); fewer only at its end.
  std::string_view fill(std::vector<char>& buffer, std::size_t& filled, std::size_t length) {
    if (buffer.size() < length) buffer.resize(length);
    while (filled < length && !stream_ended_) {
      const std::size_t got = stream_->read(buffer.data() + filled, length - filled);
      stream_ended_ = got == 0;
      filled += got;
    }
    return {buffer.data(), filled};
  }

  // Rows to allocate for the whole stream, from the first block's lines and the stated length of the text (a
  // little over, so that an accurate statement means no regrowth); without one, the columns grow as needed.
  std::size_t expected_rows(std::string_view first) const {
    const std::size_t lines = count_newlines(first.data(), first.size()) + 1;
    const std::uint64_t stated = stream_->stated_size();
    if (stream_ended_ || stated <= first.size()) return lines;
    const double bytes_per_line = static_cast<double>(first.size()) / static_cast<double>(lines);
    return static_cast<std::size_t>(static_cast<double>(stated) / bytes_per_line * 1.02) + 1024;
  }

  // chunks_ for the block `text` from byte `begin`: line-aligned pieces of about chunk_bytes, their rows
  // following the rows parsed so far; `line` moves on to the first line after the block. Returns the rows needed.
  std::size_t split_block(std::string_view text, std::size_t begin, std::size_t& line) {
    chunks_.clear();
    std::size_t row = rows_;
    while (begin < text.size()) {
      std::size_t end = std::min(begin + chunk_bytes, text.size());
      if (end < text.size()) {
        const std::size_t newline = text.rfind('\n', end - 1);
        end = (newline != std::string_view::npos && newline >= begin ? newline : text.find('\n', end)) + 1;
      }
      const std::string_view piece = text.substr(begin, end - begin);
      Chunk chunk;
      chunk.begin = begin;
      chunk.end = end;
      chunk.lines = count_newlines(piece.data(), piece.size()) + (piece.back() != '\n' ? 1 : 0);
      chunk.first_line = line;
      chunk.first_row = row;
      line += chunk.lines;
      row += chunk.lines - count_empty_lines(piece.data(), piece.size());
      chunks_.push_back(std::move(chunk));
      begin = end;
    }
    return row;
  }

  // Room for `rows` rows in every column (by half again, so that an unstated length costs few copies).
  void grow_columns(std::size_t rows) {
    if (rows <= capacity_) return;
    capacity_ = std::max(rows, capacity_ + capacity_ / 2);
    const auto grow = [&](std::vector<double>& column) {
      detail::reserve_column(column, capacity_);
      column.resize(capacity_);
    };
    for (std::size_t k = 0; k < selected_.size(); ++k) {
      grow(decoded_.channels[k].samples);
      layout_.target[selected_[k]] = decoded_.channels[k].samples.data();
    }
    if (time_ != no_column) {
      grow(decoded_.time_s);
      layout_.time_target = decoded_.time_s.data();
    }
  }

  // The line of data row `row` of streamed text, from the anchors stream_rows kept.
  std::size_t line_of_streamed_row(std::size_t row) const {
    const auto after = std::upper_bound(row_lines_.begin(), row_lines_.end(), row,
                                        [](std::size_t r, const auto& anchor) { return r < anchor.first; });
    if (after == row_lines_.begin()) return 0;
    const auto& [first_row, first_line] = *std::prev(after);
    return first_line + (row - first_row);
  }

  // The rows of one chunk's text, into their rows of the columns; false (with `failure` filled) on a bad row.
  bool parse_chunk(Chunk& chunk, std::string_view piece, Failure& failure) const {
    const RowParser parser(layout_);
    const char* p = piece.data();
    const char* stop = p + piece.size();
    std::size_t line = chunk.first_line, row = chunk.first_row;
    bool ok = true;
    while (p < stop) {
      const char* q = p;
      while (q < stop && is_blank(*q)) ++q;
      if (q == stop || *q == '#' || *q == '\n' || *q == '\r') {  // comment or blank line
        const char* end = line_end(q, stop);
        p = end < stop ? end + 1 : stop;
        if (stream_) chunk.resumes.emplace_back(row, line + 1);
      } else {
        p = parser.parse(q, stop, row++, line, failure);
        if (p == nullptr) {
          ok = false;
          break;
        }
      }
      ++line;
    }
    chunk.rows = row - chunk.first_row;
    return ok;
  }

  // Closes the holes comment and blank lines left at chunk ends, moving each chunk's rows down in order.
  void compact() {
    rows_ = close_holes(0);
    for (auto& channel : decoded_.channels) channel.samples.resize(rows_);
    if (!decoded_.time_s.empty()) decoded_.time_s.resize(rows_);
  }

  // The rows of chunks_ moved down to start at `row`; returns the row after them.
  std::size_t close_holes(std::size_t row) {
    for (auto& chunk : chunks_) {
      if (chunk.first_row != row) {
        const auto move = [&](std::vector<double>& column) {
          std::memmove(column.data() + row, column.data() + chunk.first_row, chunk.rows * sizeof(double));
        };
        for (auto& channel : decoded_.channels) move(channel.samples);
        if (!decoded_.time_s.empty()) move(decoded_.time_s);
        chunk.first_row = row;
      }
      row += chunk.rows;
    }
    return row;
  }

  // The line of data row `row`, found by rescanning its chunk (only needed for error messages).
  std::size_t line_of_row(std::size_t row) const {
    const auto chunk = std::partition_point(chunks_.begin(), chunks_.end(),
                                            [row](const Chunk& c) { return c.first_row + c.rows <= row; });
    if (chunk == chunks_.end()) return 0;
    std::vector<char> buffer;
    const std::string_view piece = text_.read(chunk->begin, chunk->end - chunk->begin, buffer);
    const char* p = piece.data();
    const char* stop = p + piece.size();
    std::size_t line = chunk->first_line, current = chunk->first_row;
    while (p < stop) {
      const char* end = line_end(p, stop);
      if (is_data_line(p, content_end(p, end)) && current++ == row) return line;
      ++line;
      p = end + 1;
    }
    return 0;
  }

  const detail::TextSource& text_;
  std::string source_;
  const ReadOptions& options_;
  std::vector<char> preamble_;  // holds the first lines of a file; first_row_ points into it

  RowLayout layout_;
  detail::ColumnTable table_;  // names and units from the header (or c1, c2, ...)
  std::size_t header_line_ = 0;
  std::size_t data_begin_ = 0, data_first_line_ = 0;
  std::string_view first_row_;
  std::size_t time_ = no_column;
  std::vector<std::size_t> selected_;
  std::vector<Chunk> chunks_;
  std::size_t reserved_rows_ = 0, rows_ = 0;
  detail::DecodedLog decoded_;

  // Streamed text only.
  detail::TextStream* stream_ = nullptr;
  std::array<std::vector<char>, 2> stream_blocks_;  // the block being parsed, the next one being read
  std::size_t stream_filled_ = 0;                   // bytes of stream_blocks_[0] read for the preamble
  bool stream_ended_ = false;
  std::size_t capacity_ = 0;                                   // rows the columns have room for
  std::vector<std::pair<std::size_t, std::size_t>> row_lines_;  // (row, line) where runs of rows begin
};

}  // namespace

ImuLog parse_text(std::string_view text, const std::string& source, const ReadOptions& options) {
  const detail::TextSource memory(text);
  return TextParser(memory, source, options).parse();
}

namespace detail {

ImuLog parse_text_stream(TextStream& stream, const std::string& source, const ReadOptions& options) {
  const TextSource unused(std::string_view{});  // the parser reads only `stream`
  return TextParser(unused, source, options).parse(stream);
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
  return TextParser(file, path.string(), options).parse();
}

}  // namespace imutk::io
