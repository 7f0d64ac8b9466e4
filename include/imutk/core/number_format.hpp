#pragma once
// Numbers as text for tables and messages, in one place so that the commands and reports agree. `significant` is
// a count of significant digits in the style of std::ostream / printf %g (trailing zeros dropped).
#include <string>

namespace imutk {

// Named precisions: what each kind of figure is shown with.
namespace digits {
inline constexpr int constant = 6;     // filter constants, rates, derived parameters
inline constexpr int measured = 4;     // errors, standard deviations, bandwidths
inline constexpr int ratio = 3;        // ratios, p-values, uncertainties
inline constexpr int gain = 5;         // Kalman gains
inline constexpr int tau = 10;         // taus quoted in messages (grid points told apart)
inline constexpr int label = 2;        // figure annotations
}  // namespace digits

[[nodiscard]] std::string format_number(double value, int significant = digits::constant);
// The shortest text that reads back as exactly `value` (std::to_chars), for CSV and messages quoting input.
[[nodiscard]] std::string format_shortest(double value);

}  // namespace imutk
