// ThreadPool: every index runs exactly once, exceptions reach the caller, the pool is reusable.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "identification/thread_pool.h"

namespace femdem::identification {
namespace {

TEST(ThreadPool, RunsEveryIndexOnceForAnyThreadCount) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int round = 0; round < 50; ++round) {  // reuse: one job after another
      const int n = 1 + round * 3;
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      pool.parallel_for(n, [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); });
      for (int i = 0; i < n; ++i) ASSERT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << "threads " << threads;
    }
  }
}

TEST(ThreadPool, ZeroThreadsMeansHardwareConcurrency) {
  ThreadPool pool(0);
  EXPECT_GE(pool.size(), 1);
}

TEST(ThreadPool, RethrowsTheExceptionAfterAllTasksFinished) {
  ThreadPool pool(2);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.parallel_for(20,
                                 [&](int i) {
                                   done.fetch_add(1);
                                   if (i == 7) throw std::runtime_error("task 7");
                                 }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 20);  // the other tasks still ran
  int sum = 0;                 // and the pool still works
  std::vector<int> v(10, 0);
  pool.parallel_for(10, [&](int i) { v[static_cast<std::size_t>(i)] = i; });
  for (int x : v) sum += x;
  EXPECT_EQ(sum, 45);
}

TEST(ThreadPool, PollingAndBlockingHandOffsBothRunEveryIndexOnce) {
  // spin 0: idle workers block at once; spin 200 us with 1 ms pauses between jobs: they poll,
  // give up and block; with no pause they find the next job while polling.
  for (const auto spin : {std::chrono::microseconds(0), std::chrono::microseconds(200)}) {
    for (const auto pause : {std::chrono::microseconds(0), std::chrono::microseconds(1000)}) {
      ThreadPool pool(2, spin);
      for (int round = 0; round < 20; ++round) {
        std::vector<std::atomic<int>> hits(7);
        pool.parallel_for(7, [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); });
        for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << "spin " << spin.count() << " us, pause " << pause.count();
        std::this_thread::sleep_for(pause);
      }
    }
  }
}

TEST(ThreadPool, TheWorkerRunsTasksWhileTheCallerRunsOthers) {
  // Each of two tasks waits until both are running: possible only if a worker thread takes the
  // second while the caller is inside the first. The 10 s bound only keeps a broken pool from
  // hanging the test; a loaded machine schedules the worker within milliseconds.
  ThreadPool pool(2);
  std::atomic<int> running{0};
  std::atomic<bool> overlapped{false};
  pool.parallel_for(2, [&](int) {
    running.fetch_add(1);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (running.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    if (running.load() == 2) overlapped = true;
  });
  EXPECT_TRUE(overlapped.load());
}

}  // namespace
}  // namespace femdem::identification
