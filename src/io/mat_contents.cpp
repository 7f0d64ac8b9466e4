#include "imutk/io/mat_contents.hpp"

#include <matio.h>

#include <memory>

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

}  // namespace imutk::io
