#include "workers.hpp"

#include "../bus/gate.hpp"

#include <immintrin.h>

#include <algorithm>

namespace catsim::core {

namespace {
constexpr uint64_t kIndex = (uint64_t{1} << 40) - 1;
constexpr uint64_t waveOf(uint64_t w) {
  return w >> 40;
}
thread_local bool in_wave = false;  // this thread runs a wave's call (a nested run() is serial)
}  // namespace

WorkerPool::WorkerPool(int threads)
    : blocks_(new Block[static_cast<size_t>(std::max(threads, 1))]), busy_(static_cast<size_t>(std::max(threads, 1))) {
  for (int t = 1; t < threads; ++t)
    workers_.emplace_back([this, t] {
      TickerScope ticker;  // a spread wave's channel locks need no gate
      work(t);
    });
}

WorkerPool::~WorkerPool() {
  quit_ = true;
  wave_ = (wave_ + 1) & ((uint64_t{1} << 24) - 1);
  work_.store(wave_ << 40);
  { std::lock_guard<std::mutex> l(m_); }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::drain(int thread, uint64_t wave) {
  auto t0 = std::chrono::steady_clock::now();
  const int threads = static_cast<int>(workers_.size()) + 1;
  size_t ran = 0;
  in_wave = true;
  // its own block first, then what is left of the others'
  for (int k = 0; k < threads; ++k) {
    Block& b = blocks_[static_cast<size_t>((thread + k) % threads)];
    uint64_t w = b.next.load(std::memory_order_acquire);
    // a claim of this wave's block: the wave still runs (the caller waits for its calls), so fn_ is its.
    // The end read is this wave's too: a thread still in the last wave's drain that read the next
    // wave's end (stored before its `next`) would claim past the last wave's block, an index the
    // next wave then runs again (a call ran twice, once in some thousands of runs of the unit test)
    for (;;) {
      const uint64_t e = b.end.load(std::memory_order_acquire);
      if (waveOf(w) != wave || waveOf(e) != wave || (w & kIndex) >= (e & kIndex)) break;
      if (!b.next.compare_exchange_weak(w, w + 1, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
      (*fn_.load(std::memory_order_relaxed))(static_cast<size_t>(w & kIndex), thread);
      ++ran;
      w = b.next.load(std::memory_order_acquire);
    }
  }
  in_wave = false;
  if (ran == 0) return;
  done_.fetch_add(ran, std::memory_order_release);
  busy_[static_cast<size_t>(thread)] +=
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
}

void WorkerPool::work(int thread) {
  uint64_t seen = 0;
  for (;;) {
    // spin for about the usual gap between waves (the clock is read every 64 polls only)
    auto until = std::chrono::steady_clock::now() + std::chrono::nanoseconds(spin_ns_.load(std::memory_order_relaxed));
    for (unsigned polls = 1; waveOf(work_.load(std::memory_order_acquire)) == seen; ++polls) {
      _mm_pause();
      if ((polls & 63) == 0 && std::chrono::steady_clock::now() >= until) break;
    }
    if (waveOf(work_.load()) == seen) {
      sleepers_.fetch_add(1);
      std::unique_lock<std::mutex> l(m_);
      wake_.wait(l, [&] { return waveOf(work_.load()) != seen; });
      sleepers_.fetch_sub(1);
    }
    // the wave first, then quit_: the destructor sets quit_ before its last wave, so a wave
    // read here that is the destructor's comes with quit_ set (read the other way round, a
    // thread could take the destructor's wave for work, miss quit_, and sleep on it for ever:
    // a pool's destructor hung once in some thousands of runs of the unit test)
    seen = waveOf(work_.load());
    if (quit_) return;
    drain(thread, seen);
  }
}

void WorkerPool::run(size_t n, const std::function<void(size_t, int)>& fn) {
  if (in_wave || handing_out_.exchange(true, std::memory_order_acquire)) {
    for (size_t i = 0; i < n; ++i) fn(i, 0);
    return;
  }
  struct Free {
    std::atomic<bool>& b;
    ~Free() { b.store(false, std::memory_order_release); }
  } free{handing_out_};
  auto start = std::chrono::steady_clock::now();
  if (last_end_.time_since_epoch().count() != 0) {
    double gap = static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(start - last_end_).count());
    gap_ns_ = gap_ns_ == 0 ? gap : 0.9 * gap_ns_ + 0.1 * gap;
    // long enough to bridge a physics step between waves, short enough not to burn a core
    // while the host sleeps between ticks (--rtf 1)
    spin_ns_.store(static_cast<int64_t>(std::clamp(2 * gap_ns_, 50e3, 300e3)), std::memory_order_relaxed);
  }
  if (workers_.empty() || n < 2) {
    for (size_t i = 0; i < n; ++i) fn(i, 0);
    last_end_ = std::chrono::steady_clock::now();
    return;
  }
  fn_.store(&fn, std::memory_order_relaxed);
  done_.store(0, std::memory_order_relaxed);
  wave_ = (wave_ + 1) & ((uint64_t{1} << 24) - 1);
  if (wave_ == 0) wave_ = 1;  // 0 is the workers' "seen nothing yet"
  const size_t threads = workers_.size() + 1;
  for (size_t t = 0; t < threads; ++t) {
    blocks_[t].end.store(wave_ << 40 | ((t + 1) * n / threads), std::memory_order_release);
    blocks_[t].next.store(wave_ << 40 | (t * n / threads), std::memory_order_release);
  }
  work_.store(wave_ << 40);  // seq_cst: pairs with the sleepers count
  if (sleepers_.load() > 0) {
    { std::lock_guard<std::mutex> l(m_); }
    wake_.notify_all();
  }
  drain(0, wave_);
  while (done_.load(std::memory_order_acquire) < n) _mm_pause();
  last_end_ = std::chrono::steady_clock::now();
}

std::vector<int64_t> WorkerPool::busyNs() const {
  std::vector<int64_t> out;
  for (auto& b : busy_) out.push_back(b.load());
  return out;
}

}  // namespace catsim::core
