#pragma once
// What a MATLAB file holds, without decoding it: the name and shape of every variable, so that callers (the
// placement manifest) can point at the entry that is wrong before reading. io is the only module that opens logs.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imutk/io/reader.hpp"

namespace imutk::io {

struct MatVariableInfo {
  std::string name;
  std::size_t rank = 0, rows = 0, cols = 0;  // dims[0], dims[1]
  bool real_numeric = false;                 // not cell, struct, char or complex
};

struct MatContents {
  bool opened = false;  // false: not a MATLAB file matio can open
  std::vector<MatVariableInfo> variables;
};

// Throws InputError for a file whose structure is implausible (the check read_mat makes before matio; see
// mat_header.hpp), IoError when it cannot be read.
[[nodiscard]] MatContents list_mat_variables(const std::filesystem::path& path);

// The reading option a MAT file contradicts, and how.
struct MatOptionProblem {
  enum class Option { file, variable, layout } option;
  std::string problem;
};

// Checks `options` against the file's list of variables before anything is decoded: the variable (empty: the only
// one) exists and is a real 2-D numeric matrix with as many rows (MatLayout::rows), columns (cols) or entries along
// its shorter side (detect) as `channel_names` names. nullopt when it fits.
[[nodiscard]] std::optional<MatOptionProblem> check_mat_options(const std::filesystem::path& path,
                                                                const ReadOptions& options);

}  // namespace imutk::io
