#include "imutk/sim/balance_score.hpp"

namespace imutk::sim {

BalanceScore balance_score(const std::vector<RunOutcome>& outcomes, const std::vector<std::size_t>& indices) {
  BalanceScore s;
  s.runs = indices.size();
  double rms = 0.0, fall = 0.0;
  for (const std::size_t i : indices) {
    const RunOutcome& run = outcomes[i];
    if (run.stayed_up) {
      ++s.stayed_up;
      rms += run.rms_angle_deg;
    } else {
      fall += run.time_to_fall;
    }
  }
  if (s.stayed_up > 0) s.rms_tilt_up_deg = rms / static_cast<double>(s.stayed_up);
  if (s.stayed_up < s.runs) s.mean_time_to_fall = fall / static_cast<double>(s.runs - s.stayed_up);
  return s;
}

bool outranks(const BalanceScore& a, const BalanceScore& b) {
  if (a.stayed_up != b.stayed_up) return a.stayed_up > b.stayed_up;
  if (a.stayed_up > 0) return a.rms_tilt_up_deg < b.rms_tilt_up_deg;
  return a.mean_time_to_fall > b.mean_time_to_fall;
}

}  // namespace imutk::sim
