// external_sync: the host waits each period for a controller in another process.
#include <catsim/lockstep.hpp>
#include <catsim/plugin.hpp>

#include <chrono>
#include <cstdio>

using Clock = std::chrono::steady_clock;

namespace {

class ExternalSync {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    timeout_ = std::chrono::duration<double>(p.get<double>("timeout"));
    attach_ = std::chrono::duration<double>(p.get<double>("attach_timeout"));
    stop_ = p.get<std::string>("on_timeout") == "stop";
    tick_ = ctx.advertise<catsim::lockstep::Period>(catsim::lockstep::kTick);
    done_ = ctx.subscribe<catsim::lockstep::Period>(catsim::lockstep::kDone);
    where_ = ctx.resolve(catsim::lockstep::kDone);
    ctx_ = &ctx;
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    ++period_;
    tick_.publish(catsim::lockstep::Period{period_});
    if (!waiting_) {
      // it missed a period (on_timeout: continue): an answer since then brings it back
      while (auto m = done_.take()) waiting_ = true;
      if (!waiting_) return;
    }
    auto limit = answered_ ? timeout_ : attach_;
    auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(limit);
    // a short spin (the answer usually comes within microseconds), then a wait that the
    // answer's arrival ends
    for (int spins = 0;; ++spins) {
      while (auto m = done_.take())
        if (m->data == period_) {
          answered_ = true;
          return;
        }
      auto now = Clock::now();
      if (now > deadline) break;
      if (spins > catsim::lockstep::kSpins)
        if (auto m = done_.waitFor(deadline - now); m && m->data == period_) {
          answered_ = true;
          return;
        }
    }
    char what[256];
    std::snprintf(what, sizeof what, "no controller answered on %s within %.3g s (period %u at %.3f s of sim time)%s",
                  where_.c_str(), limit.count(), period_, info.simTime(),
                  answered_ ? "" : "; is it running? (catsim::client::Controller)");
    if (stop_) throw catsim::Error(what);
    ctx_->logWarn(std::string(what) + "; going on without it");
    waiting_ = false;
  }

 private:
  std::chrono::duration<double> timeout_{2}, attach_{30};
  bool stop_{true}, waiting_{true}, answered_{false};
  uint32_t period_{0};
  std::string where_;
  catsim::sdk::Context* ctx_{nullptr};
  catsim::sdk::Publisher<catsim::lockstep::Period> tick_;
  catsim::sdk::Subscriber<catsim::lockstep::Period> done_;
};

}  // namespace

CATSIM_PLUGIN(ExternalSync)
