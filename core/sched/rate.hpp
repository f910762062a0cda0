// Exact rate arithmetic for the lock-step scheduler.
#pragma once

#include <climits>
#include <cmath>
#include <cstdint>

namespace catsim::core {

/// a rate as an exact fraction num/den Hz (den a power of ten); num 0: every tick
struct Rate {
  int64_t num{0};
  int64_t den{1};
  /// the period in ns where it is a whole number of them (10 Hz: 1e8), else 0: due times are
  /// then multiples of it, with no 128-bit division (a thousand cars' controllers ask every tick)
  int64_t period_ns{0};
  int64_t k_max{0};  // the last k whose due time k * period_ns fits 64 bits
  [[nodiscard]] bool everyTick() const { return num == 0; }
  /// a rate in Hz, kept to a micro-hertz (0 or less: every tick)
  static Rate fromHz(double hz) {
    if (!(hz > 0)) return Rate{};
    Rate r{std::llround(hz * 1e6), 1000000};
    if (r.num > 0 && (1000000000 * r.den) % r.num == 0) {
      r.period_ns = 1000000000 * r.den / r.num;
      r.k_max = INT64_MAX / r.period_ns;
    }
    return r;
  }
};

/// the k-th due time (ns) of a rate: ceil(k * 1e9 / rate), in integers, so due
/// times never drift however long the run (30 Hz averages exactly 30 Hz)
inline int64_t dueTime(const Rate& r, int64_t k) {
  if (r.everyTick()) return 0;
  if (r.period_ns > 0 && k >= 0 && k <= r.k_max) return k * r.period_ns;
  __extension__ using Wide = __int128;  // k * 1e9 * den overflows 64 bits after hours of 1 MHz ticks
  Wide num = static_cast<Wide>(k) * 1000000000 * r.den;
  Wide q = num / r.num;
  if (q * r.num < num) ++q;
  return static_cast<int64_t>(q);
}

}  // namespace catsim::core
