// Internal to fsmc::study: the study's job queue (study.cpp). Not the fork-join of
// core/fork_join.hpp: here a running job may add jobs.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fsmc::study::detail {

//! Jobs on a fixed set of threads, where a running job may add jobs (a controller's tuning adds
//! its runs on the truth when its gains are known): no thread waits for the slowest tuning
//! while there is a run to do. Each job writes only its own result, so the order in which
//! they run changes nothing. The first exception a job throws is rethrown after all have stopped.
class JobQueue {
public:
  void add(std::function<void()> job) {
    const std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
    ready_.notify_one();
  }

  //! Runs every job, those added meanwhile included, on `threads` threads (0: the cores).
  void run(int threads) {
    const int n = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    {
      std::vector<std::jthread> pool;
      for (int t = 1; t < n; ++t) pool.emplace_back([this] { work(); });
      work();
    }
    if (failure_) std::rethrow_exception(failure_);
  }

private:
  void work() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        // Done when nothing is queued and no running job can add more.
        ready_.wait(lock, [this] { return !jobs_.empty() || running_ == 0; });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
        ++running_;
      }
      try {
        job();
      } catch (...) {
        const std::lock_guard lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
      const std::lock_guard lock(mutex_);
      --running_;
      ready_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  std::size_t running_ = 0;
  std::exception_ptr failure_;
};

}  // namespace fsmc::study::detail
