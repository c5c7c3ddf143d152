#pragma once
// A fixed pool of worker threads that runs one indexed job at a time, each
// thread on its own contiguous block of indices (the vector env's step). The
// caller's thread takes the first block, so a pool of 1 starts no thread.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vomcts::python {

class ThreadPool {
 public:
  /// `threads` >= 1: the caller plus threads - 1 workers.
  explicit ThreadPool(int threads) : threads_(threads < 1 ? 1 : threads) {
    for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ~ThreadPool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    start_.notify_all();
    for (std::thread& w : workers_) w.join();
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return threads_; }

  /// Calls job(i) for every i in [0, n), thread t on the t-th of `threads`
  /// contiguous blocks; returns when every call has returned. `job` must not
  /// throw (catch inside and keep the error per index).
  void run(int n, const std::function<void(int)>& job) {
    if (threads_ == 1 || n <= 1) {
      for (int i = 0; i < n; ++i) job(i);
      return;
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      n_ = n;
      pending_ = threads_ - 1;
      ++generation_;
    }
    start_.notify_all();
    run_block(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    job_ = nullptr;
  }

 private:
  void run_block(int t) const {
    const int begin = static_cast<int>(static_cast<std::int64_t>(n_) * t / threads_);
    const int end = static_cast<int>(static_cast<std::int64_t>(n_) * (t + 1) / threads_);
    for (int i = begin; i < end; ++i) (*job_)(i);
  }

  void work(int t) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_) return;
        seen = generation_;
      }
      run_block(t);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        --pending_;
      }
      done_.notify_one();
    }
  }

  const int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  int pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace vomcts::python
