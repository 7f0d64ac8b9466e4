#include "matio_diagnostics.hpp"

#include <hdf5.h>
#include <matio.h>

#include <mutex>

namespace imutk::io::detail {
namespace {

thread_local std::string matio_message;

void keep_matio_error(int level, char* message) {
  if (level <= 2 && message != nullptr) matio_message = message;  // errors and critical messages only
}

}  // namespace

void quiet_matio() {
  static std::once_flag once;
  std::call_once(once, [] {
    Mat_LogInitFunc("imutk", keep_matio_error);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

std::string take_matio_detail() {
  std::string text = matio_message.empty() ? "" : " (" + matio_message + ")";
  matio_message.clear();
  return text;
}

void clear_matio_detail() { matio_message.clear(); }

}  // namespace imutk::io::detail
