#pragma once
// Percentile bootstrap over recordings (the real replicates): resample whole recordings with replacement.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <vector>

#include "imutk/stats/pooled.hpp"

namespace imutk::stats {

struct BootstrapOptions {
  std::size_t resamples = 4000;
  std::uint64_t seed = 20150601;  // fixed, so a report is reproducible
  double confidence = 0.95;
};

// Uniform index in [0, n) by rejection sampling: mt19937_64's sequence is fixed by the standard, so resampling is
// reproducible on every platform (std::uniform_int_distribution is not).
std::size_t resample_index(std::mt19937_64& engine, std::size_t n);

// Percentile interval of `statistic` over resamples of the indices 0..count-1 drawn with replacement.
// Deterministic for a seed on every platform (mt19937_64 with rejection sampling, not std distributions).
// Throws UsageError for count < 2, zero resamples or a confidence outside (0, 1).
Interval bootstrap_interval(std::size_t count,
                            const std::function<double(std::span<const std::size_t> indices)>& statistic,
                            const BootstrapOptions& options = {});

}  // namespace imutk::stats
