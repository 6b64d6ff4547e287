// Internal to fsmc::tuning: the threads an Objective's evaluations share. An evaluation is a
// fork-join of a few milliseconds, repeated thousands of times by one tuning. Starting its
// threads anew at every evaluation cost about 65 us a thread on the 2-core VM (a thread's
// creation, its first stack pages, its join), 2 % of the robust set's evaluation: the workers
// are started once, with the Objective, and sleep in Boost.Asio's pool between evaluations.
#pragma once

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <cstddef>
#include <latch>
#include <memory>

namespace fsmc::tuning::detail {

class WorkerPool {
public:
  //! `threads` counts the calling thread: threads - 1 workers are started (none for one).
  explicit WorkerPool(int threads)
      : threads_(std::max(threads, 1)),
        pool_(threads_ > 1 ? std::make_unique<boost::asio::thread_pool>(static_cast<std::size_t>(threads_ - 1))
                           : nullptr) {}

  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  //! The workers finish what they were given, then stop.
  ~WorkerPool() {
    if (pool_) pool_->join();
  }

  [[nodiscard]] int threads() const noexcept { return threads_; }

  //! Runs task(0, w) ... task(count - 1, w) on up to threads() threads, the calling one included,
  //! and returns when all have run; w (0 .. threads() - 1) names the thread, for its scratch.
  //! Tasks must not throw. Which thread runs which task varies (each takes the next one free);
  //! the tasks write disjoint slots, so the outcome does not.
  template <class Task>
  void run(std::size_t count, Task&& task) {
    const std::size_t workers = std::min(count, static_cast<std::size_t>(threads_));
    if (workers <= 1) {
      for (std::size_t i = 0; i < count; ++i) task(i, 0);
      return;
    }
    std::atomic<std::size_t> next{0};
    const auto work = [&](std::size_t worker) {
      for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) task(i, worker);
    };
    std::latch done(static_cast<std::ptrdiff_t>(workers - 1));
    for (std::size_t w = 1; w < workers; ++w) {
      boost::asio::post(*pool_, [&work, &done, w] {
        work(w);
        done.count_down();
      });
    }
    work(0);
    done.wait();
  }

private:
  int threads_;
  std::unique_ptr<boost::asio::thread_pool> pool_;
};

}  // namespace fsmc::tuning::detail
