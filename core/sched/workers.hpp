// A small pool of worker threads for the scheduler's parallel waves: the caller
// takes part, work is handed out by an atomic counter, and idle workers spin
// briefly before they sleep, so back-to-back waves of a 1 kHz tick stay cheap.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace catsim::core {

class WorkerPool {
 public:
  /// `threads` in all, the calling thread included (1: no worker thread)
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// runs fn(i, thread) for every i in [0, n) on the pool's threads (thread 0 is the caller);
  /// returns when every call has returned
  void run(size_t n, const std::function<void(size_t, int)>& fn);
  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// wall time each thread spent in calls, ns (thread 0: the caller)
  [[nodiscard]] std::vector<int64_t> busyNs() const;

 private:
  void work(int thread);
  void drain(int thread);
  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable wake_;
  std::atomic<uint64_t> generation_{0};
  std::atomic<size_t> next_{0}, arrived_{0};
  size_t n_{0};
  const std::function<void(size_t, int)>* fn_{nullptr};
  std::atomic<bool> quit_{false};
  std::vector<std::atomic<int64_t>> busy_;
};

}  // namespace catsim::core
