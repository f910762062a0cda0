#include "workers.hpp"

#include <chrono>

namespace catsim::core {

WorkerPool::WorkerPool(int threads) : busy_(static_cast<size_t>(std::max(threads, 1))) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> l(m_);
    quit_ = true;
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::drain(int thread) {
  auto t0 = std::chrono::steady_clock::now();
  bool any = false;
  for (size_t i; (i = next_.fetch_add(1)) < n_;) {
    (*fn_)(i, thread);
    any = true;
  }
  if (any)
    busy_[static_cast<size_t>(thread)] +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
}

void WorkerPool::work(int thread) {
  uint64_t seen = 0;
  for (;;) {
    // spin a little: the next wave usually comes within microseconds
    auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
    while (generation_.load(std::memory_order_acquire) == seen && std::chrono::steady_clock::now() < until) {
    }
    if (generation_.load(std::memory_order_acquire) == seen) {
      std::unique_lock<std::mutex> l(m_);
      wake_.wait(l, [&] { return generation_.load() != seen; });
    }
    seen = generation_.load(std::memory_order_acquire);
    if (quit_) return;
    drain(thread);
    // every worker checks in for every wave, so none can linger into the next one
    arrived_.fetch_add(1, std::memory_order_release);
  }
}

void WorkerPool::run(size_t n, const std::function<void(size_t, int)>& fn) {
  if (workers_.empty() || n < 2) {
    fn_ = &fn;
    n_ = n;
    next_ = 0;
    drain(0);
    return;
  }
  {
    std::lock_guard<std::mutex> l(m_);
    fn_ = &fn;
    n_ = n;
    arrived_ = 0;
    next_ = 0;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  drain(0);
  while (arrived_.load(std::memory_order_acquire) < workers_.size()) {
  }
}

std::vector<int64_t> WorkerPool::busyNs() const {
  std::vector<int64_t> out;
  for (auto& b : busy_) out.push_back(b.load());
  return out;
}

}  // namespace catsim::core
