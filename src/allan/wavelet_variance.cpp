#include "imutk/allan/wavelet_variance.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

constexpr int grid_points_per_octave = 1024;
constexpr int grid_octaves_below_longest = 6;  // the grid starts this many octaves below 1/(2 m) of the last level
constexpr double chi2_1_median = 0.454936423119572;  // of chi^2 with 1 degree of freedom

std::vector<double> centred_cumulative_sum(std::span<const double> samples) {
  double mean = 0.0;
  for (double x : samples) mean += x;
  mean /= static_cast<double>(samples.size());
  std::vector<double> c(samples.size() + 1, 0.0);
  for (std::size_t i = 0; i < samples.size(); ++i) c[i + 1] = c[i] + (samples[i] - mean);
  return c;
}

// A level's coefficient count and sum of 4 m^2 W^2 over the segments (robust: the median-type estimate times the
// count, in the same units; `squares` is its buffer).
std::pair<long, double> level_sum(const std::vector<double>& c, const std::vector<std::pair<long, long>>& segments,
                                  long m, bool robust, std::vector<double>& squares) {
  const long width = 2 * m;
  long count = 0;
  double sum = 0.0;
  squares.clear();
  for (const std::pair<long, long>& segment : segments) {
    const long first = segment.first, last = segment.second;  // not a structured binding: clang-14's OpenMP refuses one
    if (last - first < width) continue;
    count += last - first - width + 1;
    if (robust) {
      for (long e = first + width; e <= last; ++e) {
        const double w = c[static_cast<std::size_t>(e)] - 2.0 * c[static_cast<std::size_t>(e - m)] +
                         c[static_cast<std::size_t>(e - width)];
        squares.push_back(w * w);
      }
      continue;
    }
#pragma omp simd reduction(+ : sum)
    for (long e = first + width; e <= last; ++e) {
      const double w = c[static_cast<std::size_t>(e)] - 2.0 * c[static_cast<std::size_t>(e - m)] +
                       c[static_cast<std::size_t>(e - width)];
      sum += w * w;
    }
  }
  if (robust && !squares.empty()) {
    const auto middle = squares.begin() + static_cast<std::ptrdiff_t>(squares.size() / 2);
    std::nth_element(squares.begin(), middle, squares.end());
    sum = *middle / chi2_1_median * static_cast<double>(count);
  }
  return {count, sum};
}

}  // namespace

WaveletVariance haar_wavelet_variance(std::span<const double> samples, double rate_hz,
                                      const WaveletVarianceOptions& options, std::span<const std::size_t> breaks) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw UsageError("wavelet variance: the rate must be positive");
  if (!(options.confidence > 0.0 && options.confidence < 1.0))
    throw UsageError("wavelet variance: the confidence must lie in (0, 1)");
  if (samples.size() < 8) throw InputError("wavelet variance: needs at least 8 samples, got " + std::to_string(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!std::isfinite(samples[i])) throw InputError("wavelet variance: sample " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < breaks.size(); ++i)
    if (breaks[i] == 0 || breaks[i] >= samples.size() || (i > 0 && breaks[i] <= breaks[i - 1]))
      throw UsageError("wavelet variance: the gaps must ascend strictly inside the samples");
  const long n = static_cast<long>(samples.size());
  // A coefficient's window holds a difference of sums, so one cumulative sum serves every segment.
  const std::vector<double> c = centred_cumulative_sum(samples);
  std::vector<std::pair<long, long>> segments;  // [begin, end) between the gaps
  long begin = 0;
  for (std::size_t b : breaks) {
    segments.emplace_back(begin, static_cast<long>(b));
    begin = static_cast<long>(b);
  }
  segments.emplace_back(begin, n);
  WaveletVariance out;
  out.tau0 = 1.0 / rate_hz;
  out.samples = n;
  out.robust = options.robust;
  const long per_width = std::max(1L, options.min_coefficients_per_width);
  std::vector<double> squares;
  for (int j = 1;; ++j) {
    const long m = 1L << (j - 1), width = 2 * m;
    const auto [count, sum] = level_sum(c, segments, m, options.robust, squares);
    if (count < per_width * width) break;
    WaveletLevel level;
    level.level = j;
    level.width = width;
    level.tau = static_cast<double>(m) * out.tau0;
    level.coefficients = count;
    level.variance = sum / (4.0 * static_cast<double>(m) * static_cast<double>(m) * static_cast<double>(count));
    level.edf = std::max(
        static_cast<double>(count) / static_cast<double>(width) * (options.robust ? robust_efficiency : 1.0), 1.0);
    const boost::math::chi_squared_distribution<double> chi2(level.edf);
    const double alpha = 1.0 - options.confidence;
    level.lo = level.edf * level.variance / boost::math::quantile(chi2, 1.0 - alpha / 2.0);
    level.hi = level.edf * level.variance / boost::math::quantile(chi2, alpha / 2.0);
    out.levels.push_back(level);
  }
  if (out.levels.empty())
    throw InputError("wavelet variance: no segment between the gaps holds the 2 x 2 samples of the first level");
  return out;
}

double haar_squared_gain(long m, double f) {
  const double s = std::sin(std::numbers::pi * f * static_cast<double>(m));
  const double d = static_cast<double>(m) * std::sin(std::numbers::pi * f);
  return s * s * s * s / (d * d);
}

std::vector<double> gaussian_covariance(const WaveletVariance& wv, const std::function<double(double)>& spectrum) {
  const std::size_t levels = wv.levels.size();
  std::vector<double> out(levels * levels, 0.0);
  if (levels == 0) return out;
  const int octaves = wv.levels.back().level + grid_octaves_below_longest;
  const std::size_t points = static_cast<std::size_t>(octaves) * grid_points_per_octave;
  const double f_low = 0.5 * std::exp2(-octaves);
  // gain[j * points + i] = |H_j(f_i)|^2 S(f_i) sqrt(w_i): the covariance is then a sum of products of rows.
  std::vector<double> row(levels * points);
  double previous_edge = 0.0;  // the first cell reaches down to 0, where every integrand is finite
  for (std::size_t i = 0; i < points; ++i) {
    const double edge = f_low * std::exp2(static_cast<double>(i + 1) / grid_points_per_octave);
    const double f = f_low * std::exp2((static_cast<double>(i) + 0.5) / grid_points_per_octave);
    const double weight = std::sqrt(2.0 * (edge - previous_edge));  // 2: the negative frequencies
    previous_edge = edge;
    const double s = spectrum(f) * weight;
    for (std::size_t j = 0; j < levels; ++j)
      row[j * points + i] = haar_squared_gain(wv.levels[j].width / 2, f) * s;
  }
  for (std::size_t j = 0; j < levels; ++j)
    for (std::size_t k = j; k < levels; ++k) {
      const double* a = &row[j * points];
      const double* b = &row[k * points];
      double sum = 0.0;
#pragma omp simd reduction(+ : sum)
      for (std::size_t i = 0; i < points; ++i) sum += a[i] * b[i];
      const double m = static_cast<double>(std::max(wv.levels[j].coefficients, wv.levels[k].coefficients));
      out[j * levels + k] = out[k * levels + j] = 2.0 * sum / m / (wv.robust ? robust_efficiency : 1.0);
    }
  return out;
}

}  // namespace imutk::allan
