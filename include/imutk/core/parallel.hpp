#pragma once
// The one place that starts worker threads: a data-parallel loop over independent tasks. Every parallel loop of the
// library (text reading, CSV writing, the MCAP reader's chunk pipeline, Allan batches, synthetic channels, Monte
// Carlo runs) goes through it, so that thread counts mean the same everywhere and a task's exception
// (std::bad_alloc included) reaches the caller instead of terminating the process from a worker thread.
#include <cstddef>
#include <functional>

namespace imutk {

// Workers for `items` tasks: `requested` (0: the calling thread's default, below), at least 1, at most `items`.
[[nodiscard]] std::size_t worker_count(std::size_t items, std::size_t requested = 0);

// While it lives, the worker count of the loops that ask for 0 (every reader's and the library's own defaults)
// started from the calling thread and from their workers: a caller that is itself one of many parallel tasks (a
// Python thread, a Dask task; the Python binding's threads=) caps the library to its share, as OpenMP's per-thread
// nthreads-var does. 0: std::thread::hardware_concurrency(). Scopes nest; the previous default is restored.
class DefaultThreads {
 public:
  explicit DefaultThreads(std::size_t threads) noexcept;
  ~DefaultThreads();
  DefaultThreads(const DefaultThreads&) = delete;
  DefaultThreads& operator=(const DefaultThreads&) = delete;

 private:
  std::size_t previous_;
};

// Runs task(index, worker) for every index < items on worker_count(items, threads) threads, the calling thread
// being worker 0; worker numbers let tasks reuse per-worker buffers. Indices are handed out in increasing order.
// After the first exception no new index starts; it is rethrown here once every worker has stopped.
void parallel_for(std::size_t items, const std::function<void(std::size_t index, std::size_t worker)>& task,
                  std::size_t threads = 0);

}  // namespace imutk
