#include "imutk/stats/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "imutk/core/error.hpp"
#include "imutk/core/quantile.hpp"

namespace imutk::stats {
std::size_t resample_index(std::mt19937_64& engine, std::size_t n) {
  const std::uint64_t range = n;
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t draw = 0;
  do draw = engine();
  while (draw >= limit);
  return static_cast<std::size_t>(draw % range);
}

Interval bootstrap_interval(std::size_t count,
                            const std::function<double(std::span<const std::size_t> indices)>& statistic,
                            const BootstrapOptions& options) {
  if (count < 2) throw UsageError("bootstrap: at least two replicates are needed");
  if (options.resamples == 0) throw UsageError("bootstrap: zero resamples");
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) throw UsageError("confidence must be in (0, 1)");
  std::mt19937_64 engine(options.seed);
  std::vector<std::size_t> indices(count);
  std::vector<double> values;
  values.reserve(options.resamples);
  for (std::size_t b = 0; b < options.resamples; ++b) {
    for (auto& index : indices) index = resample_index(engine, count);
    values.push_back(statistic(indices));
  }
  std::sort(values.begin(), values.end());
  const double alpha = 1.0 - options.confidence;
  return {quantile_sorted(values, alpha / 2.0), quantile_sorted(values, 1.0 - alpha / 2.0)};
}

}  // namespace imutk::stats
