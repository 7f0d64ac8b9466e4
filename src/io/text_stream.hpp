#pragma once
// Text that can be read only once and in order, such as a decompressor's output, and its parser: the text passes
// through in blocks of a few MiB, so that memory holds the parsed columns and not the text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "imutk/io/log.hpp"
#include "imutk/io/reader.hpp"
#include "input_stream.hpp"

namespace imutk::io::detail {

class TextStream {
 public:
  virtual ~TextStream() = default;
  // Up to `room` (> 0) more bytes into `out`; 0 once the text has ended. Throws InputError or IoError naming the file.
  virtual std::size_t read(char* out, std::size_t room) = 0;
  // The text's length as the container states it (0: not stated), to size the columns once.
  [[nodiscard]] virtual std::uint64_t stated_size() const = 0;
};

// As parse_text, for text read from `stream`; `source` names it in errors.
[[nodiscard]] ImuLog parse_text_stream(TextStream& stream, const std::string& source, const ReadOptions& options);

// Plain text from an input read once in order (standard input, a FIFO, a /proc file, or a file already open).
[[nodiscard]] ImuLog read_text_stream(InputStream& input, const ReadOptions& options);

}  // namespace imutk::io::detail
