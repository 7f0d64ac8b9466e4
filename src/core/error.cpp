#include "imutk/core/error.hpp"

namespace imutk {
namespace {

std::string located(const std::string& file, std::size_t line, std::size_t column, const std::string& problem) {
  std::string where = file;
  if (line > 0) where += (where.empty() ? "line " : ":") + std::to_string(line);
  if (column > 0) where += (line > 0 ? ":" : ":column ") + std::to_string(column);
  return where.empty() ? problem : where + ": " + problem;
}

}  // namespace

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
      continue;
    }
    static constexpr char hex[] = "0123456789abcdef";
    out += "\\x";
    out += hex[byte >> 4];
    out += hex[byte & 0xf];
  }
  return out;
}

InputError::InputError(std::string file, std::size_t line, std::size_t column, const std::string& problem)
    : Error(located(file, line, column, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      problem_(problem) {}

}  // namespace imutk
