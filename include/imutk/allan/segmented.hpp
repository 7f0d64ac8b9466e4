#pragma once
// The Allan family on a log with gaps: the continuous segments between the gaps are one record, and no difference
// or average straddles a gap.
//  - Deviation: each estimator's per-segment sums are pooled. Every estimator of SP 1065 is (sum of squared
//    differences) / (normalisation x n), so the pooled variance is sum_s n_s var_s / sum_s n_s with n = sum_s n_s,
//    the terms actually used; a segment too short for the factor adds none. TOTDEV reflects each segment at its own
//    two ends (SP 1065 eq. 25 per segment), then pools the same way.
//  - edf: the segments' estimates are taken as independent chi-squared variables with the Greenhall-Riley (TOTDEV:
//    SP 1065) edf nu_s of their own length; their n-weighted mean has Satterthwaite's edf
//    nu = 1 / sum_s (w_s^2 / nu_s), w_s = n_s / n (F. E. Satterthwaite, "An approximate distribution of estimates
//    of variance components", Biometrics Bulletin 2, 1946). Independence holds for white PM and white FM and for
//    the difference of random-walk FM over disjoint windows; for flicker noise the segments are positively
//    correlated and nu is somewhat too large.
//  - noise identification: on the longest segment (the lag-1 and B1 methods need a contiguous series), with the
//    switch-over and the monotone ceiling counted by its own averages.
// One segment gives exactly compute_from_phase's curve (the same code path is used).
#include <cstddef>
#include <span>
#include <vector>

#include "imutk/allan/deviation.hpp"
#include "imutk/allan/phase.hpp"
#include "imutk/core/progress.hpp"

namespace imutk::allan {

// `segments`: the phase samples of each continuous segment (rate data: each integrated on its own, phase.hpp).
// Throws as compute_from_phase; InputError when even the longest segment is too short for the deviation.
AllanCurve compute_segmented(std::span<const std::span<const double>> segments, double rate_hz, DataType type,
                             Deviation deviation, std::span<const long> averaging_factors,
                             const DeviationOptions& options = {}, const ProgressCallback& progress = {});

// The same on the samples themselves (rate or angle) with the gaps given as in batch.hpp's ChannelInput::breaks;
// no breaks: exactly compute().
AllanCurve compute_segmented(std::span<const double> data, std::span<const std::size_t> breaks, double rate_hz,
                             DataType type, Deviation deviation, std::span<const long> averaging_factors,
                             const DeviationOptions& options = {});

// The phase of each continuous segment of `samples` between `breaks`: rate segments integrated one by one into
// `storage` (resized to samples + segments), angle segments in place. UsageError unless the breaks ascend strictly
// inside (0, samples).
[[nodiscard]] std::vector<std::span<const double>> segment_phases(std::span<const double> samples,
                                                                  std::span<const std::size_t> breaks, double rate_hz,
                                                                  DataType type, PhaseArray& storage);

// The length in samples of the longest segment between `breaks`.
[[nodiscard]] std::size_t longest_segment(std::size_t samples, std::span<const std::size_t> breaks);

}  // namespace imutk::allan
