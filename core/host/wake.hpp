// A wake-up for a thread that waits on something that is not a message of its own: the run
// thread while paused or pacing, woken by a control message (from any thread) or a signal.
// A POSIX semaphore: post() is async-signal-safe, so a signal handler may call it.
#pragma once

#include <semaphore.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <ctime>

namespace catsim::core {

class Wake {
 public:
  Wake() { ::sem_init(&s_, 0, 0); }
  ~Wake() { ::sem_destroy(&s_); }
  Wake(const Wake&) = delete;
  Wake& operator=(const Wake&) = delete;

  /// wakes the waiter (at most one wake-up is kept); async-signal-safe
  void post() noexcept {
    int v = 0;
    if (::sem_getvalue(&s_, &v) == 0 && v > 0) return;
    ::sem_post(&s_);
  }
  /// waits until posted (true) or `until` (false)
  bool waitUntil(std::chrono::steady_clock::time_point until) noexcept {
    auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(until.time_since_epoch()).count();
    if (ns < 0) ns = 0;
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    for (;;) {
      if (::sem_clockwait(&s_, CLOCK_MONOTONIC, &ts) == 0) return true;
      if (errno != EINTR) return false;
    }
  }

 private:
  sem_t s_;
};

/// every Wake of the process a signal must reach (a host's); registered while its host lives
class WakeRegistry {
 public:
  static constexpr int kSlots = 64;
  static void add(Wake* w) noexcept {
    for (auto& s : slots()) {
      Wake* none = nullptr;
      if (s.compare_exchange_strong(none, w)) return;
    }
  }
  static void remove(Wake* w) noexcept {
    for (auto& s : slots()) {
      Wake* me = w;
      s.compare_exchange_strong(me, nullptr);
    }
  }
  /// posts every registered wake; async-signal-safe
  static void postAll() noexcept {
    for (auto& s : slots())
      if (Wake* w = s.load()) w->post();
  }

 private:
  static std::atomic<Wake*> (&slots())[kSlots] {
    static std::atomic<Wake*> s[kSlots]{};
    return s;
  }
};

}  // namespace catsim::core
