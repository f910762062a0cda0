#include "world_control.hpp"

#include "../bus/protocol.hpp"

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/text.hpp>

#include <cstdio>
#include <cstring>
#include <string>

namespace catsim::core {

WorldControl::WorldControl(std::unique_ptr<Bus::Sub> control, const std::atomic<int>& stop,
                           const std::atomic<int>& stop_too, bool quiet)
    : control_(std::move(control)), stop_(stop), stop_too_(stop_too), quiet_(quiet) {
  WakeRegistry::add(&wake_);
  // a message for the host wakes its run thread, however it waits
  control_->onArrival([this] { wake_.post(); });
}

WorldControl::~WorldControl() {
  WakeRegistry::remove(&wake_);
  control_.reset();
}

void WorldControl::take(int64_t sim_ns) {
  const void* p = nullptr;
  ChunkMeta meta;
  while (control_->take(&p, &meta)) {
    msg::catsim_msgs::Control c{};
    bool whole = meta.used >= sizeof c;
    if (whole) std::memcpy(&c, p, sizeof c);
    control_->release(p);
    // every field is ranged as its command-line twin is; anything else is one warning
    std::string refused;
    if (!whole)
      refused = "a message of " + std::to_string(meta.used) + " bytes, not a catsim_msgs/Control";
    else if (c.command == msg::catsim_msgs::Control::kStep && (c.steps < 1 || c.steps > kMaxControlSteps))
      refused = "step needs steps from 1 to " + std::to_string(kMaxControlSteps) + ", got " + std::to_string(c.steps);
    else if (c.command == msg::catsim_msgs::Control::kRtf && !(c.rtf == 0 || (c.rtf >= kMinRtf && c.rtf <= kMaxRtf)))
      refused = "rtf needs 0 (as fast as possible) or a factor from 0.001 to 1e6, got " + msg::formatDouble(c.rtf);
    else if (c.command < msg::catsim_msgs::Control::kPause || c.command > msg::catsim_msgs::Control::kRtf)
      refused = "unknown command " + std::to_string(c.command) + " (1 pause, 2 resume, 3 step, 4 rtf)";
    if (!refused.empty()) {
      std::fprintf(stderr, "catsim-host: warning: %s: %s; ignored\n", kControlTopic, refused.c_str());
      continue;
    }
    const char* what = nullptr;
    char line[96];
    switch (c.command) {
      case msg::catsim_msgs::Control::kPause:
        if (!paused_) what = "paused";
        paused_ = true;
        steps_left_ = 0;
        break;
      case msg::catsim_msgs::Control::kResume:
        if (paused_) what = "resumed";
        paused_ = false;
        steps_left_ = 0;
        break;
      case msg::catsim_msgs::Control::kStep:
        paused_ = false;
        steps_left_ = c.steps;
        break;
      default:  // kRtf
        new_rtf_ = c.rtf > 0 ? std::optional<double>(c.rtf) : std::nullopt;
        std::snprintf(line, sizeof line, "real-time factor %s", c.rtf > 0 ? std::to_string(c.rtf).c_str() : "max");
        what = line;
        break;
    }
    if (what && !quiet_)
      std::fprintf(stderr, "[info] %s at %.3f s of sim time (%s)\n", what, static_cast<double>(sim_ns) * 1e-9,
                   kControlTopic);
  }
}

void WorldControl::waitWhilePaused(int64_t sim_ns) {
  if (!paused_) return;
  repace_ = true;
  while (paused_ && !stopped()) {
    // until a message (or a signal) wakes the run thread; a minute at most, to look again
    wake_.waitUntil(std::chrono::steady_clock::now() + std::chrono::minutes(1));
    take(sim_ns);
  }
}

void WorldControl::afterTick(int64_t sim_ns) {
  take(sim_ns);
  if (steps_left_ > 0 && --steps_left_ == 0) paused_ = true;
  waitWhilePaused(sim_ns);
}

bool WorldControl::pace(std::chrono::steady_clock::time_point until, int64_t sim_ns) {
  while (!stopped() && wake_.waitUntil(until)) {
    take(sim_ns);
    waitWhilePaused(sim_ns);
    if (repace_ || new_rtf_) return true;
  }
  return false;
}

bool WorldControl::repace(std::optional<double>& rtf) {
  bool again = repace_;
  repace_ = false;
  if (new_rtf_) {
    rtf = *new_rtf_;
    new_rtf_.reset();
    again = true;
  }
  return again;
}

}  // namespace catsim::core
