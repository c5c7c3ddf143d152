#pragma once
// A fixed pool of worker threads that runs one indexed job at a time. The
// indices are split into one contiguous block per thread (the caller's
// thread is thread 0); each thread claims the indices of its own block
// first (so an episode stays on the core whose cache holds it: claiming any
// next index cost ~20% more CPU a step), then those left in the others'. On a
// loaded machine a worker that is not scheduled in time just claims less:
// the caller never waits for a thread that has not started, only for the
// calls claimed to return. A pool of 1 starts no thread. Which thread ran an
// index is part of no result (each index is its own episode).
#include <atomic>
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
  explicit ThreadPool(int threads)
      : threads_(threads < 1 ? 1 : threads), tickets_(static_cast<std::size_t>(threads_)) {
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

  /// Calls job(i) once for every i in [0, n), on any of the threads; returns
  /// when every call has returned. `job` must not throw (catch inside and
  /// keep the error per index).
  void run(int n, const std::function<void(int)>& job) {
    if (threads_ == 1 || n <= 1) {
      for (int i = 0; i < n; ++i) job(i);
      return;
    }
    std::uint64_t generation = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      generation = ++generation_;
      job_ = &job;
      n_ = n;
      completed_.store(0);
      for (int b = 0; b < threads_; ++b)  // this generation, its block's first index
        tickets_[static_cast<std::size_t>(b)].store(generation << 32 | static_cast<std::uint64_t>(begin(b, n)));
    }
    start_.notify_all();
    claim(0, generation, job, n);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return completed_.load() == n; });
  }

 private:
  /// The first index of block b of n.
  int begin(int b, int n) const { return static_cast<int>(static_cast<std::int64_t>(n) * b / threads_); }

  /// Thread `self` runs indices of `generation`, its own block's first, then
  /// the others', until none is left. A ticket is (generation << 32) | the
  /// block's next index, so a worker late for a generation claims nothing
  /// of the next one.
  void claim(int self, std::uint64_t generation, const std::function<void(int)>& job, int n) {
    for (int k = 0; k < threads_; ++k) {
      const int b = (self + k) % threads_;
      const int end = begin(b + 1, n);
      std::atomic<std::uint64_t>& ticket = tickets_[static_cast<std::size_t>(b)];
      std::uint64_t t = ticket.load();
      for (;;) {
        if ((t >> 32) != generation || static_cast<int>(t & 0xffffffffu) >= end) break;
        if (!ticket.compare_exchange_weak(t, t + 1)) continue;  // t reloaded
        job(static_cast<int>(t & 0xffffffffu));
        if (completed_.fetch_add(1) + 1 == n) {
          const std::lock_guard<std::mutex> lock(mutex_);  // no lost wake-up of the caller
          done_.notify_one();
        }
        t = ticket.load();
      }
    }
  }

  void work(int self) {
    std::uint64_t seen = 0;
    for (;;) {
      const std::function<void(int)>* job = nullptr;
      int n = 0;
      std::uint64_t generation = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_) return;
        seen = generation = generation_;
        job = job_;
        n = n_;
      }
      // `job` outlives every index claimed: run() returns only when all n returned.
      claim(self, generation, *job, n);
    }
  }

  const int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;  ///< the current generation's, under mutex_
  int n_ = 0;                                       ///< under mutex_
  std::uint64_t generation_ = 0;                    ///< under mutex_
  bool stopping_ = false;
  std::vector<std::atomic<std::uint64_t>> tickets_;  ///< one per block
  std::atomic<int> completed_{0};
};

}  // namespace vomcts::python
