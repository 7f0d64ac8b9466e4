#pragma once
// The report's conventions for numbers in its tables and sentences, on top of core/number_format: a missing value
// (NaN) reads "n/a", and p-values have their own precision.
#include <string>

#include "imutk/core/number_format.hpp"

namespace imutk::report {

// format_fixed, "n/a" for NaN ("0.920").
std::string fixed(double value, int decimals);
// Three significant figures for p >= 0.001 ("0.0123"), else scientific with two ("3.4e-07"); "< 1e-300" for 0.
std::string p_value(double p);
// "p = 0.0123", or "p < 1e-300" when it underflows.
std::string p_phrase(double p);
// format_number, "n/a" for NaN ("0.00412", "1.2e-05").
std::string significant(double value, int digits = digits::ratio);
// A confidence level as the report names its intervals: 0.95 -> "95 %".
std::string confidence_percent(double confidence);

}  // namespace imutk::report
