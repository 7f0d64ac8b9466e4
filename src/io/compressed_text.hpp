#pragma once
// gzip and zstd text read from an input that is already open (the format probe has peeked at its first bytes).
#include "imutk/io/log.hpp"
#include "imutk/io/reader.hpp"
#include "input_stream.hpp"

namespace imutk::io::detail {

// gzip when the input starts with 1f 8b, else zstd; the text is streamed into the text parser.
[[nodiscard]] ImuLog read_compressed_stream(InputStream& input, const ReadOptions& options);

}  // namespace imutk::io::detail
