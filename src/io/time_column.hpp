#pragma once
// The time column of a log as read, stored as what it is. A logger's clock printed at a steady rate is an
// arithmetic sequence of integer ticks (nanoseconds, or seconds with k decimals): such runs are kept as (first
// tick, step, count) and decoded on demand with the text reader's own arithmetic, so the 8.6 M times of a 12 h,
// 200 Hz log cost a few dozen bytes instead of 69 MB. Other rows (jitter, exponents, readers that decode doubles)
// are kept as the doubles they were read as. Lossless: a run is kept only when decoding it gives back every one of
// its doubles bit for bit.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace imutk::io::detail {

// How the text reader turned a time field into seconds from the first row: an integer field as
// (tick - whole) - rest, a decimal one (tick / 10^k) as (value - whole) - rest, then times seconds_per_unit.
struct TimeScale {
  std::int64_t whole = 0;
  double rest = 0.0;
  double seconds_per_unit = 1.0;
};

// What one row's time field was, as the row parser saw it.
enum class TimeField : std::uint8_t {
  integer = 1,  // raw: the integer
  decimal = 2,  // raw: signed mantissa * 32 + fraction digits, the value being mantissa / 10^fraction
  other = 4,    // anything else (exponent, more digits than a double holds exactly, -0)
};

// The rows of one parsed chunk in the column's form: runs of ticks when they reproduce `seconds`, else none
// (the chunk is kept as its doubles).
struct EncodedTimes {
  struct Run {
    std::size_t count = 0;
    bool integer = false;  // else decimal, ticks of 10^-digits
    int digits = 0;
    std::int64_t first = 0, step = 0;
  };
  std::vector<Run> runs;  // empty: keep the doubles
};

// Encodes a chunk's times (parallel-safe, no shared state): `seconds` as parsed, `raw` and `fields` per row.
[[nodiscard]] EncodedTimes encode_times(std::span<const double> seconds, std::span<const std::int64_t> raw,
                                        std::span<const TimeField> fields, const TimeScale& scale);

class TimeColumn {
 public:
  TimeColumn() = default;
  // Times that a reader decoded itself (MAT, recorded messages): kept as they are, without a copy.
  TimeColumn(std::vector<double> values);  // NOLINT(google-explicit-constructor): readers assign their vectors

  void set_scale(const TimeScale& scale) { scale_ = scale; }
  // Room for `rows` doubles, should a chunk need them (reserved, not touched).
  void expect_rows(std::size_t rows) { expected_rows_ = rows; }
  // The next rows, in order: `encoded` from encode_times of these `seconds`.
  void append(const EncodedTimes& encoded, std::span<const double> seconds);

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  // One time (for messages and the ends of the log).
  [[nodiscard]] double at(std::size_t i) const;
  // Calls `visit` with consecutive spans of the times, in order, covering the column.
  void for_each_block(const std::function<void(std::span<const double>)>& visit) const;
  // Keeps rows [first, first + count); when first > 0 the times then count from the new first row. Once only.
  void keep(std::size_t first, std::size_t count);
  // The times as doubles (moved out when they are stored so).
  [[nodiscard]] std::vector<double> release();
  // Bytes the column holds (for tests of the compact form).
  [[nodiscard]] std::size_t stored_bytes() const noexcept;

 private:
  struct Piece {
    std::size_t first_row = 0, count = 0;
    bool run = false;
    EncodedTimes::Run ticks;  // when run
    std::size_t offset = 0;   // into values_, when not
  };
  void decode(const Piece& piece, std::size_t from, std::size_t count, double* out) const;
  [[nodiscard]] std::size_t piece_of(std::size_t row) const;

  TimeScale scale_;
  std::vector<Piece> pieces_;
  std::vector<double> values_;
  std::size_t size_ = 0;
  std::size_t expected_rows_ = 0;
  double shift_ = 0.0;  // subtracted from every time after keep()
};

}  // namespace imutk::io::detail
