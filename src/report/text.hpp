#pragma once
// String building by appending: also sidesteps GCC 12's false -Wrestrict on "literal" + std::string chains.
#include <string>

namespace imutk::report {

template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

}  // namespace imutk::report

#include <vector>

#include "imutk/stats/manifest.hpp"

namespace imutk::report {

// "motor = enabled, mount = foam"; empty for no conditions.
inline std::string conditions_text(const std::vector<stats::Condition>& conditions) {
  std::string out;
  for (const auto& c : conditions) out += (out.empty() ? "" : ", ") + c.factor + " = " + c.level;
  return out;
}

// " at motor = enabled" or "" when the study names no conditions.
inline std::string at_conditions(const std::vector<stats::Condition>& conditions) {
  return conditions.empty() ? "" : " at " + conditions_text(conditions);
}

// "A, B and C".
inline std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// "1 recording", "3 recordings".
inline std::string count_of(std::size_t n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace imutk::report
