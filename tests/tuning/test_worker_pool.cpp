// The objective's worker pool (tuning/src/worker_pool.hpp): every task runs exactly once per run,
// on a thread the run names, and the run returns only when all have ended; the workers are
// reused from run to run and really run at the same time as the calling thread.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>
#include <vector>

#include "worker_pool.hpp"

namespace {

using fsmc::tuning::detail::WorkerPool;

TEST(WorkerPool, EveryTaskRunsExactlyOnceAtEveryRun) {
  for (const int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (const std::size_t count : {0u, 1u, 2u, 3u, 15u, 100u}) {
      for (int run = 0; run < 50; ++run) {  // the same workers, run after run
        std::vector<std::atomic<int>> runs(count);
        std::atomic<bool> bad_worker{false};
        pool.run(count, [&](std::size_t i, std::size_t worker) {
          if (worker >= static_cast<std::size_t>(threads)) bad_worker = true;
          runs[i].fetch_add(1);
        });
        // Read after run() returned: every task has ended by then.
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << "task " << i << " of " << count;
        EXPECT_FALSE(bad_worker);
      }
    }
  }
}

TEST(WorkerPool, OneThreadRunsEverythingOnTheCallingThread) {
  WorkerPool pool(1);
  std::set<std::thread::id> ids;
  pool.run(10, [&](std::size_t, std::size_t worker) {
    EXPECT_EQ(worker, 0u);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(ids, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(WorkerPool, TwoThreadsRunTwoTasksAtOnce) {
  // Each of two tasks waits until both have started: run one after the other, they would wait
  // forever (here: until the deadline, and fail).
  WorkerPool pool(2);
  for (int run = 0; run < 20; ++run) {
    std::atomic<int> started{0};
    std::atomic<bool> met{true};
    pool.run(2, [&](std::size_t, std::size_t) {
      started.fetch_add(1);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (started.load() < 2) {
        if (std::chrono::steady_clock::now() > deadline) {
          met = false;
          return;
        }
        std::this_thread::yield();
      }
    });
    ASSERT_TRUE(met) << "run " << run << ": the two tasks did not run at the same time";
  }
}

}  // namespace
