#include "imutk/io/mat_contents.hpp"

#include <matio.h>

#include <algorithm>
#include <memory>

#include "imutk/core/error.hpp"
#include "mat_header.hpp"
#include "matio_diagnostics.hpp"

namespace imutk::io {

MatContents list_mat_variables(const std::filesystem::path& path) {
  MatContents contents;
  detail::quiet_matio();
  detail::check_mat_header(path, path.string());  // matio trusts the sizes a header states
  const std::unique_ptr<mat_t, decltype(&Mat_Close)> file(Mat_Open(path.c_str(), MAT_ACC_RDONLY), &Mat_Close);
  if (!file) return contents;
  contents.opened = true;
  for (;;) {
    const std::unique_ptr<matvar_t, decltype(&Mat_VarFree)> info(Mat_VarReadNextInfo(file.get()), &Mat_VarFree);
    if (!info) break;
    MatVariableInfo v;
    v.name = info->name ? info->name : "";
    v.rank = static_cast<std::size_t>(info->rank);
    v.rows = info->rank >= 1 ? info->dims[0] : 0;
    v.cols = info->rank >= 2 ? info->dims[1] : 0;
    v.real_numeric = info->class_type != MAT_C_CELL && info->class_type != MAT_C_STRUCT &&
                     info->class_type != MAT_C_CHAR && !info->isComplex;
    contents.variables.push_back(std::move(v));
  }
  return contents;
}

// One function: the checks in the order a reader meets them (file, variable, shape), each naming its option.
std::optional<MatOptionProblem> check_mat_options(const std::filesystem::path& path, const ReadOptions& options) {
  using Option = MatOptionProblem::Option;
  const std::string file = path.filename().string();
  MatContents contents;
  try {
    contents = list_mat_variables(path);
  } catch (const InputError& error) {
    return MatOptionProblem{Option::file, error.what()};
  }
  if (!contents.opened) return MatOptionProblem{Option::file, "cannot open " + path.string() + " as a MATLAB file"};
  if (contents.variables.empty()) return MatOptionProblem{Option::file, path.string() + " holds no variables"};
  const MatVariableInfo* info = nullptr;
  if (options.variable.empty()) {
    if (contents.variables.size() > 1)
      return MatOptionProblem{Option::variable, "missing, and " + file + " holds more than one variable"};
    info = &contents.variables.front();
  } else {
    const auto found = std::find_if(contents.variables.begin(), contents.variables.end(),
                                    [&](const MatVariableInfo& v) { return v.name == options.variable; });
    if (found == contents.variables.end())
      return MatOptionProblem{Option::variable, "no variable \"" + options.variable + "\" in " + file};
    info = &*found;
  }
  const std::string name = info->name.empty() ? options.variable : info->name;
  if (info->rank != 2 || !info->real_numeric)
    return MatOptionProblem{Option::variable, "\"" + name + "\" is not a real 2-D numeric matrix"};
  const std::size_t wanted = options.channel_names.size();
  const bool fits = options.mat_layout == MatLayout::rows   ? info->rows == wanted
                    : options.mat_layout == MatLayout::cols ? info->cols == wanted
                                                            : std::min(info->rows, info->cols) == wanted;
  if (fits) return std::nullopt;
  std::string names;
  for (const auto& channel : options.channel_names) names += (names.empty() ? "" : ",") + channel;
  return MatOptionProblem{Option::layout,
                          "\"" + name + "\" is " + std::to_string(info->rows) + "x" + std::to_string(info->cols) +
                              " but the layout names " + std::to_string(wanted) + " " +
                              (options.mat_layout == MatLayout::cols ? "columns" : "rows") + " (" + names + ")"};
}

}  // namespace imutk::io
