// A small pool of worker threads for the scheduler's parallel waves: the caller
// takes part, and idle workers spin about as long as the gap between waves usually
// lasts before they sleep, so back-to-back waves of a 1 kHz tick stay cheap. A wave's
// calls are split into one contiguous block per thread, thread t starting on block t
// (then helping with the others'), so the same calls run on the same thread wave after
// wave and what they touch (a car's channels) stays in that core's cache. The caller
// waits for the wave's calls to finish, never for a worker to wake: a worker that wakes
// late finds its wave done and goes back to waiting.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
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
  /// returns when every call has returned. n is below 2^20. A call while the pool is busy (from
  /// inside one of its calls, or from another thread) runs every fn(i, 0) at once in the caller.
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
  // the current wave (24 bits) << 40: workers wake when it changes
  std::atomic<uint64_t> work_{0};
  /// a thread's block of a wave's calls: wave (24 bits) << 40 | the next call to hand out,
  /// and wave << 40 | the end of the block; on a line of its own (claimed without touching the others')
  struct alignas(64) Block {
    std::atomic<uint64_t> next{0};
    std::atomic<uint64_t> end{0};
  };
  std::unique_ptr<Block[]> blocks_;
  uint64_t wave_{0};
  std::atomic<size_t> done_{0};  // calls of the current wave that returned
  std::atomic<const std::function<void(size_t, int)>*> fn_{nullptr};
  std::atomic<int> sleepers_{0};
  std::atomic<int64_t> spin_ns_{50000};
  std::chrono::steady_clock::time_point last_end_{};
  double gap_ns_{0};  // running average of the time between waves
  std::atomic<bool> quit_{false};
  std::atomic<bool> handing_out_{false};  // a wave is handed out (a second run() runs serially)
  std::vector<std::atomic<int64_t>> busy_;
};

}  // namespace catsim::core
