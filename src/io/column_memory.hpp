#pragma once
// Room for a long column of samples, and the pages under the reader's buffers. Fresh pages cost more than their
// zeroing in this project's VM (a PVM guest, README Benchmarks): a 4 KiB page costs about 10 µs at its first
// write when it faults (5-6 µs when populated by the kernel first, the rest being the host's mapping of it), so
// filling 415 MiB of ordinary pages takes 1.1-1.7 s. Large reservations therefore ask for transparent huge pages:
// one fault per 2 MiB, 0.02-0.03 s for 415 MiB when the host still backs the memory, 0.3-0.8 s when the guest
// had reported those free 2 MiB blocks to the host (after about 2 s free), which nothing in the process controls.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace imutk::io::detail {

// Backs the pages holding [begin, end) with writable memory now, in one call (MADV_POPULATE_WRITE, Linux 5.14;
// contents kept) instead of one fault per page at the first write; for buffers too small for huge pages. Without
// it (an older kernel) the pages fault in as they are written.
inline void populate(const void* begin, const void* end) {
#ifdef MADV_POPULATE_WRITE
  static const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(begin) / page * page;
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(end) + page - 1) / page * page;
  if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#else
  (void)begin;
  (void)end;
#endif
}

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
    // The pages before the first 2 MiB boundary cannot be a huge page (the allocator's header shares the first
    // one): populated at once rather than faulted one by one (up to 512 faults per column).
    populate(grown.data(), reinterpret_cast<const void*>(first));
  }
  grown.insert(grown.end(), column.begin(), column.end());
  column.swap(grown);
}

// `rows` appended to `column`, which grows by half again when its reservation (an estimate) is short.
inline void append_to_column(std::vector<double>& column, std::span<const double> rows) {
  const std::size_t needed = column.size() + rows.size();
  if (needed > column.capacity()) reserve_column(column, std::max(needed, column.capacity() + column.capacity() / 2));
  column.insert(column.end(), rows.begin(), rows.end());
}

}  // namespace imutk::io::detail
