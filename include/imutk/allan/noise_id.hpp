#pragma once
// Power-law noise identification at each tau, as Stable32 does it (NoiseIdRule::stable32) or with alpha kept from
// rising with tau (NoiseIdRule::monotone, deviation.hpp): lag-1 autocorrelation (W. J. Riley and C. A. Greenhall,
// "Power law noise identification using the lag 1 autocorrelation", 18th EFTF, 2004) where enough averages remain,
// the B1 bias ratio (Barnes 1969; D. A. Howe 2000) with the R(n) = Mod var / Allan var ratio for the phase-noise
// types where fewer remain, and the previous tau's alpha below that (the switch-over below).
// alpha is the exponent of the rate (frequency) spectrum S_y(f) ~ f^alpha: +2 white PM (quantization), +1 flicker
// PM, 0 white FM (angle random walk), -1 flicker FM (bias instability), -2 random-walk FM (rate random walk).
#include <cstddef>
#include <optional>
#include <span>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/oadev_sweep.hpp"

namespace imutk::allan {

enum class NoiseMethod {
  lag1_autocorrelation,  // enough averages for the lag-1 method
  b1_ratio,              // B1 ratio (with R(n) between white and flicker PM)
  carried,               // too few averages for either: the alpha of the previous (shorter) tau is kept; or, under
                         // NoiseIdRule::monotone, the last reliable alpha where a reading rose above it
  white_fm_default,      // too few averages at the first tau: white FM
};

struct NoiseIdentification {
  int alpha = 0;
  NoiseMethod method = NoiseMethod::white_fm_default;
  double p = 0.0;  // lag-1: the non-integer estimate -2(delta + d) (+2 for phase data); otherwise = alpha
};

// The number of non-overlapping averages floor((N-1)/m) at factor m on N phase samples, which the switch-over
// between the methods and the monotone rule's ceiling go by.
[[nodiscard]] inline long non_overlapping_averages(std::size_t phase_samples, long m) noexcept {
  return static_cast<long>((phase_samples - 1) / static_cast<std::size_t>(m));
}

// The switch-over between the methods, by the number of non-overlapping averages floor((N-1)/m). These are
// Stable32 1.60's, established on its PHASE.DAT tables (every Alpha of the 10 reference tables is reproduced):
// the lag-1 method from 30 averages; B1 from 10 averages for the non-overlapping ADEV and HDEV and from 8 for the
// overlapping, modified and total deviations; below that the previous tau's alpha is carried.
inline constexpr long lag1_min_averages = 30;
inline constexpr long b1_min_averages_non_overlapping = 10;
inline constexpr long b1_min_averages = 8;
// Below this many averages NoiseIdRule::monotone keeps alpha from rising above the alpha of the last tau with at
// least this many (the last reliable reading; not the previous tau's, so that a dense tau grid does not ratchet
// alpha down through a chain of noisy readings). The lag-1 estimate r1 has a standard error of about
// 1/sqrt(averages); a misread needs an error of about 0.25 in delta = r1 / (1 + r1): a 2.5 sigma event at 100
// averages (measured: white FM read as phase noise 3 % of the time there, 7.5 % at 64, 20 % at 32). Above it the
// data speak: a sensor's low-pass filter makes alpha rise legitimately at short taus (correlated samples read as
// random walk, then white FM).
inline constexpr long monotone_below_averages = 100;

// Lag-1 autocorrelation identification (Riley and Greenhall 2004) on the series at factor m (phase data: every
// m-th phase sample, quadratic fit removed; rate data: non-overlapping m-averages, linear fit removed),
// differencing up to d_max times (2 for the Allan family and TOTDEV, 3 for Hadamard). `phase` is the phase of the
// data in either case; `type` says which series the method looks at. Two passes over the series, no copy.
[[nodiscard]] NoiseIdentification lag1_noise_id(std::span<const double> phase, long m, DataType type, int d_max);
// The same for rate data from the sums of its series that allan/oadev_sweep.hpp gathered (sums.n must be the
// series' length on `phase`): no pass of its own for the trend, and none for the order-0 moments unless the trend
// dominates the series; the higher orders read the phase as above.
[[nodiscard]] NoiseIdentification lag1_noise_id(const Lag1Sums& sums, std::span<const double> phase, long m, int d_max);

// B1-ratio identification at factor m: B1 = sample variance / non-overlapping Allan variance of the averages
// y_k = (x[(k+1)m] - x[km]) / tau, compared with its expectation B1(n, mu) at n = `n` (Stable32 takes the
// estimator's term count, far above the number of averages for the overlapping estimators; Barnes' statistic is
// at the number of averages). When B1 points at phase noise, R(n) = Mod var / Allan var (overlapping, computed
// here) separates white (+2) from flicker (+1) PM. Candidates alpha from +2 down to min_alpha.
[[nodiscard]] NoiseIdentification b1_noise_id(std::span<const double> phase, long m, long n, int min_alpha);

// The noise type identified for `deviation` at averaging factor m on N phase samples (`type`: the original data's
// type), with the switch-over above; `terms` is the estimator's n at m and previous_alpha the alpha identified at the
// previous tau of the same curve (none at the first). alpha is clamped to the range where the edf exists.
// NoiseIdRule::monotone: B1 at the number of averages, and below monotone_below_averages no result (lag-1, B1 or
// carried) above reliable_alpha, the alpha identified at the last tau with at least that many averages (none: no
// ceiling). NoiseIdRule::stable32 ignores reliable_alpha. `sums` (rate data; n = 0 or null: none): the lag-1
// series' sums gathered by allan/oadev_sweep.hpp at m, used where the lag-1 method applies.
[[nodiscard]] NoiseIdentification identify_noise(std::span<const double> phase, DataType type, Deviation deviation,
                                                 long m, long terms, std::optional<int> previous_alpha,
                                                 NoiseIdRule rule, std::optional<int> reliable_alpha,
                                                 const Lag1Sums* sums = nullptr);

}  // namespace imutk::allan
