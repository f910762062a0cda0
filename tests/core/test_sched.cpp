#include "bus/bus.hpp"
#include "sched/call_clock.hpp"
#include "sched/rate.hpp"
#include "sched/scheduler.hpp"
#include "sched/workers.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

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

TEST_CASE("dueTime of a rate with a whole period in ns is the 128-bit division's, to the ns", "[core][sched]") {
  for (double hz : {10.0, 20.0, 50.0, 1000.0, 1e6, 0.1, 30.0, 7.0, 333.333}) {
    const Rate fast = Rate::fromHz(hz), wide{fast.num, fast.den};  // the same rate, no period kept
    CAPTURE(hz, fast.period_ns);
    CHECK((fast.period_ns > 0) == (std::fmod(1e9 / hz, 1.0) == 0));  // 30, 7, 333.333 Hz have none
    for (int64_t k : {int64_t{0}, int64_t{1}, int64_t{2}, int64_t{3}, int64_t{999}, int64_t{123456789},
                      int64_t{1} << 40, INT64_MAX / 1000000000 * 999})
      CHECK(dueTime(fast, k) == dueTime(wide, k));
  }
  CHECK(Rate::fromHz(10).period_ns == 100000000);
  CHECK(Rate::fromHz(0).everyTick());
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

TEST_CASE("WorkerPool runs every call of every wave exactly once, back-to-back waves included", "[core][sched]") {
  for (int threads : {2, 3}) {
    WorkerPool pool(threads);
    std::vector<std::atomic<int>> hits(64);
    std::atomic<int> bad_thread{0};
    for (int wave = 0; wave < 20000; ++wave) {
      size_t n = 2 + static_cast<size_t>(wave % 40);
      for (auto& h : hits) h = 0;
      pool.run(n, [&](size_t i, int t) {
        if (t < 0 || t >= threads) ++bad_thread;
        hits[i].fetch_add(1);
        // some waves do a little work, most none: workers that wake late find them done
        if (wave % 97 == 0) {
          volatile int sink = 0;
          for (int k = 0; k < 2000; ++k) sink = sink + k;
        }
      });
      for (size_t i = 0; i < n; ++i)
        if (hits[i].load() != 1) FAIL("wave " << wave << " call " << i << " ran " << hits[i].load() << " times");
      // nothing runs after run() returned
      for (size_t i = n; i < hits.size(); ++i) REQUIRE(hits[i].load() == 0);
    }
    CHECK(bad_thread == 0);
    auto busy = pool.busyNs();
    CHECK(busy.size() == static_cast<size_t>(threads));
  }
}

namespace {
struct QuietTicks : TickObserver {
  void beforePhases(int64_t) override {}
  bool afterTick(int64_t, uint64_t) override { return true; }
};
void spinFor(std::chrono::nanoseconds d) {
  const auto until = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < until) {
  }
}
int spin2ms(void*, const catsim_step_info_t*, char*, size_t) {
  spinFor(std::chrono::milliseconds(2));
  return 0;
}
int returnAtOnce(void*, const catsim_step_info_t*, char*, size_t) {
  return 0;
}
}  // namespace

TEST_CASE("The scheduler times every call (--stats) on the call clock, in nanoseconds of steady_clock",
          "[core][sched]") {
  // the call clock's ticks over a spin, in nanoseconds, are steady_clock's over the same spin
  // (each end read between two of steady_clock's, again when preempted between them)
  CallClock clock;
  CallClock::Mark m0, m1;
  clock.mark(m0);
  spinFor(std::chrono::milliseconds(20));
  clock.mark(m1);
  const double call_ns = static_cast<double>(m1.ticks - m0.ticks) * clock.nsPerTick();
  CHECK(call_ns == Approx(static_cast<double>(m1.ns - m0.ns)).epsilon(0.02));

  // a call of 2 ms counts 2 ms (never less, never more than the run's wall time); the call after
  // it, which returns at once, is not charged with it (its time runs from the end of the one before)
  Scheduler sched(1000000);
  Task spin;
  spin.name = "spin";
  spin.fn = spin2ms;
  spin.phase = 1;
  spin.order = 0;
  Task quick = spin;
  quick.name = "quick";
  quick.fn = returnAtOnce;
  quick.order = 1;
  sched.add(spin);
  sched.add(quick);
  RunLimits lim;
  lim.max_ticks = 10;
  lim.timed = true;
  QuietTicks ticks;
  const auto w0 = std::chrono::steady_clock::now();
  sched.run(lim, ticks);
  const auto wall_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - w0).count();
  auto st = sched.stats();
  REQUIRE(st.size() == 2);
  REQUIRE(st[0].first->name == "spin");
  CHECK(st[0].second.calls == 10);
  CHECK(st[1].second.calls == 10);
  CHECK(st[0].second.total_ns >= 10 * 2000000 * 0.99);
  CHECK(st[0].second.max_ns >= 2000000 * 0.99);
  CHECK(st[0].second.total_ns + st[1].second.total_ns <= wall_ns * 1.01);
  CHECK(st[1].second.total_ns < st[0].second.total_ns / 2);
}
