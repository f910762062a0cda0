// A small pool of worker threads for the scheduler's parallel waves: the caller
// takes part, work is handed out by an atomic word (wave, size, next index), and
// idle workers spin about as long as the gap between waves usually lasts before
// they sleep, so back-to-back waves of a 1 kHz tick stay cheap. The caller waits
// for the wave's calls to finish, never for a worker to wake: a worker that wakes
// late finds its wave done and goes back to waiting.
#pragma once

#include <atomic>
#include <chrono>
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
  /// returns when every call has returned. n is below 2^20.
  void run(size_t n, const std::function<void(size_t, int)>& fn);
  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// wall time each thread spent in calls, ns (thread 0: the caller)
  [[nodiscard]] std::vector<int64_t> busyNs() const;

 private:
  void work(int thread);
  void drain(int thread, uint64_t wave);
  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable wake_;
  // wave (24 bits) << 40 | calls of the wave (20 bits) << 20 | next call to hand out (20 bits)
  std::atomic<uint64_t> work_{0};
  uint64_t wave_{0};
  std::atomic<size_t> done_{0};  // calls of the current wave that returned
  std::atomic<const std::function<void(size_t, int)>*> fn_{nullptr};
  std::atomic<int> sleepers_{0};
  std::atomic<int64_t> spin_ns_{50000};
  std::chrono::steady_clock::time_point last_end_{};
  double gap_ns_{0};  // running average of the time between waves
  std::atomic<bool> quit_{false};
  std::vector<std::atomic<int64_t>> busy_;
};

}  // namespace catsim::core
