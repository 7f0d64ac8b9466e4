#pragma once
// Sampling analysis of a time column: median step, jitter, gaps and non-increasing steps, and the longest
// continuous segment. The readers use it; synthetic-log and replay code can check their own timing with it.
#include <cstddef>
#include <span>
#include <string>

#include "imutk/io/log.hpp"

namespace imutk::io {

// A gap is a step longer than this many median steps.
inline constexpr double gap_threshold_steps = 1.5;

// The sample rates the deviations compute with without overflow or underflow; readers refuse others.
inline constexpr double min_rate_hz = 1e-9;
inline constexpr double max_rate_hz = 1e12;

// Analyses times in seconds (any origin). Fewer than two samples give has_time = true and zero steps.
// segment_first_sample/segment_samples are set to the longest run free of gaps and non-increasing steps; gap_list
// holds every gap.
[[nodiscard]] TimingReport analyse_timing(std::span<const double> time_s);

// The index of the first step (time_s[i] -> time_s[i + 1]) that is a gap or not increasing, or time_s.size()
// when there is none; median_step_s as given by analyse_timing.
[[nodiscard]] std::size_t first_break(std::span<const double> time_s, double median_step_s);

// The gaps in words, for tables and notes: "8 gaps, 1.23 s in all (123 missing samples), the longest 0.5 s; after
// 1 s (0.1 s), 2.5 s (0.05 s), ..." listing the first `listed` by where they are; "no gaps" when there are none.
[[nodiscard]] std::string describe_gaps(const TimingReport& timing, std::size_t listed = 10);

// The index of the first step that does not increase, or time_s.size() when every step does.
[[nodiscard]] std::size_t first_non_increasing(std::span<const double> time_s);

}  // namespace imutk::io
