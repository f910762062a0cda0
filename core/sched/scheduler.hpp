// The lock-step scheduler: owns simulation time and runs every instance's hook
// at its rate, phase by phase, in a fixed order.
//
// Each tick advances sim time by one step, then runs the due tasks of
// pre_step, step and post_step; within a phase by priority, then scenario
// order. A task with a rate runs at the first tick at or after each due time
// (exact integer due times, see rate.hpp); one without runs every tick.
//
// Every core works: within a phase, consecutive tasks of one priority that share
// no channel (none reads what another writes, no two write one channel) form a
// wave, and a wave's due tasks run at once on a worker pool. What they publish
// lands on distinct channels, so every subscriber sees the same messages in the
// same order whatever the thread count or finishing order: --threads 1 and
// --threads 8 give the same bytes. A wave goes to the pool only when its due tasks
// take long enough (their measured time) to be worth waking another thread for.
#pragma once

#include "call_clock.hpp"
#include "rate.hpp"
#include "workers.hpp"

#include <catsim/abi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace catsim::core {

class ChannelGate;

/// why a run ended
enum class StopReason { kDuration, kTicks, kSignal, kRequested, kPluginError, kPredicate };

/// one instance's hook, as the host hands it to the scheduler
struct Task {
  std::string name;   ///< the instance, for --stats
  std::string label;  ///< "plugin NAME (MANIFEST, FILE:LINE:COL)", for the failure line
  catsim_step_fn fn{nullptr};
  void* self{nullptr};
  int phase{0};  ///< 0 pre_step, 1 step, 2 post_step
  int priority{0};
  size_t order{0};  ///< position in the scenario
  Rate rate;
  /// the channels it subscribes to and publishes on (resolved names), so tasks that do not
  /// share a channel can run at once; `reads_all`: it subscribes to every channel
  std::vector<std::string> reads, writes;
  bool reads_all{false};
  /// runs_on: the count of messages published inside the host on the channel whose messages
  /// run it (nullptr: none). It runs when the count changed since its last run, and every
  /// 16th tick (messages from other processes, which the host cannot count, arrive that way)
  const uint64_t* trigger{nullptr};
  /// lines its hook will touch (its object, its channels' ports, queues and chunks), prefetched
  /// while the task before it runs: a thousand cars' channels do not stay in the cache from
  /// one tick to the next. Owned by the host, refreshed between ticks, then hotChanged()
  /// (nullptr: none)
  const std::vector<const void*>* hot{nullptr};
};

/// figures for --stats, per task
struct TaskStats {
  uint64_t calls{0};
  int64_t total_ns{0}, max_ns{0};  // in the scheduler: CallClock ticks; stats() gives nanoseconds
};

/// what the host does around each tick
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  /// before the phases of the tick that reaches `sim_ns` (the host publishes /clock here)
  virtual void beforePhases(int64_t sim_ns) = 0;
  /// after the tick; return false to end the run (a plugin asked to stop)
  virtual bool afterTick(int64_t sim_ns, uint64_t iteration) = 0;
  /// after afterTick: true when the pacing starts afresh from now (after a pause), with
  /// `rtf` (changed or not; nullopt: as fast as possible)
  virtual bool repace(std::optional<double>& rtf) {
    (void)rtf;
    return false;
  }
  /// the pacing's wait for the wall time `until` (a real-time factor): returns early, true,
  /// when the pacing must start afresh (a control message came; repace() is then asked), or
  /// false at `until` or on a stop. The host waits on its wake-up, not in slices.
  virtual bool pace(std::chrono::steady_clock::time_point until) {
    std::this_thread::sleep_until(until);
    return false;
  }
};

struct RunLimits {
  int64_t end_ns{INT64_MAX};                    ///< no tick goes past this sim time
  std::optional<uint64_t> max_ticks;            ///< at most this many ticks in this call
  std::optional<double> rtf;                    ///< pace at this real-time factor; nullopt: as fast as possible
  bool timed{false};                            ///< measure every call (--stats)
  const std::atomic<int>* stop{nullptr};        ///< non-zero: stop after the current tick (a signal)
  const std::atomic<int>* stop_too{nullptr};    ///< the same (a caller's stop)
  const std::function<bool()>* until{nullptr};  ///< true after a tick: stop there (kPredicate)
};

class Scheduler {
 public:
  explicit Scheduler(int64_t step_ns) : step_ns_(step_ns) {}

  /// adds a task (before the first run)
  void add(Task t);
  /// runs waves on `threads` threads (1: all in the calling thread)
  void setThreads(int threads);
  /// the door to the host's channels: a tick that runs on this thread alone holds it (and takes
  /// no channel lock). None: every tick takes the locks
  void setGate(ChannelGate* gate) { gate_ = gate; }
  /// no probe: every wave that is worth spreading is spread (the probe may choose one thread)
  void setAlwaysParallel() {
    probe_at_ = UINT64_MAX / 2;
    serial_only_ = false;
  }
  [[nodiscard]] int threads() const { return pool_ ? pool_->threads() : 1; }
  /// busy wall time of each thread in waves that ran in parallel, ns
  [[nodiscard]] std::vector<int64_t> threadBusyNs() const;
  /// waves that went to the pool, and the wall time they took, ns
  [[nodiscard]] uint64_t parallelWaves() const { return parallel_waves_; }
  [[nodiscard]] int64_t parallelWallNs() const { return parallel_wall_ns_; }
  /// the waves of a phase, as task names (for tests and --stats)
  [[nodiscard]] std::vector<std::vector<std::string>> waves(int phase);
  /// runs fn(arg, begin, end) over [0, n) in one block per thread (each of at least `grain`
  /// indices), block b on thread b, and returns when all have returned; at once, whole, in the
  /// caller when the tick keeps to one thread (--threads 1, the probe's verdict or its serial
  /// window, a call from inside a spread wave, too few indices)
  void parallelFor(size_t n, size_t grain, void (*fn)(void*, size_t, size_t), void* arg);
  /// runs ticks until a limit, a stop, a failure or the observer says so
  StopReason run(const RunLimits& limits, TickObserver& observer);
  /// the tasks' hot lists (Task::hot) changed: read them again (between ticks)
  void hotChanged() { hot_stale_ = true; }

  [[nodiscard]] int64_t simTimeNs() const { return sim_ns_; }
  [[nodiscard]] int64_t stepNs() const { return step_ns_; }
  [[nodiscard]] uint64_t iteration() const { return iteration_; }
  /// tasks added
  [[nodiscard]] size_t size() const { return phases_[0].size() + phases_[1].size() + phases_[2].size(); }
  /// the one line a failed hook left
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// every task with its figures, in scenario order
  [[nodiscard]] std::vector<std::pair<const Task*, TaskStats>> stats() const;
  /// wall and sim time spent in run() so far
  [[nodiscard]] double wallSeconds() const { return wall_s_; }
  [[nodiscard]] int64_t simRunNs() const { return sim_run_ns_; }

 private:
  struct Slot {
    // the task's hot lines, as copied into hot_[phase] (in run order, so that reading the list
    // of the next task is not a miss of its own)
    const void* const* hot_p{nullptr};
    uint32_t hot_n{0};
    Task task;
    int64_t due_ns{0};
    int64_t k{0};
    int64_t last_run_ns{0};
    TaskStats stats;
    int rc{0};
    uint64_t trigger_seen{UINT64_MAX};
    std::string err;  // the line a failed hook left (parallel waves keep one each)
  };
  void order();
  bool runPhase(int phase, bool timed);
  /// due now: its time has come and, with a trigger, something arrived
  [[nodiscard]] bool due(const Slot& s) const {
    return sim_ns_ >= s.due_ns && (!s.task.trigger || *s.task.trigger != s.trigger_seen || (iteration_ & 15) == 0);
  }
  /// runs one slot's hook; timed: `clock` holds a reading taken just before, and the one after
  /// the call when it returns (a sequence of calls reads the clock once a call)
  void runSlot(Slot& s, bool timed, int64_t& clock, char* err, size_t errlen);
  CallClock call_clock_;

  int64_t step_ns_;
  int64_t sim_ns_{0};
  uint64_t iteration_{0};
  std::vector<Slot> phases_[3];
  std::vector<const void*> hot_[3];  // every slot's hot lines of a phase, one after another
  bool hot_stale_{true};
  void copyHot();
  struct Wave {
    size_t begin, end;      // slot range
    double ns_per_task{0};  // wall time a due task of it takes (a running average)
  };
  std::vector<Wave> waves_[3];
  // with threads: whether waves that could run on every thread do. Plugins that mostly pass
  // messages run slower spread over cores (their caches trade the channels back and forth,
  // and the plugins after them pay too), so now and then 32 ticks run 8 on one thread, 8 spread
  // and again, and the way of the faster median tick is kept (either way gives the same outputs;
  // a way a quarter faster over the first two blocks is kept at once, after 16 ticks).
  // The probe comes 256 ticks after the last; each time one thread wins again, twice as late
  // (up to 16384 ticks): its spread ticks cost a run that stays on one thread
  bool serial_only_{true};     // till the first probe: the first ticks (which make the channels' chunks) on one thread
  int64_t probe_ns_[2][14]{};  // [0]: waves spread, [1]: one thread: the ticks of this cycle's window
  uint64_t probe_at_{32};      // the tick the next probe's window starts at
  uint64_t probe_gap_{256};    // ticks from one probe to the next
  std::vector<Slot*> due_;
  uint64_t parallel_waves_{0};
  int64_t parallel_wall_ns_{0};
  std::unique_ptr<WorkerPool> pool_;
  ChannelGate* gate_{nullptr};
  bool ordered_{false};
  std::string failure_;
  double wall_s_{0};
  int64_t sim_run_ns_{0};
};

}  // namespace catsim::core
