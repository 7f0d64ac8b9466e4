#pragma once
// Rate (frequency-type) samples to angle (phase-type) samples: x[0] = 0, x[k+1] = x[k] + (y[k] - mean(y)) / rate.
// Removing the mean first keeps the cumulative sum small, so a large constant offset (an accelerometer axis at
// 9.81 m/s^2) costs no precision; the sums are compensated (Neumaier), so rounding does not grow with the length.
// The deviations are unchanged by the mean removal: every estimator differences the phase at least twice.
#include <cstddef>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace imutk::allan {

// Memory for arrays of millions of samples: blocks of 2 MiB or more are 2 MiB-aligned and advised as transparent
// huge pages (Linux madvise), which makes first touch of a 69 MB phase array ~30x cheaper where page faults are
// expensive (virtual machines); resize() leaves elements uninitialised instead of zero-filling them first.
void* allocate_large(std::size_t bytes);
void free_large(void* pointer) noexcept;

template <class T>
struct LargeArrayAllocator {
  using value_type = T;
  LargeArrayAllocator() = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}  // NOLINT: rebinding converts implicitly
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_large(n * sizeof(T))); }
  void deallocate(T* pointer, std::size_t) noexcept { free_large(pointer); }
  template <class U>
  void construct(U* pointer) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(pointer)) U;
  }
  template <class U, class... Args>
  void construct(U* pointer, Args&&... args) {
    ::new (static_cast<void*>(pointer)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const LargeArrayAllocator<U>&) const noexcept { return true; }
};

using PhaseArray = std::vector<double, LargeArrayAllocator<double>>;

// Writes rate.size() + 1 phase samples into `phase` (resized; its capacity is reused across calls).
// Throws UsageError when rate_hz is not positive and finite.
void rate_to_phase(std::span<const double> rate, double rate_hz, std::vector<double>& phase);
void rate_to_phase(std::span<const double> rate, double rate_hz, PhaseArray& phase);
[[nodiscard]] std::vector<double> rate_to_phase(std::span<const double> rate, double rate_hz);
// Into room already made: phase.size() must be rate.size() + 1 (UsageError otherwise). A log with gaps integrates
// each continuous segment into its own part of one array (allan/segmented.hpp).
void rate_to_phase(std::span<const double> rate, double rate_hz, std::span<double> phase);

// The same in the samples' own memory, for a caller that needs them no more: `samples` becomes the phase
// (samples.size() + 1 values, bit for bit rate_to_phase's). No copy where its capacity exceeds its size (the text
// readers reserve from an estimate of the rows), one otherwise. Throws as rate_to_phase, before changing anything.
void rate_to_phase_in_place(std::vector<double>& samples, double rate_hz);

// Mean of the samples by compensated summation.
[[nodiscard]] double compensated_mean(std::span<const double> values);

}  // namespace imutk::allan
