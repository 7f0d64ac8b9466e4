#pragma once
// The balance metric a placement is ranked by, over a set of Monte Carlo runs: first the share of runs that stayed
// up for the whole run; between equal shares the lower RMS tilt of the runs that stayed up, or, when none did, the
// longer mean time to fall. Shared by the recommendation on measured placements (balance_recommendation.hpp) and the
// placement map (placement_map.hpp), so both rank by the same rule.
#include <cstddef>
#include <vector>

#include "imutk/sim/monte_carlo.hpp"

namespace imutk::sim {

struct BalanceScore {
  std::size_t stayed_up = 0, runs = 0;
  double rms_tilt_up_deg = 0.0;     // mean over the runs that stayed up (0 when none)
  double mean_time_to_fall = 0.0;   // s, mean over the runs that fell (0 when none)
};

// The score of `outcomes` over the runs `indices` (repeats allowed: a bootstrap resample).
[[nodiscard]] BalanceScore balance_score(const std::vector<RunOutcome>& outcomes,
                                         const std::vector<std::size_t>& indices);

// a outranks b (both over the same number of runs).
[[nodiscard]] bool outranks(const BalanceScore& a, const BalanceScore& b);

}  // namespace imutk::sim
