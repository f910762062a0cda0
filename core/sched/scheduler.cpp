#include "scheduler.hpp"

#include "../bus/gate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <thread>

namespace catsim::core {

void Scheduler::add(Task t) {
  int ph = std::clamp(t.phase, 0, 2);
  Slot s;
  s.task = std::move(t);
  phases_[ph].push_back(std::move(s));
  ordered_ = false;
  hot_stale_ = true;
}

void Scheduler::setThreads(int threads) {
  pool_ = threads > 1 ? std::make_unique<WorkerPool>(threads) : nullptr;
}

std::vector<int64_t> Scheduler::threadBusyNs() const {
  return pool_ ? pool_->busyNs() : std::vector<int64_t>{};
}

void Scheduler::order() {
  for (int p = 0; p < 3; ++p) {
    auto& ph = phases_[p];
    std::stable_sort(ph.begin(), ph.end(), [](const Slot& a, const Slot& b) {
      if (a.task.priority != b.task.priority) return a.task.priority < b.task.priority;
      return a.task.order < b.task.order;
    });
    // waves: runs of one priority whose tasks share no channel
    waves_[p].clear();
    std::set<std::string> reads, writes;
    bool reads_all = false;
    size_t begin = 0;
    for (size_t i = 0; i < ph.size(); ++i) {
      const Task& t = ph[i].task;
      bool conflict =
          i > begin && (t.priority != ph[begin].task.priority || t.reads_all || (reads_all && !t.writes.empty()));
      for (auto& w : t.writes) conflict |= reads.count(w) > 0 || writes.count(w) > 0;
      for (auto& r : t.reads) conflict |= writes.count(r) > 0;
      if (conflict) {
        waves_[p].push_back({begin, i});
        begin = i;
        reads.clear(), writes.clear();
        reads_all = false;
      }
      reads.insert(t.reads.begin(), t.reads.end());
      writes.insert(t.writes.begin(), t.writes.end());
      reads_all |= t.reads_all;
    }
    if (begin < ph.size()) waves_[p].push_back({begin, ph.size()});
  }
  ordered_ = true;
  hot_stale_ = true;  // the slots moved
}

std::vector<std::vector<std::string>> Scheduler::waves(int phase) {
  if (!ordered_) order();
  std::vector<std::vector<std::string>> out;
  for (auto& [b, e, ns] : waves_[phase]) {
    out.emplace_back();
    for (size_t i = b; i < e; ++i) out.back().push_back(phases_[phase][i].task.name);
  }
  return out;
}

namespace {
// the lines a task will touch, asked for while the one before it runs. In asm: GCC 12 drops
// a loop of __builtin_prefetch alone here as having no effect (the built library held no
// prefetch instruction at all)
template <class Slot>
inline void prefetch(const Slot& s) {
  for (uint32_t k = 0; k < s.hot_n; ++k) {
    const void* p = s.hot_p[k];
#if defined(__x86_64__) || defined(__i386__)
    asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#else
    __builtin_prefetch(p, 1, 3);
    asm volatile("" : : "r"(p) : "memory");
#endif
  }
}
}  // namespace

void Scheduler::copyHot() {
  for (int p = 0; p < 3; ++p) {
    auto& flat = hot_[p];
    flat.clear();
    for (auto& s : phases_[p]) {
      s.hot_n = s.task.hot ? static_cast<uint32_t>(s.task.hot->size()) : 0;
      if (s.hot_n) flat.insert(flat.end(), s.task.hot->begin(), s.task.hot->end());
    }
    // the pointers once the array holds every list (it may move as it grows)
    const void* const* at = flat.data();
    for (auto& s : phases_[p]) s.hot_p = at, at += s.hot_n;
  }
  hot_stale_ = false;
}

void Scheduler::runSlot(Slot& s, bool timed, int64_t& clock, char* err, size_t errlen) {
  catsim_step_info_t info{sim_ns_, sim_ns_ - s.last_run_ns, iteration_, 0};
  s.last_run_ns = sim_ns_;
  if (s.task.trigger) s.trigger_seen = *s.task.trigger;
  // the next due time after now, on the exact grid
  if (!s.task.rate.everyTick()) {
    do s.due_ns = dueTime(s.task.rate, ++s.k);
    while (s.due_ns <= sim_ns_);
  }
  err[0] = '\0';
  if (timed) {
    const int64_t t0 = clock;
    s.rc = s.task.fn(s.task.self, &info, err, errlen);
    clock = call_clock_.now();
    s.stats.total_ns += clock - t0;
    s.stats.max_ns = std::max(s.stats.max_ns, clock - t0);
  } else {
    s.rc = s.task.fn(s.task.self, &info, err, errlen);
  }
  ++s.stats.calls;
}

void Scheduler::parallelFor(size_t n, size_t grain, void (*fn)(void*, size_t, size_t), void* arg) {
  const size_t threads = pool_ ? static_cast<size_t>(pool_->threads()) : 1;
  const size_t blocks = std::min(threads, n / std::max<size_t>(grain, 1));
  if (blocks < 2 || serial_only_) {
    fn(arg, 0, n);
    return;
  }
  // from inside a spread wave (or another thread) the pool runs the blocks at once, here
  pool_->run(blocks, [&](size_t b, int) { fn(arg, b * n / blocks, (b + 1) * n / blocks); });
}

bool Scheduler::runPhase(int phase, bool timed) {
  static const char* kHook[] = {"preStep", "step", "postStep"};
  auto& slots = phases_[phase];
  char err[CATSIM_ERROR_LENGTH];
  auto failed = [&](Slot& s, const char* why) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", static_cast<double>(sim_ns_) * 1e-9);
    failure_ = s.task.label + " failed in " + kHook[phase] + " at t=" + t + " s: " + why;
    return false;
  };
  // timed: the clock is read once a call in a sequence of calls (a call's time runs from the
  // end of the one before)
  int64_t clock = 0;
  for (auto& wave : waves_[phase]) {
    const size_t b = wave.begin, e = wave.end;
    if (!pool_ || e - b < 2) {
      if (timed) clock = call_clock_.now();
      for (size_t i = b; i < e; ++i) {
        Slot& s = slots[i];
        if (!due(s)) continue;
        if (i + 1 < e) prefetch(slots[i + 1]);
        runSlot(s, timed, clock, err, sizeof err);
        if (s.rc != 0) return failed(s, err);
      }
      continue;
    }
    due_.clear();
    for (size_t i = b; i < e; ++i)
      if (due(slots[i])) due_.push_back(&slots[i]);
    if (due_.size() < 2) {
      if (timed) clock = call_clock_.now();
      for (Slot* s : due_) {
        runSlot(*s, timed, clock, err, sizeof err);
        if (s->rc != 0) return failed(*s, err);
      }
      continue;
    }
    const size_t n_due = due_.size();
    // waking another thread costs some 10 us: worth it for a wave of real work only
    constexpr double kParallelNs = 40000;
    auto t0 = std::chrono::steady_clock::now();
    bool parallel = !serial_only_ && wave.ns_per_task * static_cast<double>(due_.size()) >= kParallelNs;
    if (parallel) {
      pool_->run(due_.size(), [&](size_t i, int) {
        if (i + 1 < n_due) prefetch(*due_[i + 1]);
        char own[CATSIM_ERROR_LENGTH];
        int64_t own_clock = timed ? call_clock_.now() : 0;
        runSlot(*due_[i], timed, own_clock, own, sizeof own);
        if (due_[i]->rc != 0) due_[i]->err = own;
      });
    } else {
      if (timed) clock = call_clock_.now();
      for (size_t i = 0; i < n_due; ++i) {
        Slot* s = due_[i];
        if (i + 1 < n_due) prefetch(*due_[i + 1]);
        runSlot(*s, timed, clock, err, sizeof err);
        if (s->rc != 0) return failed(*s, err);
      }
    }
    double ns = static_cast<double>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
    if (parallel) ++parallel_waves_, parallel_wall_ns_ += static_cast<int64_t>(ns);
    double per = (parallel ? ns * pool_->threads() : ns) / static_cast<double>(due_.size());
    wave.ns_per_task = wave.ns_per_task == 0 ? per : 0.9 * wave.ns_per_task + 0.1 * per;
    // a failure is reported for the first failing task in scenario order, whoever finished first
    for (Slot* s : due_)
      if (s->rc != 0) return failed(*s, s->err.c_str());
  }
  return true;
}

StopReason Scheduler::run(const RunLimits& lim, TickObserver& obs) {
  if (!ordered_) order();
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const int64_t sim_start = sim_ns_;
  auto pace_wall = started;
  int64_t pace_sim = sim_ns_;
  std::optional<double> rtf = lim.rtf;
  uint64_t ticks = 0;
  StopReason why = StopReason::kDuration;
  TickerScope ticker;  // this thread's channel locks need no gate
  for (;;) {
    if (sim_ns_ > lim.end_ns - step_ns_) {
      why = StopReason::kDuration;
      break;
    }
    if (lim.max_ticks && ticks >= *lim.max_ticks) {
      why = StopReason::kTicks;
      break;
    }
    if ((lim.stop && lim.stop->load(std::memory_order_relaxed)) ||
        (lim.stop_too && lim.stop_too->load(std::memory_order_relaxed))) {
      why = StopReason::kSignal;
      break;
    }
    sim_ns_ += step_ns_;
    ++iteration_;
    ++ticks;
    obs.beforePhases(sim_ns_);
    // the probe's window (see serial_only_): 32 ticks, 8 on one thread, 8 spread, and again, so
    // that a machine whose load drifts over the window weighs on both alike
    const uint64_t pos = iteration_ - probe_at_;  // wraps to a large number before the window
    const bool probing = pool_ && pos < 32;
    const bool serial_block = (pos / 8) % 2 == 0;
    bool decided_serial = serial_only_;
    if (probing) serial_only_ = serial_block;
    const auto tick_start = probing ? Clock::now() : Clock::time_point{};
    if (hot_stale_) copyHot();
    bool phases_ok;
    {
      // a tick on this thread alone (no workers, or the probe's verdict or its serial block):
      // no other thread touches a channel till its end, and no channel lock is taken
      SoloTick solo(!pool_ || serial_only_ ? gate_ : nullptr);
      phases_ok = runPhase(0, lim.timed) && runPhase(1, lim.timed) && runPhase(2, lim.timed);
    }
    if (!phases_ok) {
      why = StopReason::kPluginError;
      break;
    }
    if (probing) {
      // a block's first tick pays for the change of way (the caches follow the plugins): not counted
      if (pos % 8 != 0)
        probe_ns_[serial_block ? 1 : 0][(pos / 16) * 7 + pos % 8 - 1] =
            std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - tick_start).count();
      serial_only_ = decided_serial;
      // the median tick of each way: a tick another process preempted does not decide
      auto median = [](int64_t* v, size_t n) {
        std::nth_element(v, v + n / 2, v + n);
        return v[n / 2];
      };
      auto decide = [&](bool serial_won) {
        probe_gap_ = serial_won && serial_only_ ? std::min<uint64_t>(2 * probe_gap_, 16384) : 256;
        serial_only_ = serial_won;
        probe_at_ += probe_gap_;  // the next window, probe_gap_ ticks after this one began
      };
      if (pos == 15) {
        // after one block of each way, a way a quarter faster decides at once: the other way's
        // second block would cost its ticks again (spread ticks on a core another tenant
        // shares took twice as long: two windows cost a 600-tick run a tenth)
        int64_t first[2][7];
        std::copy_n(probe_ns_[0], 7, first[0]);
        std::copy_n(probe_ns_[1], 7, first[1]);
        const int64_t spread = median(first[0], 7), serial = median(first[1], 7);
        if (4 * spread > 5 * serial || 4 * serial > 5 * spread) decide(serial < spread);
      } else if (pos == 31) {
        decide(median(probe_ns_[1], 14) < median(probe_ns_[0], 14));
      }
    }
    if (!obs.afterTick(sim_ns_, iteration_)) {
      why = StopReason::kRequested;
      break;
    }
    if (lim.until && (*lim.until)()) {
      why = StopReason::kPredicate;
      break;
    }
    if (obs.repace(rtf)) {
      pace_wall = Clock::now();
      pace_sim = sim_ns_;
    }
    if (rtf) {
      // the wall time this tick is due at; a signal or a control message (pause, another rtf)
      // ends the wait at once, however slow the pace
      auto target =
          pace_wall + std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>(sim_ns_ - pace_sim) / *rtf));
      if (target > Clock::now() && obs.pace(target) && obs.repace(rtf)) {
        pace_wall = Clock::now();
        pace_sim = sim_ns_;
      }
    }
  }
  wall_s_ += std::chrono::duration<double>(Clock::now() - started).count();
  sim_run_ns_ += sim_ns_ - sim_start;
  return why;
}

std::vector<std::pair<const Task*, TaskStats>> Scheduler::stats() const {
  std::vector<std::pair<const Task*, TaskStats>> out;
  const double ns_per_tick = call_clock_.nsPerTick();
  auto ns = [&](int64_t ticks) { return static_cast<int64_t>(std::llround(static_cast<double>(ticks) * ns_per_tick)); };
  for (auto& ph : phases_)
    for (auto& s : ph) out.emplace_back(&s.task, TaskStats{s.stats.calls, ns(s.stats.total_ns), ns(s.stats.max_ns)});
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.first->order < b.first->order; });
  return out;
}

}  // namespace catsim::core
