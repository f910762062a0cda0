// Inside core: who may skip a local channel's lock (see ChannelGate). The bus, the scheduler
// and its workers include it.
#pragma once

#include <atomic>
#include <mutex>
#include <thread>

namespace catsim::core {

/// what the calling thread is to its host's channels
struct GateThread {
  bool solo{false};    ///< runs a tick of its host alone (ChannelGate::enterSolo): takes no channel lock
  bool ticker{false};  ///< one of a host's tick threads (its scheduler's, its workers): takes channel locks only
};
// initial-exec: one load off the thread pointer (a lock's first question, some fifteen times a
// car and tick), where the shared library's default model calls __tls_get_addr
extern thread_local constinit GateThread t_gate __attribute__((tls_model("initial-exec")));

/// The door to a host's channels. A channel's lock costs an atomic exchange, which on x86 also
/// waits for every store before it: a thousand-car ring takes some fifteen a car and tick, and
/// they weigh a twentieth of the tick. A tick that runs on one thread needs none of them, as
/// long as no other thread touches a channel meanwhile, so:
///  - the scheduler's thread holds the gate for each tick it runs alone (enterSolo/leaveSolo)
///    and takes no channel lock meanwhile;
///  - a host's tick threads otherwise (its workers in a spread wave, its thread between the
///    phases) take the channels' locks alone, as before: those threads never run beside a
///    solo tick of the same host;
///  - every other thread (the broker's listener and gateway, an embedder between its steps)
///    holds the gate around each channel lock it takes, so it waits for a solo tick to end.
/// A tick's threads touch only their own host's channels (a plugin sees no other host's).
class ChannelGate {
 public:
  /// the calling thread runs a tick alone until leaveSolo; threads waiting at the gate go first
  void enterSolo() {
    while (wanted_.load(std::memory_order_acquire) != 0) std::this_thread::yield();
    world_.lock();
    t_gate.solo = true;
  }
  void leaveSolo() {
    t_gate.solo = false;
    world_.unlock();
  }
  /// around a channel lock of a thread that is not one of the host's tick threads (nests)
  void enterOther() {
    wanted_.fetch_add(1, std::memory_order_acq_rel);
    world_.lock();
    wanted_.fetch_sub(1, std::memory_order_release);
  }
  void leaveOther() { world_.unlock(); }

 private:
  std::recursive_mutex world_;
  std::atomic<int> wanted_{0};
};

/// the calling thread is one of a host's tick threads while it lives
class TickerScope {
 public:
  TickerScope() : was_(t_gate.ticker) { t_gate.ticker = true; }
  ~TickerScope() { t_gate.ticker = was_; }
  TickerScope(const TickerScope&) = delete;
  TickerScope& operator=(const TickerScope&) = delete;

 private:
  bool was_;
};

/// a tick on the calling thread alone while it lives (no gate: a tick that takes the locks)
class SoloTick {
 public:
  explicit SoloTick(ChannelGate* gate) : gate_(gate) {
    if (gate_) gate_->enterSolo();
  }
  ~SoloTick() {
    if (gate_) gate_->leaveSolo();
  }
  SoloTick(const SoloTick&) = delete;
  SoloTick& operator=(const SoloTick&) = delete;

 private:
  ChannelGate* gate_;
};

/// a solo tick's pause: the gate opens while the tick thread waits on another thread (a
/// message from another process comes in through the listener, which takes channel locks)
class SoloPause {
 public:
  explicit SoloPause(ChannelGate* gate) : gate_(t_gate.solo ? gate : nullptr) {
    if (gate_) gate_->leaveSolo();
  }
  ~SoloPause() {
    if (gate_) gate_->enterSolo();
  }
  SoloPause(const SoloPause&) = delete;
  SoloPause& operator=(const SoloPause&) = delete;

 private:
  ChannelGate* gate_;
};

}  // namespace catsim::core
