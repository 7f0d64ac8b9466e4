#include "time_column.hpp"

#include <algorithm>
#include <array>
#include <bit>

#include "column_memory.hpp"

namespace imutk::io::detail {
namespace {

constexpr std::array<double, 20> powers_of_ten{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,
                                               1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19};
constexpr std::int64_t exact_limit = std::int64_t{1} << 53;  // integers a double holds exactly

// 10^0 .. 10^18: the scales of ticks (10^19 is beyond int64; a decimal with 19 fraction digits stays a double).
constexpr std::array<std::int64_t, 19> integer_powers_of_ten = [] {
  std::array<std::int64_t, 19> powers{};
  std::int64_t power = 1;
  for (auto& p : powers) {
    p = power;
    if (power < std::int64_t{1000000000000000000}) power *= 10;
  }
  return powers;
}();

// Row j of a run, with the text reader's arithmetic (text_reader.cpp, parse_time). The ticks advance as unsigned
// integers, which wrap instead of overflowing; every tick decoded is one that was read.
double decode_tick(const EncodedTimes::Run& run, std::size_t j, const TimeScale& scale) {
  const std::uint64_t tick =
      static_cast<std::uint64_t>(run.first) + static_cast<std::uint64_t>(j) * static_cast<std::uint64_t>(run.step);
  double relative = 0.0;
  if (run.integer)
    relative =
        static_cast<double>(static_cast<std::int64_t>(tick - static_cast<std::uint64_t>(scale.whole))) - scale.rest;
  else
    relative =
        (static_cast<double>(static_cast<std::int64_t>(tick)) / powers_of_ten[static_cast<std::size_t>(run.digits)] -
         static_cast<double>(scale.whole)) -
        scale.rest;
  return relative * scale.seconds_per_unit;
}

// One row's tick at the chunk's resolution: integers as they are, decimals scaled to `digits` fraction digits.
// False when it does not fit a double exactly (then the chunk is kept as doubles).
inline bool tick_of(std::int64_t raw, TimeField field, bool integer, int digits, std::int64_t& tick) {
  if (integer) {
    tick = raw;
    return true;
  }
  const bool whole = field == TimeField::integer;
  const std::int64_t mantissa = whole ? raw : raw >> 5;
  const int fraction = whole ? 0 : static_cast<int>(raw & 31);
  return mantissa <= exact_limit && mantissa >= -exact_limit &&
         !__builtin_mul_overflow(mantissa, integer_powers_of_ten[static_cast<std::size_t>(digits - fraction)], &tick) &&
         tick <= exact_limit && tick >= -exact_limit;
}

// Whether `run` (its step known once it has two rows) goes on with `next`; extends it then.
bool extend(EncodedTimes::Run& run, const EncodedTimes::Run& next) {
  if (run.integer != next.integer || run.digits != next.digits) return false;
  const auto first = static_cast<std::uint64_t>(run.first), start = static_cast<std::uint64_t>(next.first);
  const std::uint64_t step = run.count >= 2 ? static_cast<std::uint64_t>(run.step) : start - first;
  if (next.count >= 2 && static_cast<std::uint64_t>(next.step) != step) return false;
  if (first + run.count * step != start) return false;
  run.step = static_cast<std::int64_t>(step);
  run.count += next.count;
  return true;
}

}  // namespace

// Kept whole: the ticks, their runs and the check that decoding gives back each double are one pass.
EncodedTimes encode_times(std::span<const double> seconds, std::span<const std::int64_t> raw,
                          std::span<const TimeField> fields, const TimeScale& scale) {
  EncodedTimes out;
  const std::size_t n = seconds.size();
  unsigned mask = 0;
  int digits = 0;
  for (std::size_t j = 0; j < n; ++j) {
    mask |= static_cast<unsigned>(fields[j]);
    if (fields[j] == TimeField::decimal) digits = std::max(digits, static_cast<int>(raw[j] & 31));
  }
  if (n == 0 || (mask & static_cast<unsigned>(TimeField::other)) != 0 ||
      digits >= static_cast<int>(integer_powers_of_ten.size()))
    return out;
  const bool integer = mask == static_cast<unsigned>(TimeField::integer);
  const std::size_t most_runs = n / 64 + 1;  // beyond this the timing is irregular: doubles are smaller
  std::int64_t last = 0;
  for (std::size_t j = 0; j < n; ++j) {
    std::int64_t tick = 0, step = 0;
    if (!tick_of(raw[j], fields[j], integer, digits, tick)) return {};
    EncodedTimes::Run* run = out.runs.empty() ? nullptr : &out.runs.back();
    if (run != nullptr && !__builtin_sub_overflow(tick, last, &step) && (run->count == 1 || step == run->step)) {
      run->step = step;
      ++run->count;
    } else {
      if (out.runs.size() == most_runs) return {};
      out.runs.push_back({1, integer, digits, tick, 0});
      run = &out.runs.back();
    }
    last = tick;
    if (std::bit_cast<std::uint64_t>(decode_tick(*run, run->count - 1, scale)) !=
        std::bit_cast<std::uint64_t>(seconds[j]))
      return {};
  }
  return out;
}

TimeColumn::TimeColumn(std::vector<double> values) : values_(std::move(values)), size_(values_.size()) {
  if (size_ > 0) pieces_.push_back({0, size_, false, {}, 0});
}

void TimeColumn::append(const EncodedTimes& encoded, std::span<const double> seconds) {
  if (seconds.empty()) return;
  if (!encoded.runs.empty()) {
    for (const auto& run : encoded.runs) {
      if (pieces_.empty() || !pieces_.back().run || !extend(pieces_.back().ticks, run))
        pieces_.push_back({size_, 0, true, run, 0});
      pieces_.back().count = pieces_.back().ticks.count;
      size_ += run.count;
    }
    return;
  }
  if (values_.capacity() == 0) reserve_column(values_, expected_rows_);
  if (pieces_.empty() || pieces_.back().run || pieces_.back().offset + pieces_.back().count != values_.size())
    pieces_.push_back({size_, 0, false, {}, values_.size()});
  pieces_.back().count += seconds.size();
  append_to_column(values_, seconds);
  size_ += seconds.size();
}

std::size_t TimeColumn::piece_of(std::size_t row) const {
  const auto after = std::upper_bound(pieces_.begin(), pieces_.end(), row,
                                      [](std::size_t r, const Piece& piece) { return r < piece.first_row; });
  return static_cast<std::size_t>(after - pieces_.begin()) - 1;
}

void TimeColumn::decode(const Piece& piece, std::size_t from, std::size_t count, double* out) const {
  if (piece.run)
    for (std::size_t j = 0; j < count; ++j) out[j] = decode_tick(piece.ticks, from + j, scale_) - shift_;
  else
    for (std::size_t j = 0; j < count; ++j) out[j] = values_[piece.offset + from + j] - shift_;
}

double TimeColumn::at(std::size_t i) const {
  const Piece& piece = pieces_[piece_of(i)];
  double value = 0.0;
  decode(piece, i - piece.first_row, 1, &value);
  return value;
}

void TimeColumn::for_each_block(const std::function<void(std::span<const double>)>& visit) const {
  constexpr std::size_t block = 8192;  // 64 KiB of decoded times, in the CPU cache while visited
  std::array<double, block> buffer;
  std::size_t filled = 0;
  const auto flush = [&] {
    if (filled > 0) visit(std::span<const double>(buffer.data(), filled));
    filled = 0;
  };
  for (const Piece& piece : pieces_) {
    if (!piece.run && shift_ == 0.0 && piece.count >= block) {  // stored as doubles: visited where they are
      flush();
      visit(std::span<const double>(values_.data() + piece.offset, piece.count));
      continue;
    }
    for (std::size_t from = 0; from < piece.count;) {
      const std::size_t count = std::min(piece.count - from, block - filled);
      decode(piece, from, count, buffer.data() + filled);
      filled += count;
      from += count;
      if (filled == block) flush();
    }
  }
  flush();
}

void TimeColumn::keep(std::size_t first, std::size_t count) {
  std::vector<Piece> kept;
  std::size_t row = 0;
  for (Piece piece : pieces_) {
    const std::size_t begin = std::max(first, piece.first_row);
    const std::size_t end = std::min(first + count, piece.first_row + piece.count);
    if (begin >= end) continue;
    const std::size_t skipped = begin - piece.first_row;
    if (piece.run)
      piece.ticks.first = static_cast<std::int64_t>(static_cast<std::uint64_t>(piece.ticks.first) +
                                                    skipped * static_cast<std::uint64_t>(piece.ticks.step));
    else
      piece.offset += skipped;
    piece.first_row = row;
    piece.count = piece.ticks.count = end - begin;
    row += piece.count;
    kept.push_back(piece);
  }
  pieces_ = std::move(kept);
  size_ = row;
  if (first > 0 && size_ > 0) shift_ = at(0);  // as the reader did: t - t_first, the first row becoming 0
}

std::vector<double> TimeColumn::release() {
  std::vector<double> out;
  if (pieces_.size() == 1 && !pieces_[0].run && pieces_[0].offset == 0 && shift_ == 0.0) {
    values_.resize(size_);  // only shrinks
    out = std::move(values_);
  } else {
    reserve_column(out, size_);
    for_each_block([&](std::span<const double> block) { out.insert(out.end(), block.begin(), block.end()); });
  }
  *this = TimeColumn();
  return out;
}

std::size_t TimeColumn::stored_bytes() const noexcept {
  return pieces_.size() * sizeof(Piece) + values_.size() * sizeof(double);
}

}  // namespace imutk::io::detail
