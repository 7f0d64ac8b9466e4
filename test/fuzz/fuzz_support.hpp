#pragma once
// What the fuzz targets share: the input as text, a scratch file for readers that take a path, and the rule that
// only imutk::Error (a refused input, reported to the user) may leave a reader; anything else is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "imutk/core/error.hpp"

namespace imutk::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The input written to a file named with `extension` in the temporary folder (one per process), for readers
// that take a path (matio, load_plant).
inline std::filesystem::path scratch_file(std::string_view bytes, const std::string& extension) {
  static const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                            ("imutk-fuzz-" + std::to_string(::getpid()) + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// Runs `body`; an imutk::Error is an input refused with a message, the expected outcome for most inputs.
template <typename Body>
void refuse_or_accept(Body&& body) {
  try {
    body();
  } catch (const Error&) {
  }
}

}  // namespace imutk::fuzz
