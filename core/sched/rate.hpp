// Exact rate arithmetic for the lock-step scheduler.
#pragma once

#include "../config/scenario.hpp"

#include <cstdint>

namespace catsim::core {

/// the k-th due time (ns) of a rate: ceil(k * 1e9 / rate), in integers, so due
/// times never drift however long the run (30 Hz averages exactly 30 Hz)
inline int64_t dueTime(const Rate& r, int64_t k) {
  if (r.everyTick()) return 0;
  __extension__ using Wide = __int128;  // k * 1e9 * den overflows 64 bits after hours of 1 MHz ticks
  Wide num = static_cast<Wide>(k) * 1000000000 * r.den;
  Wide q = num / r.num;
  if (q * r.num < num) ++q;
  return static_cast<int64_t>(q);
}

}  // namespace catsim::core
