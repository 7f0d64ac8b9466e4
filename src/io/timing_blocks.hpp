#pragma once
// The timing analysis of imutk/io/timing.hpp for a time column kept compact (time_column.hpp): the same results
// as for its doubles, read block by block without expanding the column.
#include <cstddef>

#include "imutk/io/log.hpp"
#include "time_column.hpp"

namespace imutk::io::detail {

[[nodiscard]] TimingReport analyse_timing(const TimeColumn& time);
[[nodiscard]] std::size_t first_break(const TimeColumn& time, double median_step_s);
[[nodiscard]] std::size_t first_non_increasing(const TimeColumn& time);

}  // namespace imutk::io::detail
