#include "scheduler.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace catsim::core {

void Scheduler::add(Task t) {
  int ph = std::clamp(t.phase, 0, 2);
  phases_[ph].push_back(Slot{std::move(t), 0, 0, 0, {}});
  ordered_ = false;
}

void Scheduler::order() {
  for (auto& ph : phases_)
    std::stable_sort(ph.begin(), ph.end(), [](const Slot& a, const Slot& b) {
      if (a.task.priority != b.task.priority) return a.task.priority < b.task.priority;
      return a.task.order < b.task.order;
    });
  ordered_ = true;
}

bool Scheduler::runPhase(std::vector<Slot>& slots, bool timed) {
  char err[CATSIM_ERROR_LENGTH];
  for (Slot& s : slots) {
    if (sim_ns_ < s.due_ns) continue;
    catsim_step_info_t info{sim_ns_, sim_ns_ - s.last_run_ns, iteration_, 0};
    s.last_run_ns = sim_ns_;
    // the next due time after now, on the exact grid
    if (!s.task.rate.everyTick()) {
      do s.due_ns = dueTime(s.task.rate, ++s.k);
      while (s.due_ns <= sim_ns_);
    }
    err[0] = '\0';
    int rc;
    if (timed) {
      auto t0 = std::chrono::steady_clock::now();
      rc = s.task.fn(s.task.self, &info, err, sizeof err);
      int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
      s.stats.total_ns += ns;
      s.stats.max_ns = std::max(s.stats.max_ns, ns);
    } else {
      rc = s.task.fn(s.task.self, &info, err, sizeof err);
    }
    ++s.stats.calls;
    if (rc != 0) {
      static const char* kHook[] = {"preStep", "step", "postStep"};
      char t[32];
      std::snprintf(t, sizeof t, "%.3f", static_cast<double>(sim_ns_) * 1e-9);
      failure_ = s.task.label + " failed in " + kHook[std::clamp(s.task.phase, 0, 2)] + " at t=" + t + " s: " + err;
      return false;
    }
  }
  return true;
}

StopReason Scheduler::run(const RunLimits& lim, TickObserver& obs) {
  if (!ordered_) order();
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const int64_t sim_start = sim_ns_;
  uint64_t ticks = 0;
  StopReason why = StopReason::kDuration;
  for (;;) {
    if (sim_ns_ > lim.end_ns - step_ns_) {
      why = StopReason::kDuration;
      break;
    }
    if (lim.max_ticks && ticks >= *lim.max_ticks) {
      why = StopReason::kTicks;
      break;
    }
    if (lim.stop && lim.stop->load(std::memory_order_relaxed)) {
      why = StopReason::kSignal;
      break;
    }
    sim_ns_ += step_ns_;
    ++iteration_;
    ++ticks;
    obs.beforePhases(sim_ns_);
    if (!runPhase(phases_[0], lim.timed) || !runPhase(phases_[1], lim.timed) || !runPhase(phases_[2], lim.timed)) {
      why = StopReason::kPluginError;
      break;
    }
    if (!obs.afterTick(sim_ns_, iteration_)) {
      why = StopReason::kRequested;
      break;
    }
    if (lim.rtf) {
      auto target =
          started + std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>(sim_ns_ - sim_start) / *lim.rtf));
      if (target > Clock::now()) std::this_thread::sleep_until(target);
    }
  }
  wall_s_ += std::chrono::duration<double>(Clock::now() - started).count();
  sim_run_ns_ += sim_ns_ - sim_start;
  return why;
}

std::vector<std::pair<const Task*, TaskStats>> Scheduler::stats() const {
  std::vector<std::pair<const Task*, TaskStats>> out;
  for (auto& ph : phases_)
    for (auto& s : ph) out.emplace_back(&s.task, s.stats);
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.first->order < b.first->order; });
  return out;
}

}  // namespace catsim::core
