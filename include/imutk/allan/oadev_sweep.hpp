#pragma once
// The overlapping Allan variance at many averaging factors in one sweep over the phase, in cache-sized blocks, with
// (for rate data) the sums the lag-1 noise identification needs at each factor gathered in the same sweep: the
// phase array comes from memory about once for the deviations and the noise types together, instead of once per
// tau for the deviations and twice more per tau for the noise identification (issue 25).
#include <cstddef>
#include <span>
#include <vector>

#include "imutk/allan/estimators.hpp"

namespace imutk::allan {

// Sums over the series z_k = x[(k+1)m] - x[km], k = 0 .. n-1 (the m-sample phase differences: m-averages of the
// rate times tau), with u_k = 2k/(n-1) - 1: sum u^q (q = 0..4), sum z u^q (q = 0..2), sum z^2 and
// sum_{k>=1} z_{k-1} z_k; z_0 and z_{n-1}. What the lag-1 method's least-squares trend and its order-0 moments are
// made of (allan/noise_id.hpp); n = 0 where the sweep did not gather them.
struct Lag1Sums {
  double u[5] = {};
  double z[3] = {};
  double squares = 0.0;
  double lag1 = 0.0;
  double first = 0.0;
  double last = 0.0;
  std::size_t n = 0;
};

struct OadevSweep {
  std::vector<VarianceAtTau> variances;  // as estimators.hpp's oadev_kernel: n = 0 outside 1 .. (N-1)/2
  std::vector<Lag1Sums> lag1;            // with_lag1: one per factor (n = 0 where not gathered); else empty
};

// factors ascending. with_lag1: gathers Lag1Sums at the factors below the block length (8192) that leave at least
// `min_intervals` intervals; the larger factors' series are short enough to be read where they are needed.
[[nodiscard]] OadevSweep oadev_sweep(std::span<const double> x, std::span<const long> factors, double tau0,
                                     bool with_lag1, long min_intervals = 0);

}  // namespace imutk::allan
