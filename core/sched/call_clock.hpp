// A clock cheap enough to time every call of a microsecond (--stats): the processor's time-stamp
// counter where it is invariant (one rate on every core and in every power state; 10 ns a read
// here, where steady_clock's kvm-clock costs 25 ns and two of them a call slowed a 1000-car run
// by a tenth), else steady_clock. Its ticks become nanoseconds by the rate measured against
// steady_clock over the run.
#pragma once

#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <x86intrin.h>
#define CATSIM_CALL_CLOCK_TSC 1
#endif

namespace catsim::core {

class CallClock {
 public:
  CallClock() : tsc_(invariantTsc()) { mark(start_); }
  /// a reading, in ticks
  [[nodiscard]] int64_t now() const noexcept {
#ifdef CATSIM_CALL_CLOCK_TSC
    if (tsc_) return static_cast<int64_t>(__rdtsc());
#endif
    return std::chrono::steady_clock::now().time_since_epoch().count();
  }
  /// nanoseconds a tick, from the readings since the clock was made (at least 2 ms of them)
  [[nodiscard]] double nsPerTick() const {
    if (!tsc_) return 1e9 * std::chrono::steady_clock::period::num / std::chrono::steady_clock::period::den;
    Mark end;
    do mark(end);
    while (end.ns - start_.ns < 2000000);
    return static_cast<double>(end.ns - start_.ns) / static_cast<double>(end.ticks - start_.ticks);
  }

  /// both clocks at one moment: steady_clock's ns and the ticks
  struct Mark {
    int64_t ns{0}, ticks{0};
  };
  /// a reading of both clocks at one moment: the ticks between two of steady_clock's, taken
  /// again when the thread was preempted between them (a loaded machine would skew the rate)
  void mark(Mark& m) const {
    auto steadyNs = [] {
      return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
    };
    for (int tries = 0;; ++tries) {
      const int64_t before = steadyNs();
      m.ticks = now();
      const int64_t after = steadyNs();
      m.ns = before + (after - before) / 2;
      if (after - before < 20000 || tries == 100) return;
    }
  }

 private:
  static bool invariantTsc() {
#ifdef CATSIM_CALL_CLOCK_TSC
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (__get_cpuid_max(0x80000000, nullptr) < 0x80000007) return false;
    __cpuid(0x80000007, a, b, c, d);
    return (d & (1u << 8)) != 0;
#else
    return false;
#endif
  }
  bool tsc_;
  Mark start_;
};

}  // namespace catsim::core
