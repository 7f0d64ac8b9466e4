#include "imutk/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

namespace imutk {
namespace {

TEST(Parallel, RunsEveryIndexOnceWithWorkerNumbersInRange) {
  for (const std::size_t threads : {0u, 1u, 3u, 64u}) {
    std::vector<std::atomic<int>> runs(1000);
    const std::size_t workers = worker_count(runs.size(), threads);
    std::atomic<bool> worker_in_range{true};
    parallel_for(runs.size(), [&](std::size_t i, std::size_t worker) {
      ++runs[i];
      if (worker >= workers) worker_in_range = false;
    }, threads);
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
    EXPECT_TRUE(worker_in_range);
  }
  EXPECT_EQ(worker_count(3, 8), 3u);
  EXPECT_EQ(worker_count(0, 8), 1u);
  EXPECT_GE(worker_count(100), 1u);
}

// A worker thread's exception used to end the process (std::terminate); it must reach the caller, typed.
TEST(Parallel, AThrowingTaskReachesTheCaller) {
  for (const std::size_t threads : {1u, 4u}) {
    std::atomic<std::size_t> started{0};
    EXPECT_THROW(parallel_for(10000, [&](std::size_t i, std::size_t) {
      ++started;
      if (i == 3) throw std::bad_alloc();
      // Tasks take time, so that other workers cannot run through every index while the thrower is descheduled.
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }, threads), std::bad_alloc);
    if (threads == 1) {
      EXPECT_EQ(started.load(), 4u);  // indices in order, none after the failure
    } else {
      EXPECT_LT(started.load(), 10000u);  // no new index starts after the failure
    }
  }
  EXPECT_THROW(parallel_for(8, [](std::size_t, std::size_t) { throw std::runtime_error("x"); }, 4), std::runtime_error);
  EXPECT_NO_THROW(parallel_for(0, [](std::size_t, std::size_t) { throw std::runtime_error("never"); }));
}

// threads= of the Python binding: a scope's default caps the loops that ask for 0, in its workers too, and ends
// with the scope; an explicit count still wins.
TEST(Parallel, DefaultThreadsCapsTheLoopsOfItsScope) {
  const std::size_t all = worker_count(1000);
  {
    const DefaultThreads one(1);
    EXPECT_EQ(worker_count(1000), 1u);
    EXPECT_EQ(worker_count(1000, 3), 3u);
    std::atomic<std::size_t> highest_worker{0};
    parallel_for(200, [&](std::size_t, std::size_t worker) {
      if (worker > highest_worker) highest_worker = worker;
    });
    EXPECT_EQ(highest_worker.load(), 0u);
    {
      const DefaultThreads two(2);
      std::atomic<std::size_t> nested_default{0};
      parallel_for(4, [&](std::size_t, std::size_t) { nested_default = worker_count(1000); }, 2);
      EXPECT_EQ(nested_default.load(), 2u) << "a worker's own loops inherit the caller's default";
    }
    EXPECT_EQ(worker_count(1000), 1u);
    std::size_t other_thread = 0;
    std::thread([&] { other_thread = worker_count(1000); }).join();
    EXPECT_EQ(other_thread, all) << "the default belongs to the calling thread";
  }
  EXPECT_EQ(worker_count(1000), all);
}

}  // namespace
}  // namespace imutk
