#include "imutk/core/number_format.hpp"

#include <charconv>
#include <sstream>

namespace imutk {

std::string format_number(double value, int significant) {
  std::ostringstream out;
  out.precision(significant);
  out << value;
  return out.str();
}

std::string format_shortest(double value) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

}  // namespace imutk
