#include "imutk/report/format.hpp"

#include <cmath>

#include "imutk/core/number_format.hpp"

namespace imutk::report {

std::string fixed(double value, int decimals) {
  return std::isnan(value) ? "n/a" : format_fixed(value, decimals);
}

std::string significant(double value, int digits) {
  return std::isnan(value) ? "n/a" : format_number(value, digits);
}

std::string confidence_percent(double confidence) { return significant(confidence * 100.0, 3) + " %"; }

std::string p_value(double p) {
  if (!(p > 0.0)) return "< 1e-300";
  if (p >= 0.001) return significant(p, 3);
  return significant(p, 2);
}

std::string p_phrase(double p) { return p > 0.0 ? "p = " + p_value(p) : "p " + p_value(p); }

}  // namespace imutk::report
