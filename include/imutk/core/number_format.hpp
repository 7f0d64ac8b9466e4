#pragma once
// Numbers as text for tables and messages, in one place so that the commands and reports agree: significant digits
// (format_number), a fixed count of decimals (format_fixed) and the shortest round-trip form (format_shortest).
#include <string>

namespace imutk {

// Named precisions: what each kind of figure is shown with.
namespace digits {
inline constexpr int constant = 6;          // filter constants, rates, derived parameters (std::ostream's default)
inline constexpr int measured = 4;          // errors, standard deviations, bandwidths
inline constexpr int ratio = 3;             // ratios, p-values, uncertainties, summaries of simulated runs
inline constexpr int gain = 5;              // Kalman gains
inline constexpr int tau = 10;              // taus quoted in messages (grid points told apart)
inline constexpr int label = 2;             // figure annotations
inline constexpr int float_round_trip = 9;  // constants for a float (C header): read back as the same float
}  // namespace digits

// `significant` digits in the style of std::ostream / printf %g: plain or scientific as shorter, trailing zeros
// dropped ("0.00412", "1.2e-05"); non-finite values as "inf", "-inf", "nan". Digits are clamped to 0 .. 40 (more
// than a double holds), as are format_fixed's decimals.
[[nodiscard]] std::string format_number(double value, int significant = digits::constant);
// `decimals` places after the point, as printf %.*f ("0.920", "12"), for table columns and quantities quoted to a
// fixed resolution; a value that rounds to zero is written without a sign ("0.00", not "-0.00").
[[nodiscard]] std::string format_fixed(double value, int decimals);
// The shortest text that reads back as exactly `value` (std::to_chars), for CSV and messages quoting input.
[[nodiscard]] std::string format_shortest(double value);

}  // namespace imutk
