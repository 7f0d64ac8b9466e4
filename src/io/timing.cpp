#include "imutk/io/timing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "imutk/core/number_format.hpp"
#include "timing_blocks.hpp"

namespace imutk::io {
namespace {

// An order-preserving map of doubles onto unsigned integers (negative numbers reversed, below the positive).
std::uint64_t ordered_bits(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}
double from_ordered_bits(std::uint64_t key) {
  return std::bit_cast<double>((key >> 63) != 0 ? key & ~(std::uint64_t{1} << 63) : ~key);
}

// Calls step(i, before, after) for every step time[i] -> time[i + 1], in order, of a series that `blocks` hands
// out as consecutive spans: blocks(visit) calls visit(span) for each.
template <class Blocks, class Step>
void for_each_step(const Blocks& blocks, Step&& step) {
  std::size_t i = 0;
  double previous = 0.0;
  bool started = false;
  blocks([&](std::span<const double> block) {
    std::size_t k = 0;
    if (!started && !block.empty()) {
      previous = block[0];
      started = true;
      k = 1;
    }
    for (; k < block.size(); ++k) {
      step(i++, previous, block[k]);
      previous = block[k];
    }
  });
}

// The rank-th smallest (0-based) step time_s[i + 1] - time_s[i], by radix selection on 16 bits of ordered_bits
// at a time: four counting passes over the times and no copy of the steps (a 12-hour log has 8.6 M of them).
template <class Blocks>
double step_of_rank(const Blocks& blocks, std::size_t rank) {
  std::vector<std::size_t> counts(std::size_t{1} << 16);
  std::uint64_t prefix = 0;
  for (int level = 0; level < 4; ++level) {
    const int shift = 48 - 16 * level;
    std::fill(counts.begin(), counts.end(), 0);
    for_each_step(blocks, [&](std::size_t, double before, double after) {
      const std::uint64_t key = ordered_bits(after - before);
      if (level == 0 || (key >> (shift + 16)) == prefix) ++counts[(key >> shift) & 0xFFFF];
    });
    std::size_t bucket = 0;
    while (rank >= counts[bucket]) rank -= counts[bucket++];
    prefix = (prefix << 16) | bucket;
  }
  return from_ordered_bits(prefix);
}

// The steps of a steady clock take few distinct values (a tick step, rounded in each binade of the times): when
// there are at most `most` of them, their counts by ordered_bits (the order of step_of_rank), ascending; else
// empty (also at a NaN step).
template <class Blocks>
std::vector<std::pair<std::uint64_t, std::size_t>> distinct_steps(const Blocks& blocks, std::size_t most) {
  std::vector<std::pair<std::uint64_t, std::size_t>> counts;
  bool many = false;
  std::size_t last = 0;  // the entry of the step before: consecutive steps are mostly equal
  for_each_step(blocks, [&](std::size_t, double before, double after) {
    const double step = after - before;
    if (many) return;
    const std::uint64_t key = ordered_bits(step);
    if (!counts.empty() && counts[last].first == key) {
      ++counts[last].second;
      return;
    }
    const auto found = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == key; });
    if (found != counts.end()) {
      ++found->second;
      last = static_cast<std::size_t>(found - counts.begin());
    } else if (counts.size() == most || std::isnan(step)) {
      many = true;
    } else {
      counts.emplace_back(key, 1);
      last = counts.size() - 1;
    }
  });
  if (many) return {};
  std::sort(counts.begin(), counts.end());
  return counts;
}

// The median from distinct_steps' counts: the same order statistics, and the same even-count rule, as
// median_step's passes.
double median_of_counts(const std::vector<std::pair<std::uint64_t, std::size_t>>& counts, std::size_t steps) {
  const auto of_rank = [&](std::size_t rank) {
    for (const auto& [key, count] : counts) {
      if (rank < count) return from_ordered_bits(key);
      rank -= count;
    }
    return from_ordered_bits(counts.back().first);
  };
  const double upper = of_rank(steps / 2);
  if (steps % 2 == 1) return upper;
  std::size_t below = 0;
  double lower = upper;
  bool any_below = false;
  for (const auto& [key, count] : counts) {
    const double step = from_ordered_bits(key);
    if (step < upper) {
      below += count;
      lower = any_below ? std::max(lower, step) : step;
      any_below = true;
    }
  }
  if (below != steps / 2) lower = upper;
  return lower + (upper - lower) / 2;
}

template <class Blocks>
double median_step(const Blocks& blocks, std::size_t steps) {
  // One pass when the clock is steady (the counts fit in the cache); else radix selection, four passes.
  if (const auto counts = distinct_steps(blocks, 256); !counts.empty()) return median_of_counts(counts, steps);
  const double upper = step_of_rank(blocks, steps / 2);
  if (steps % 2 == 1) return upper;
  // Even count: the lower middle is the largest step below `upper` when exactly steps / 2 of them are below it.
  std::size_t below = 0;
  double lower = upper;
  bool any_below = false;
  for_each_step(blocks, [&](std::size_t, double before, double after) {
    const double step = after - before;
    if (step < upper) {
      ++below;
      lower = any_below ? std::max(lower, step) : step;
      any_below = true;
    }
  });
  if (below != steps / 2) lower = upper;
  return lower + (upper - lower) / 2;
}

// Kept whole: one pass gathers every statistic of the report, which share the step and its classification.
template <class Blocks>
TimingReport analyse(const Blocks& blocks, std::size_t n, double first_time) {
  TimingReport report;
  report.has_time = true;
  report.segment_samples = n;
  if (n < 2) return report;

  report.median_step_s = median_step(blocks, n - 1);
  const double median = report.median_step_s;
  const double gap_step = gap_threshold_steps * median;

  bool first_step = true;
  double jitter_sum = 0.0;
  std::size_t regular = 0;
  std::size_t run_start = 0;
  std::size_t best_start = 0, best_length = 0;
  double longest_gap_step = 0.0;
  for_each_step(blocks, [&](std::size_t i, double before, double after) {
    const double step = after - before;
    if (first_step) report.min_step_s = report.max_step_s = step, first_step = false;
    report.min_step_s = std::min(report.min_step_s, step);
    report.max_step_s = std::max(report.max_step_s, step);
    bool broken = false;
    if (!(step > 0.0)) {
      ++report.non_increasing;
      broken = true;
    } else if (median > 0.0 && step > gap_step) {
      ++report.gaps;
      broken = true;
      // Saturated: a step of 1e300 median steps does not fit any integer.
      const double missing = std::round(step / median) - 1.0;
      const Gap gap{i + 1, before - first_time, step - median,
                    missing < 1e18 ? static_cast<std::size_t>(missing) : std::size_t{1000000000000000000}};
      report.gap_list.push_back(gap);
      report.total_gap_s += gap.length_s;
      if (step > longest_gap_step) {
        longest_gap_step = step;
        report.longest_gap_samples = gap.missing_samples;
        report.longest_gap_s = gap.length_s;
      }
    } else {
      jitter_sum += (step - median) * (step - median);
      ++regular;
    }
    if (broken) {
      if (i + 1 - run_start > best_length) best_start = run_start, best_length = i + 1 - run_start;
      run_start = i + 1;
    }
  });
  if (n - run_start > best_length) best_start = run_start, best_length = n - run_start;
  report.jitter_rms_s = regular > 0 ? std::sqrt(jitter_sum / static_cast<double>(regular)) : 0.0;
  report.segment_first_sample = best_start;
  report.segment_samples = best_length;
  return report;
}

// The first step for which broken(step) holds, or n when none does.
template <class Blocks, class Broken>
std::size_t first_step_where(const Blocks& blocks, std::size_t n, Broken&& broken) {
  std::size_t found = n;
  for_each_step(blocks, [&](std::size_t i, double before, double after) {
    if (found == n && broken(after - before)) found = i;
  });
  return found;
}

auto span_blocks(std::span<const double> time_s) {
  return [time_s](const auto& visit) { visit(time_s); };
}

auto column_blocks(const detail::TimeColumn& column) {
  return [&column](const auto& visit) { column.for_each_block(visit); };
}

}  // namespace

TimingReport analyse_timing(std::span<const double> time_s) {
  return analyse(span_blocks(time_s), time_s.size(), time_s.empty() ? 0.0 : time_s[0]);
}

std::size_t first_break(std::span<const double> time_s, double median_step_s) {
  const double gap_step = gap_threshold_steps * median_step_s;
  return first_step_where(span_blocks(time_s), time_s.size(),
                          [&](double step) { return !(step > 0.0) || (median_step_s > 0.0 && step > gap_step); });
}

std::string describe_gaps(const TimingReport& timing, std::size_t listed) {
  if (timing.gaps == 0) return "no gaps";
  double missing = 0.0;
  for (const Gap& gap : timing.gap_list) missing += static_cast<double>(gap.missing_samples);
  std::string out = std::to_string(timing.gaps) + (timing.gaps == 1 ? " gap, " : " gaps, ") +
                    format_number(timing.total_gap_s) + " s in all (" + format_number(missing) +
                    " missing samples), the longest " + format_number(timing.longest_gap_s) + " s; after";
  for (std::size_t i = 0; i < timing.gap_list.size() && i < listed; ++i)
    out += (i == 0 ? " " : ", ") + format_number(timing.gap_list[i].at_s) + " s (" +
           format_number(timing.gap_list[i].length_s) + " s)";
  if (timing.gap_list.size() > listed) out += ", ...";
  return out;
}

std::size_t first_non_increasing(std::span<const double> time_s) {
  return first_step_where(span_blocks(time_s), time_s.size(), [](double step) { return !(step > 0.0); });
}

namespace detail {

TimingReport analyse_timing(const TimeColumn& time) {
  return analyse(column_blocks(time), time.size(), time.empty() ? 0.0 : time.at(0));
}

std::size_t first_break(const TimeColumn& time, double median_step_s) {
  const double gap_step = gap_threshold_steps * median_step_s;
  return first_step_where(column_blocks(time), time.size(),
                          [&](double step) { return !(step > 0.0) || (median_step_s > 0.0 && step > gap_step); });
}

std::size_t first_non_increasing(const TimeColumn& time) {
  return first_step_where(column_blocks(time), time.size(), [](double step) { return !(step > 0.0); });
}

}  // namespace detail

}  // namespace imutk::io
