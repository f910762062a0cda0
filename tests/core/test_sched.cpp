#include "bus/bus.hpp"
#include "sched/rate.hpp"

#include <catch2/catch.hpp>

using namespace catsim::core;

// how many times a plugin at `rate` runs in `seconds` on a `step_ns` tick,
// following the host's rule: run at the first tick at or after each due time
static int64_t runsIn(Rate rate, int64_t step_ns, double seconds) {
  int64_t end = static_cast<int64_t>(seconds * 1e9 + 0.5), runs = 0, k = 0, due = 0;
  for (int64_t t = step_ns; t <= end; t += step_ns) {
    if (t < due) continue;
    ++runs;
    do due = dueTime(rate, ++k);
    while (due <= t);
  }
  return runs;
}

TEST_CASE("dueTime keeps exact rates in integer arithmetic", "[core][sched]") {
  Rate r30{30000000, 1000000};
  CHECK(dueTime(r30, 0) == 0);
  CHECK(dueTime(r30, 1) == 33333334);   // ceil(1e9 / 30)
  CHECK(dueTime(r30, 3) == 100000000);  // exact, no accumulated rounding
  CHECK(dueTime(r30, 30 * 3600) == 3600LL * 1000000000);
  // a day at 1 kHz does not overflow
  Rate r1k{1000000000, 1000000};
  CHECK(dueTime(r1k, 86400LL * 1000) == 86400LL * 1000000000);
}

TEST_CASE("Scheduler rates average exactly with no drift on 1 ms and 10 ms ticks", "[core][sched]") {
  Rate r30{30000000, 1000000};
  // due times 0, 1/R, 2/R, ... up to and including T: the first run is at the
  // first tick, then one per period, so T seconds at R Hz make R*T + 1 runs
  CHECK(runsIn(r30, 1000000, 10.0) == 301);
  CHECK(runsIn(r30, 10000000, 10.0) == 301);
  CHECK(runsIn(r30, 1000000, 3600.0) == 108001);
  Rate r20{20000000, 1000000};
  CHECK(runsIn(r20, 1000000, 1.0) == 21);
  Rate r7{7000000, 1000000};
  CHECK(runsIn(r7, 10000000, 100.0) == 701);
}

TEST_CASE("planPools sizes pools from declarations, not a fixed grab", "[core][bus]") {
  PoolPlan small = planPools({{48, 0, 16}, {48, 0, 16}, {24, 1, 0}});
  REQUIRE(!small.pools.empty());
  CHECK(small.bytes < 1u << 20);  // a few channels: well under a MiB
  for (size_t i = 1; i < small.pools.size(); ++i) CHECK(small.pools[i].first > small.pools[i - 1].first);
  PoolPlan big = planPools({{4u << 20, 0, 4}});
  CHECK(big.pools.back().first >= (4u << 20) + 64);
  CHECK(big.bytes > small.bytes);
  // every chunk class a channel asks for exists
  for (uint32_t size : {100u, 5000u, 70000u, 1u << 20})
    CHECK(planPools({{size, 0, 1}}).pools.back().first >= size + 64);
}
