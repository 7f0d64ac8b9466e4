#pragma once
// The data rows of delimited text: one chunk of whole lines parsed into that chunk's own arrays (ChunkRows), small
// enough to stay in the CPU cache until the reader appends them to the columns. The time field is kept both as
// seconds and as what it was (time_column.hpp). The reader's hottest code.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "column_choice.hpp"
#include "time_column.hpp"

namespace imutk::io::detail {

// How the fields of a row are read; shared by every worker.
struct RowLayout {
  char delimiter = ',';
  std::size_t columns = 0;
  std::vector<std::size_t> channel;  // per field: the channel it is read into, or no_column
  std::vector<double> scale;         // per field
  std::size_t channels = 0;
  std::size_t time_field = no_column;
  TimeScale time;  // how the time field becomes seconds from the first row
  std::size_t row_bytes = 0;  // bytes per data row in the first block (0: unknown), to populate a chunk's arrays
  const std::vector<std::string>* names = nullptr;
  std::string width_source;  // "the header" or "the first row", for ragged-row messages
};

struct Failure {
  std::size_t line = 0, column = 0;  // line: counted from the chunk's first line (0)
  std::string problem;
};

// The rows of one chunk as parsed; one per worker, reused chunk after chunk (its arrays are allocated once and not
// initialised: only the rows parsed are ever written or read).
class ChunkRows {
 public:
  // Parses `text` (whole lines). False on a bad row, with `failure` filled; the rows before it are kept.
  bool parse(const RowLayout& layout, std::string_view text, Failure& failure);

  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::size_t lines() const noexcept { return lines_; }
  [[nodiscard]] std::span<const double> channel(std::size_t k) const { return {channels_[k].get(), rows_}; }
  [[nodiscard]] std::span<const double> seconds() const { return {seconds_.get(), rows_}; }
  [[nodiscard]] std::span<const std::int64_t> raw_times() const { return {raw_.get(), rows_}; }
  [[nodiscard]] std::span<const TimeField> time_fields() const { return {fields_.get(), rows_}; }
  // (row, line) where data resumes after comment or blank lines, both counted within the chunk.
  [[nodiscard]] const std::vector<std::pair<std::size_t, std::size_t>>& resumes() const noexcept { return resumes_; }

 private:
  void prepare(const RowLayout& layout, std::size_t bytes);

  std::size_t capacity_ = 0, rows_ = 0, lines_ = 0;
  std::vector<std::unique_ptr<double[]>> channels_;
  std::unique_ptr<double[]> seconds_;
  std::unique_ptr<std::int64_t[]> raw_;
  std::unique_ptr<TimeField[]> fields_;
  std::vector<double*> targets_;  // per field: where its values go, or nullptr
  std::vector<std::pair<std::size_t, std::size_t>> resumes_;
};

}  // namespace imutk::io::detail
