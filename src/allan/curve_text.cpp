#include "imutk/allan/curve_text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string_view>

#include "imutk/core/number_format.hpp"

namespace imutk::allan {
namespace {

// RFC 4180 quoting for names from the log, and a leading apostrophe where a spreadsheet would read the name as a
// formula (=, +, -, @; OWASP's CSV-injection advice).
std::string csv_field(const std::string& text) {
  std::string field = !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos
                          ? "'" + text
                          : text;
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string quoted = "\"";
  for (const char c : field) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string format_csv(const std::vector<AllanCurve>& curves) {
  std::string out = "channel,units,deviation,data_type,tau,m,n,dev,lo,hi,alpha,edf\n";
  for (const auto& curve : curves) {
    const std::string prefix = csv_field(curve.channel) + "," + csv_field(curve.units) + "," +
                               to_string(curve.deviation) + "," + to_string(curve.data_type) + ",";
    for (const auto& p : curve.points)
      out += prefix + format_shortest(p.tau) + "," + std::to_string(p.m) + "," + std::to_string(p.n) + "," +
             format_shortest(p.dev) + "," + format_shortest(p.lo) + "," + format_shortest(p.hi) + "," +
             std::to_string(p.alpha) + "," + format_shortest(p.edf) + "\n";
  }
  return out;
}

std::string format_table(const std::vector<AllanCurve>& curves) {
  std::string out;
  char line[256];
  for (const auto& curve : curves) {
    std::string upper = to_string(curve.deviation);
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
    out += "\n" + curve.channel + (curve.units.empty() ? "" : " [" + curve.units + "]") + "  " + upper + "  (" +
           to_string(curve.data_type) + " data)\n";
    std::snprintf(line, sizeof line, "%12s %10s %10s %5s %9s %12s %12s %12s\n", "tau [s]", "m", "n", "alpha", "edf",
                  "lo", "dev", "hi");
    out += line;
    for (const auto& p : curve.points) {
      std::snprintf(line, sizeof line, "%12.5e %10ld %10ld %5d %9.4g %12.5e %12.5e %12.5e\n", p.tau, p.m, p.n,
                    p.alpha, p.edf, p.lo, p.dev, p.hi);
      out += line;
    }
  }
  return out;
}

}  // namespace imutk::allan
