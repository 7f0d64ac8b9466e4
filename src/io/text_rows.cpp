#include "text_rows.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "column_memory.hpp"
#include "parse_number.hpp"
#include "text_tokens.hpp"

namespace imutk::io::detail {
namespace {

// A time field that reads as [-]digits not followed by '.', 'e' or 'E' is an integer, subtracted from the first
// row's as an integer so that nanoseconds since an epoch lose no precision.
[[gnu::always_inline]] inline const char* parse_integer_time(const char* p, const char* end, const TimeScale& origin,
                                                             double& relative, std::int64_t& raw) {
  std::int64_t integer = 0;
  const auto [stop, error] = std::from_chars(p, end, integer);
  if (error == std::errc() && (stop == end || (*stop != '.' && *stop != 'e' && *stop != 'E'))) {
    std::int64_t difference = 0;
    if (!__builtin_sub_overflow(integer, origin.whole, &difference)) {
      relative = static_cast<double>(difference) - origin.rest;
      raw = integer;
      return stop;
    }
  }
  return nullptr;
}

// The time field at p, relative to the first row's time in the file's unit, and what it was (raw, field: see
// TimeField). The number is read once as a double; only when its text has no point and no exponent (where it
// could be an integer) is it read again as one. The same results as trying the integer first, without reading
// decimal seconds twice (they were 3 % of a 12 h log's instructions).
[[gnu::always_inline]] inline const char* parse_time(const char* p, const char* end, const TimeScale& origin,
                                                     double& relative, std::int64_t& raw, TimeField& field) {
  double value = 0;
  PlainDecimal digits;
  const char* number_end = parse_double(p, end, value, digits);
  const auto decimal = [](char c) { return c == '.' || c == 'e' || c == 'E'; };
  const bool maybe_integer =
      number_end == nullptr || (digits.plain ? !digits.point : std::find_if(p, number_end, decimal) == number_end);
  if (maybe_integer)
    if (const char* stop = parse_integer_time(p, end, origin, relative, raw)) {
      field = TimeField::integer;
      return stop;
    }
  if (number_end != nullptr) {
    relative = (value - static_cast<double>(origin.whole)) - origin.rest;
    const bool encodable = digits.plain && !(digits.negative && digits.mantissa == 0);  // -0 is no tick
    field = encodable ? TimeField::decimal : TimeField::other;
    if (encodable)
      raw =
          (digits.negative ? -static_cast<std::int64_t>(digits.mantissa) : static_cast<std::int64_t>(digits.mantissa)) *
              32 +
          digits.fraction;
  }
  return number_end;
}

// Where a row's time goes.
struct TimeRow {
  double* seconds;
  std::int64_t* raw;
  TimeField* field;
};

class RowParser {
 public:
  RowParser(const RowLayout& layout, double* const* targets, TimeRow time)
      : layout_(layout), targets_(targets), time_(time) {}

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
      double* target = targets_[field];
      // A quoted number ("1.5", RFC 4180) is read inside its quotes; a quoted text field is skipped whole.
      const bool quoted = p < stop && *p == '"';
      const auto closed = [&](const char* end) { return end != nullptr && (!quoted || (end < stop && *end == '"')); };
      if (field == layout_.time_field) {
        double relative = 0;
        p = parse_time(p + quoted, stop, layout_.time, relative, time_.raw[row], time_.field[row]);
        if (!closed(p) || !separates(p += quoted) || !std::isfinite(relative))
          return bad_number(start, stop, line, field, failure);
        time_.seconds[row] = relative * layout_.time.seconds_per_unit;
        if (target != nullptr) target[row] = relative * layout_.time.seconds_per_unit * layout_.scale[field];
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
    double* const* targets = targets_;
    const double* scales = layout_.scale.data();
    const std::size_t last = layout_.columns - 1;
    for (std::size_t field = 0;; ++field) {
      double* target = targets[field];
      const char* end = nullptr;
      if (field == layout_.time_field) {
        double relative = 0;
        end = parse_time(p, stop, layout_.time, relative, time_.raw[row], time_.field[row]);
        if (end == nullptr || !std::isfinite(relative)) return nullptr;
        time_.seconds[row] = relative * layout_.time.seconds_per_unit;
        if (target != nullptr) target[row] = relative * layout_.time.seconds_per_unit * scales[field];
      } else {
        double value = 0;
        PlainDecimal digits;
        if (target == nullptr || (end = parse_double(p, stop, value, digits)) == nullptr ||
            (!digits.plain && !std::isfinite(value)))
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
    if (text.empty())
      failure.problem = where + "empty field, expected a number";
    else if (number)
      failure.problem = where + quoted(text) + " is not a finite number";
    else
      failure.problem = where + quoted(text) + " is not a number";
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
    failure.problem =
        "more fields than the " + std::to_string(layout_.columns) + " of " + layout_.width_source + " (ragged row)";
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
  double* const* targets_;
  TimeRow time_;
};

}  // namespace

void ChunkRows::prepare(const RowLayout& layout, std::size_t bytes) {
  // A row has at least one character per field (its delimiters and its line break), the last perhaps one fewer.
  const std::size_t rows = bytes / std::max<std::size_t>(layout.columns, 1) + 2;
  if (rows > capacity_ || channels_.size() != layout.channels) {
    capacity_ = std::max(rows, capacity_);
    channels_.clear();
    for (std::size_t k = 0; k < layout.channels; ++k) channels_.emplace_back(new double[capacity_]);
    seconds_.reset(new double[capacity_]);
    raw_.reset(new std::int64_t[capacity_]);
    fields_.reset(new TimeField[capacity_]);
    // The rows a chunk like the first block's holds (and a quarter more) are populated now rather than faulted in
    // page by page (column_memory.hpp); the worst-case rest of the capacity stays untouched.
    if (layout.row_bytes > 0) {
      const std::size_t likely = std::min(capacity_, bytes / layout.row_bytes * 5 / 4 + 64);
      for (auto& channel : channels_) populate(channel.get(), channel.get() + likely);
      if (layout.time_field != no_column) {
        populate(seconds_.get(), seconds_.get() + likely);
        populate(raw_.get(), raw_.get() + likely);
        populate(fields_.get(), fields_.get() + likely);
      }
    }
  }
  targets_.assign(layout.columns, nullptr);
  for (std::size_t field = 0; field < layout.columns; ++field)
    if (layout.channel[field] != no_column) targets_[field] = channels_[layout.channel[field]].get();
}

bool ChunkRows::parse(const RowLayout& layout, std::string_view text, Failure& failure) {
  prepare(layout, text.size());
  resumes_.clear();
  const RowParser parser(layout, targets_.data(), TimeRow{seconds_.get(), raw_.get(), fields_.get()});
  const char* p = text.data();
  const char* stop = p + text.size();
  std::size_t line = 0, row = 0;
  bool ok = true;
  while (p < stop) {
    const char* q = p;
    while (q < stop && is_blank(*q)) ++q;
    if (q == stop || *q == '#' || *q == '\n' || *q == '\r') {  // comment or blank line
      const char* end = line_end(q, stop);
      p = end < stop ? end + 1 : stop;
      resumes_.emplace_back(row, line + 1);
    } else {
      p = parser.parse(q, stop, row, line, failure);
      if (p == nullptr) {
        ok = false;
        break;
      }
      ++row;
    }
    ++line;
  }
  rows_ = row;
  lines_ = line;
  return ok;
}

}  // namespace imutk::io::detail
