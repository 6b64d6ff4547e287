// The fork-join helper (core/fork_join.hpp): every task runs exactly once per run, on a thread
// the run names, and the run returns only when all have ended; the workers are reused from run
// to run and really run at the same time as the calling thread; a task that throws stops no
// other, and the lowest-numbered failure is the one rethrown.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <set>
#include <thread>
#include <vector>

#include <stdexcept>
#include <string>

#include "fsmc/core/fork_join.hpp"

namespace {

using fsmc::ForkJoin;

TEST(ForkJoin, EveryTaskRunsExactlyOnceAtEveryRun) {
  for (const int threads : {1, 2, 4}) {
    ForkJoin pool(threads);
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

TEST(ForkJoin, OneThreadRunsEverythingOnTheCallingThread) {
  ForkJoin pool(1);
  std::set<std::thread::id> ids;
  pool.run(10, [&](std::size_t, std::size_t worker) {
    EXPECT_EQ(worker, 0u);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(ids, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ForkJoin, TwoThreadsRunTwoTasksAtOnce) {
  // Each of two tasks waits until both have started: run one after the other, they would wait
  // forever (here: until the deadline, and fail).
  ForkJoin pool(2);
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

TEST(ForkJoin, ATaskThatThrowsStopsNoOtherAndTheLowestFailureIsRethrown) {
  for (const int threads : {1, 2, 3}) {
    ForkJoin pool(threads);
    std::vector<std::atomic<int>> runs(40);
    try {
      pool.run(runs.size(), [&](std::size_t i, std::size_t) {
        runs[i].fetch_add(1);
        if (i % 7 == 3) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "nothing was rethrown";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 3");
    }
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "task " << i;
    // The pool still works after a failed run.
    std::atomic<int> after{0};
    pool.run(5, [&](std::size_t, std::size_t) { after.fetch_add(1); });
    EXPECT_EQ(after.load(), 5);
  }
}

TEST(ForkJoin, ZeroThreadsMeansOnePerCore) {
  EXPECT_EQ(ForkJoin(0).threads(), std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
}

}  // namespace
