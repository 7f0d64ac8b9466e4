#include "imutk/allan/phase.hpp"

#include <sys/mman.h>

#include <cmath>
#include <cstdlib>
#include <new>

#include "imutk/core/error.hpp"

namespace imutk::allan {
namespace {

// Neumaier's improved Kahan summation: `sum + compensation` carries the exact running total to about 2^-106.
struct CompensatedSum {
  double sum = 0.0;
  double compensation = 0.0;
  void add(double value) {
    const double total = sum + value;
    if (std::abs(sum) >= std::abs(value))
      compensation += (sum - total) + value;
    else
      compensation += (value - total) + sum;
    sum = total;
  }
  [[nodiscard]] double value() const { return sum + compensation; }
};

}  // namespace

// Four independent error-free-transformation (2Sum) accumulators, so that the additions pipeline; the lanes are
// combined by compensated summation. Accurate to a few units of 2^-53 of the sum of magnitudes.
double compensated_mean(std::span<const double> values) {
  if (values.empty()) return 0.0;
  double sums[4] = {};
  double errors[4] = {};
  const std::size_t n = values.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int lane = 0; lane < 4; ++lane) {
      const double v = values[i + lane];
      const double total = sums[lane] + v;
      const double virtual_v = total - sums[lane];
      errors[lane] += (sums[lane] - (total - virtual_v)) + (v - virtual_v);
      sums[lane] = total;
    }
  CompensatedSum total;
  for (int lane = 0; lane < 4; ++lane) {
    total.add(sums[lane]);
    total.add(errors[lane]);
  }
  for (; i < n; ++i) total.add(values[i]);
  return total.value() / static_cast<double>(n);
}

namespace {
void require_rate(double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw UsageError("sample rate must be positive and finite, got " + std::to_string(rate_hz) + " Hz");
}

// phase must hold rate.size() + 1 elements; it may be the rate's own memory (phase == rate.data()): each rate sample
// is read before its slot is written, so the integration in place gives the same bits.
void integrate_into(std::span<const double> rate, double rate_hz, double* phase) {
  require_rate(rate_hz);
  const double mean = compensated_mean(rate);
  const double tau0 = 1.0 / rate_hz;
  double current = 0.0;
  CompensatedSum angle;
  for (std::size_t k = 0; k < rate.size(); ++k) {
    const double value = rate[k];
    phase[k] = current;
    angle.add(value - mean);
    current = angle.value() * tau0;
  }
  phase[rate.size()] = current;
}

template <class Array>
void integrate(std::span<const double> rate, double rate_hz, Array& phase) {
  phase.resize(rate.size() + 1);
  integrate_into(rate, rate_hz, phase.data());
}

}  // namespace

void rate_to_phase(std::span<const double> rate, double rate_hz, std::vector<double>& phase) {
  integrate(rate, rate_hz, phase);
}

void rate_to_phase(std::span<const double> rate, double rate_hz, PhaseArray& phase) { integrate(rate, rate_hz, phase); }

void rate_to_phase(std::span<const double> rate, double rate_hz, std::span<double> phase) {
  if (phase.size() != rate.size() + 1)
    throw UsageError("rate_to_phase: room for " + std::to_string(phase.size()) + " phase samples, " +
                     std::to_string(rate.size() + 1) + " needed");
  integrate_into(rate, rate_hz, phase.data());
}

void rate_to_phase_in_place(std::vector<double>& samples, double rate_hz) {
  require_rate(rate_hz);
  const std::size_t n = samples.size();
  // One copy of the channel where the reader left no room for the one more value; none where it did.
  samples.push_back(0.0);
  integrate_into(std::span<const double>(samples.data(), n), rate_hz, samples.data());
}

void* allocate_large(std::size_t bytes) {
  constexpr std::size_t huge_page = std::size_t{2} << 20;
  if (bytes < huge_page) {
    void* pointer = std::malloc(bytes == 0 ? 1 : bytes);
    if (pointer == nullptr) throw std::bad_alloc();
    return pointer;
  }
  const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
  void* pointer = std::aligned_alloc(huge_page, rounded);
  if (pointer == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  (void)madvise(pointer, rounded, MADV_HUGEPAGE);  // advice only: without it the memory is ordinary pages
#endif
  return pointer;
}

void free_large(void* pointer) noexcept { std::free(pointer); }

std::vector<double> rate_to_phase(std::span<const double> rate, double rate_hz) {
  std::vector<double> phase;
  rate_to_phase(rate, rate_hz, phase);
  return phase;
}

}  // namespace imutk::allan
