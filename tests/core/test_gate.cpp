// The gate of a host's channels: a tick on one thread takes no channel lock, and every other
// thread waits at the gate instead (core/bus/gate.hpp)
#include "bus/bus.hpp"
#include "bus/gate.hpp"
#include "sched/scheduler.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

using namespace catsim::core;

namespace {

struct QuietTicks : TickObserver {
  void beforePhases(int64_t) override {}
  bool afterTick(int64_t, uint64_t) override { return true; }
};

// what a task saw of its thread: solo, a tick thread
std::atomic<int> g_solo_calls{0}, g_lock_calls{0}, g_ticker_calls{0};
int recordThread(void*, const catsim_step_info_t*, char*, size_t) {
  (t_gate.solo ? g_solo_calls : g_lock_calls).fetch_add(1);
  if (t_gate.ticker) g_ticker_calls.fetch_add(1);
  return 0;
}

double valueOf(Bus::Sub& s, bool& got) {
  double v = -1;
  ChunkMeta m{};
  got = s.takeCopy(&v, sizeof v, false, &m);
  return v;
}

}  // namespace

TEST_CASE("a solo tick's channel operations and another thread's (queues that come and go, takes) exclude each other",
          "[core][bus]") {
  auto bus = Bus::host();
  const std::string type = "std_msgs/Float64";
  auto pub = bus->advertise("/gate/data", type, 1, sizeof(double));
  auto mine = bus->subscribe("/gate/data", type, 4, 0);    // the tick's own subscriber
  auto theirs = bus->subscribe("/gate/data", type, 4, 0);  // taken by the other thread
  constexpr int kTicks = 20000;
  std::atomic<bool> done{false};
  std::atomic<int> other_rounds{0};
  std::vector<double> seen;
  bool ordered = true;
  std::thread other([&] {
    // not a tick thread: each of its channel operations passes the gate
    double last = -1;
    while (!done.load()) {
      // a queue that comes and goes: the solo tick's publish walks the channel's queue list
      auto extra = bus->subscribe("/gate/data", type, 2, 1);
      bool got = false;
      double v = valueOf(*extra, got);
      if (got && v < 0) ordered = false;
      extra.reset();
      while (true) {
        v = valueOf(*theirs, got);
        if (!got) break;
        if (v <= last) ordered = false;
        last = v;
        seen.push_back(v);
      }
      other_rounds.fetch_add(1);
    }
  });
  int wrong = 0;
  {
    TickerScope ticker;
    auto& gate = bus->gate();
    for (int i = 0; i < kTicks; ++i) {
      gate.enterSolo();
      const double v = i;
      REQUIRE(pub->publishCopy(&v, sizeof v, sizeof v, i));
      bool got = false;
      if (valueOf(*mine, got) != v || !got) ++wrong;
      gate.leaveSolo();
      // now and then the other thread gets its turn at once (its wait is what the gate makes)
      if (i % 64 == 0) std::this_thread::yield();
    }
  }
  // the other thread has had turns during the ticks, not only after them
  const int rounds_during = other_rounds.load();
  done = true;
  other.join();
  CHECK(wrong == 0);
  CHECK(ordered);
  CHECK(rounds_during > 10);
  CHECK(!seen.empty());
  CHECK(seen.size() <= static_cast<size_t>(kTicks));
  CHECK(!t_gate.solo);
  CHECK(!t_gate.ticker);
}

TEST_CASE("a scheduler's ticks on one thread are solo, spread waves are not, and every call is on a tick thread",
          "[core][sched]") {
  auto bus = Bus::host();
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    g_solo_calls = g_lock_calls = g_ticker_calls = 0;
    Scheduler sched(1000000);
    sched.setThreads(threads);
    sched.setGate(&bus->gate());
    if (threads > 1) sched.setAlwaysParallel();
    for (int i = 0; i < 8; ++i) {
      Task t;
      t.name = "t" + std::to_string(i);
      t.fn = recordThread;
      t.phase = 1;
      t.order = i;
      sched.add(t);
    }
    RunLimits lim;
    lim.max_ticks = 50;
    QuietTicks ticks;
    sched.run(lim, ticks);
    CHECK(g_solo_calls + g_lock_calls == 8 * 50);
    CHECK(g_ticker_calls == 8 * 50);
    if (threads == 1) {
      CHECK(g_lock_calls == 0);
    } else {
      // told to spread, no tick is solo (a wave too small to be worth spreading runs on the
      // scheduler's thread, which then takes the channels' locks)
      CHECK(g_solo_calls == 0);
    }
  }
  // outside run() the caller is no tick thread
  CHECK(!t_gate.ticker);
}
