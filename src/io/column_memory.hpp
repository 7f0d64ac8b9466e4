#pragma once
// Room for a long column of samples. Page faults dominate filling hundreds of MiB of fresh memory (several µs
// each in this VM), so large reservations ask the kernel for transparent huge pages: one fault per 2 MiB.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace imutk::io::detail {

// column.capacity() >= values afterwards; the contents are kept (copied only after the advice, so that the copy
// faults in huge pages too).
inline void reserve_column(std::vector<double>& column, std::size_t values) {
  if (values <= column.capacity()) return;
  std::vector<double> grown;
  grown.reserve(values);
  constexpr std::size_t huge = std::size_t{2} << 20;
  const std::size_t bytes = grown.capacity() * sizeof(double);
  if (bytes >= 4 * huge) {
    const auto begin = reinterpret_cast<std::uintptr_t>(grown.data());
    const std::uintptr_t first = (begin + huge - 1) / huge * huge;
    const std::uintptr_t last = (begin + bytes) / huge * huge;
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  grown.insert(grown.end(), column.begin(), column.end());
  column.swap(grown);
}

}  // namespace imutk::io::detail
