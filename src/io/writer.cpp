#include "imutk/io/writer.hpp"

#include <algorithm>
#include <charconv>
#include <memory>
#include <string>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"

namespace imutk::io {
namespace {

constexpr std::size_t rows_per_block = 1 << 14;

// Brackets would be read back as units and a line break as a new row; commas and quotes are quoted (RFC 4180).
void check_label(const std::string& text, const std::string& what) {
  if (text.find_first_of("[]\r\n") != std::string::npos)
    throw UsageError(what + " '" + text + "' cannot be written to CSV: it holds a bracket or line break");
}

// "name [units]", quoted per RFC 4180 ("" for a quote inside) when it holds a comma or a quote.
std::string header_field(const Channel& channel) {
  check_label(channel.name, "channel name");
  check_label(channel.units.text(), "unit");
  const std::string field = channel.name + (channel.units.empty() ? "" : " [" + channel.units.text() + "]");
  if (field.find_first_of(",\"") == std::string::npos) return field;
  std::string quoted = "\"";
  for (const char c : field) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + '"';
}

std::string header(const ImuLog& log, bool time) {
  std::string line = time ? "time [s]" : "";
  for (const auto& channel : log.channels) {
    if (!line.empty()) line += ',';
    line += header_field(channel);
  }
  return line + '\n';
}

constexpr std::size_t longest_double = 32;  // to_chars needs at most 24 characters for a double

// Rows [begin, end) in shortest round-trip form (to_chars without precision) into `out`, which holds room for
// rows_per_block rows; returns the end of the text.
char* format_rows(const ImuLog& log, bool time, std::size_t begin, std::size_t end, char* out) {
  for (std::size_t row = begin; row < end; ++row) {
    if (time) out = std::to_chars(out, out + longest_double, log.time_s[row]).ptr;
    for (std::size_t c = 0; c < log.channels.size(); ++c) {
      if (time || c > 0) *out++ = ',';
      out = std::to_chars(out, out + longest_double, log.channels[c].samples[row]).ptr;
    }
    *out++ = '\n';
  }
  return out;
}

}  // namespace

void write_csv(const ImuLog& log, std::ostream& out, const WriteOptions& options) {
  const bool time = options.with_time && !log.time_s.empty();
  const std::size_t rows = time ? log.time_s.size() : log.samples();
  for (const auto& channel : log.channels)
    if (channel.samples.size() != rows)
      throw UsageError("channel '" + channel.name + "' has " + std::to_string(channel.samples.size()) +
                       " samples, expected " + std::to_string(rows));
  if (log.channels.empty() && !time) throw UsageError("the log has no channels to write");
  const std::string head = header(log, time);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));

  // Blocks of rows formatted by all cores, written in order.
  const std::size_t blocks = (rows + rows_per_block - 1) / rows_per_block;
  const std::size_t threads = worker_count(blocks);
  const std::size_t fields = log.channels.size() + (time ? 1 : 0);
  const std::size_t capacity = rows_per_block * (fields * (longest_double + 1) + 1);
  std::vector<std::unique_ptr<char[]>> buffers(threads);
  std::vector<std::size_t> lengths(threads);
  for (auto& buffer : buffers) buffer = std::make_unique_for_overwrite<char[]>(capacity);
  for (std::size_t block = 0; block < rows; block += rows_per_block * threads) {
    const auto part = [&](std::size_t t) {
      const std::size_t begin = std::min(rows, block + t * rows_per_block);
      const std::size_t end = std::min(rows, begin + rows_per_block);
      lengths[t] = static_cast<std::size_t>(format_rows(log, time, begin, end, buffers[t].get()) - buffers[t].get());
    };
    parallel_for(threads, [&](std::size_t t, std::size_t) { part(t); }, threads);
    for (std::size_t t = 0; t < threads; ++t) out.write(buffers[t].get(), static_cast<std::streamsize>(lengths[t]));
    if (!out) throw IoError("writing the CSV failed");
    report_progress(options.progress, static_cast<double>(std::min(rows, block + rows_per_block * threads)) /
                                          static_cast<double>(rows), "writing");
  }
  out.flush();
  if (!out) throw IoError("writing the CSV failed");
}

void write_csv(const ImuLog& log, const std::filesystem::path& path, const WriteOptions& options) {
  AtomicFile file(path);
  try {
    write_csv(log, file.stream(), options);
  } catch (const IoError&) {
    throw IoError("cannot write " + path.string() + " (disk full?)");
  }
  file.commit();
}

}  // namespace imutk::io
