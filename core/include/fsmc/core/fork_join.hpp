// Fork-join on threads started once: run(count, task) runs task(0, w) ... task(count - 1, w)
// and returns when all have run. The one parallel-for of the project: the tuner's evaluations
// (a fork-join of a few milliseconds, repeated thousands of times, so the workers are started
// once and sleep in Boost.Asio's pool between runs) and the figures drawn side by side. (The
// study's job queue is another tool: its running jobs add jobs, study.cpp.)
#pragma once

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <cstddef>
#include <exception>
#include <latch>
#include <memory>
#include <mutex>
#include <thread>

namespace fsmc {

class ForkJoin {
public:
  //! `threads` counts the calling thread: threads - 1 workers are started (none for one); 0:
  //! one thread per core.
  explicit ForkJoin(int threads)
      : threads_(threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
        pool_(threads_ > 1 ? std::make_unique<boost::asio::thread_pool>(static_cast<std::size_t>(threads_ - 1))
                           : nullptr) {}

  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;
  //! The workers finish what they were given, then stop.
  ~ForkJoin() {
    if (pool_) pool_->join();
  }

  [[nodiscard]] int threads() const noexcept { return threads_; }

  //! Runs task(0, w) ... task(count - 1, w) on up to threads() threads, the calling one included,
  //! and returns when all have run; w (0 .. threads() - 1) names the thread, for its scratch.
  //! Which thread runs which task varies (each takes the next one free); the tasks write
  //! disjoint slots, so the outcome does not. A task that throws does not stop the others: the
  //! exception of the lowest-numbered task that threw is rethrown once all have run.
  template <class Task>
  void run(std::size_t count, Task&& task) {
    std::exception_ptr failure;
    std::size_t failed_task = count;
    std::mutex failure_mutex;
    std::atomic<std::size_t> next{0};
    const auto work = [&](std::size_t worker) {
      for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
        try {
          task(i, worker);
        } catch (...) {
          const std::lock_guard lock(failure_mutex);
          if (i < failed_task) {
            failed_task = i;
            failure = std::current_exception();
          }
        }
      }
    };
    const std::size_t workers = std::min(count, static_cast<std::size_t>(threads_));
    if (workers > 1) {
      std::latch done(static_cast<std::ptrdiff_t>(workers - 1));
      for (std::size_t w = 1; w < workers; ++w) {
        boost::asio::post(*pool_, [&work, &done, w] {
          work(w);
          done.count_down();
        });
      }
      work(0);
      done.wait();
    } else {
      work(0);
    }
    if (failure) std::rethrow_exception(failure);
  }

private:
  int threads_;
  std::unique_ptr<boost::asio::thread_pool> pool_;
};

}  // namespace fsmc
