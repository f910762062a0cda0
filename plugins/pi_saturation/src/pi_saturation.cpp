// pi_saturation: the PI controller with saturation of Stern et al. (2018). dv = v_lead - v
// in the safety distance dx_s = max(2 dv, 4), as the Flow project's implementation has it.
#include <catsim/follow.hpp>

#include <algorithm>
#include <deque>

namespace {

class PiSaturation {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    window_ = p.get<double>("window"), gl_ = p.get<double>("g_l"), gu_ = p.get<double>("g_u");
    vc_ = p.get<double>("v_catch"), gamma_ = p.get<double>("gamma");
    if (gu_ <= gl_) throw catsim::Error("g_u: must be above g_l");
    up_ = p.get<double>("accel_limit"), down_ = p.get<double>("decel_limit");
    dt_ = 1 / p.get<double>("updateRate");
    io_.configure(ctx);
  }
  void preStep(const catsim::sdk::StepInfo& info) {
    bool active = io_.update(info);
    // the running mean of own speed, kept while another controller drives too (a warm-up)
    double v = io_.speed();
    speeds_.push_back(v);
    sum_ += v;
    size_t n = std::max<size_t>(1, static_cast<size_t>(window_ / dt_ + 0.5));
    while (speeds_.size() > n) sum_ -= speeds_.front(), speeds_.pop_front();
    if (!active) {
      started_ = false;
      return;
    }
    double U = sum_ / static_cast<double>(speeds_.size());
    double s = io_.gap(), vl = io_.leaderSpeed(), dv = vl - v;
    double target = U + vc_ * std::clamp((s - gl_) / (gu_ - gl_), 0.0, 1.0);
    double dxs = std::max(2 * dv, 4.0);
    double alpha = std::clamp((s - dxs) / gamma_, 0.0, 1.0), beta = 1 - alpha / 2;
    double prev = started_ ? cmd_ : v;
    double cmd = beta * (alpha * target + (1 - alpha) * vl) + (1 - beta) * prev;
    cmd_ = std::clamp(cmd, prev - down_ * dt_, prev + up_ * dt_);
    started_ = true;
    io_.commandSpeed(cmd_);
  }

 private:
  double window_{38}, gl_{7}, gu_{30}, vc_{1}, gamma_{2}, up_{1}, down_{3}, dt_{0.1}, cmd_{0}, sum_{0};
  bool started_{false};
  std::deque<double> speeds_;
  catsim::sdk::Follower io_;
};

}  // namespace

CATSIM_PLUGIN(PiSaturation)
