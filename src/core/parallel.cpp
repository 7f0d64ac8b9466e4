#include "imutk/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace imutk {
namespace {

thread_local std::size_t default_threads = 0;

}  // namespace

DefaultThreads::DefaultThreads(std::size_t threads) noexcept : previous_(default_threads) { default_threads = threads; }

DefaultThreads::~DefaultThreads() { default_threads = previous_; }

std::size_t worker_count(std::size_t items, std::size_t requested) {
  const std::size_t wanted =
      requested != 0 ? requested : default_threads != 0 ? default_threads : std::thread::hardware_concurrency();
  return std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(items, 1));
}

void parallel_for(std::size_t items, const std::function<void(std::size_t, std::size_t)>& task,
                  std::size_t threads) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const std::size_t inherited = default_threads;  // nested loops in the workers keep the caller's default
  const auto work = [&](std::size_t worker) {
    const DefaultThreads scope(inherited);
    try {
      for (std::size_t i = next++; i < items && !failed.load(std::memory_order_relaxed); i = next++) task(i, worker);
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  const std::size_t workers = worker_count(items, threads);
  {
    std::vector<std::jthread> pool;  // joined when the block ends, also if starting a thread throws
    pool.reserve(workers - 1);
    try {
      for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work, t);
    } catch (...) {
      failed = true;
      throw;
    }
    work(0);
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace imutk
