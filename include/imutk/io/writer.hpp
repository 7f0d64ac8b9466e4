#pragma once
// Comma-separated output of an ImuLog that the text reader reads back to identical doubles:
// header "time [s],gx [deg/s],...", values in shortest round-trip form (std::to_chars).
#include <filesystem>
#include <ostream>

#include "imutk/core/progress.hpp"
#include "imutk/io/log.hpp"

namespace imutk::io {

struct WriteOptions {
  bool with_time = true;  // write ImuLog::time_s as the first column "time [s]" (when the log has one)
  ProgressCallback progress;
};

// Writes atomically (temporary file, then rename); throws IoError when writing fails, UsageError when channel
// lengths differ from each other or from time_s, or a name or unit holds a bracket or line break (one holding a
// comma or quote is written quoted per RFC 4180).
void write_csv(const ImuLog& log, const std::filesystem::path& path, const WriteOptions& options = {});
// The same content to a stream (e.g. standard output); throws IoError when the stream fails.
void write_csv(const ImuLog& log, std::ostream& out, const WriteOptions& options = {});

}  // namespace imutk::io
