// World control: what /catsim/control asks of a running host (pause, resume, step N ticks,
// pace at another real-time factor), kept apart from the run itself as gz-sim keeps
// WorldControl apart from its runner. Messages wake the run thread at once (Wake), so a
// paused host and one pacing at the slowest rtf answer a command or a signal without polling.
#pragma once

#include "../bus/bus.hpp"
#include "wake.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

namespace catsim::core {

/// the ranges of /catsim/control's fields: those of --rtf, and at most 1e9 ticks a step
inline constexpr double kMinRtf = 1e-3, kMaxRtf = 1e6;
inline constexpr uint32_t kMaxControlSteps = 1000000000;

class WorldControl {
 public:
  /// takes the messages of `control` (a subscription of /catsim/control); `stop` ends every
  /// wait (a signal, Host::stop); `quiet`: no info lines
  WorldControl(std::unique_ptr<Bus::Sub> control, const std::atomic<int>& stop, const std::atomic<int>& stop_too,
               bool quiet);
  ~WorldControl();

  /// after a tick that reached `sim_ns`: takes what came, counts a step down, and waits
  /// while paused
  void afterTick(int64_t sim_ns);
  /// the pacing's wait for the wall time `until`: returns early, true, when the pacing must
  /// restart (a control message changed the rtf, a pause ended); false at `until` or a stop
  bool pace(std::chrono::steady_clock::time_point until, int64_t sim_ns);
  /// after afterTick or pace: true when the pacing starts afresh from now, with `rtf`
  bool repace(std::optional<double>& rtf);
  [[nodiscard]] bool paused() const { return paused_; }
  /// pauses or resumes from the embedding API (as a control message would)
  void setPaused(bool paused) { paused_ = paused; }
  /// before a run's ticks: waits while paused (a host started paused)
  void holdWhilePaused(int64_t sim_ns) {
    take(sim_ns);
    waitWhilePaused(sim_ns);
  }
  /// the run thread's wake (posted by control messages and signals)
  Wake& wake() { return wake_; }

 private:
  void take(int64_t sim_ns);
  void waitWhilePaused(int64_t sim_ns);
  [[nodiscard]] bool stopped() const { return stop_.load() != 0 || stop_too_.load() != 0; }

  std::unique_ptr<Bus::Sub> control_;
  const std::atomic<int>& stop_;
  const std::atomic<int>& stop_too_;
  bool quiet_;
  Wake wake_;
  bool paused_{false}, repace_{false};
  uint64_t steps_left_{0};  // step N: ticks to run before pausing again
  std::optional<std::optional<double>> new_rtf_;
};

}  // namespace catsim::core
