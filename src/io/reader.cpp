#include "imutk/io/reader.hpp"

#include <array>
#include <cstdio>
#include <memory>
#include <string_view>

#include "compressed_text.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/log_formats.hpp"
#include "input_stream.hpp"
#include "spool.hpp"
#include "text_stream.hpp"

namespace imutk::io {
namespace {

using Format = LogFormat;

Format probe(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path) && std::filesystem::exists(path / "metadata.yaml"))
    return Format::ros2_sqlite;
  std::array<char, log_probe_bytes> head{};
  std::size_t got = 0;
  if (const std::unique_ptr<std::FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
      file)
    got = std::fread(head.data(), 1, head.size(), file.get());
  return log_format_of(std::string_view(head.data(), got), path);
}

ImuLog read_format(Format format, const std::filesystem::path& path, const ReadOptions& options) {
  switch (format) {
    case Format::mat: return read_mat(path, options);
    case Format::ros1_bag: return read_ros1_bag(path, options);
    case Format::mcap: return read_mcap(path, options);
    case Format::ros2_sqlite: return read_ros2_sqlite(path, options);
    case Format::ulog: return read_ulog(path, options);
    case Format::compressed_text: return read_compressed_text(path, options);
    case Format::text: break;
  }
  return read_text(path, options);
}

// Standard input, a FIFO, `<(cat log.csv)` or a /proc file: opened once and probed from the bytes read ahead.
// Text and compressed text stream; the formats read at offsets are spooled first (spool.hpp).
ImuLog read_stream_log(const std::filesystem::path& path, const ReadOptions& options) {
  detail::InputStream input(path);
  const Format format = log_format_of(input.peek(log_probe_bytes), path);
  if (format == Format::compressed_text) return detail::read_compressed_stream(input, options);
  if (format == Format::text) return detail::read_text_stream(input, options);
  const detail::Spool spool(input, detail::spool_memory_limit, format == Format::ros2_sqlite);
  return detail::read_spooled(spool, input.name(), [&](const std::filesystem::path& copy) {
    return read_format(format, copy, options);
  });
}

}  // namespace

ImuLog read_log(const std::filesystem::path& path, const ReadOptions& options) {
  if (detail::is_stream_input(path)) return read_stream_log(path, options);
  const Format format = probe(path);
  if (format != Format::text && format != Format::ros2_sqlite && !std::filesystem::is_regular_file(path))
    throw IoError("cannot open '" + path.string() + "': " +
                  (std::filesystem::is_directory(path) ? "it is a folder" : "no such file"));
  return read_format(format, path, options);
}

LogFormat probe_format(const std::filesystem::path& path) { return probe(path); }

TimeSource parse_time_source(const std::string& text) {
  if (text == "header") return TimeSource::header;
  if (text == "receive") return TimeSource::receive;
  throw UsageError("time source '" + text + "': expected header or receive");
}

}  // namespace imutk::io
