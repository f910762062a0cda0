// follower_stopper: the FollowerStopper of Stern et al. (2018), "Dissipation of stop-and-go
// waves via control of autonomous vehicles". The third band blends from v* (not own speed)
// to r, as the formula in the paper writes it.
#include <catsim/follow.hpp>

#include <algorithm>

namespace {

class FollowerStopper {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    r_ = p.get<double>("r");
    x0_[0] = p.get<double>("dx0_1"), x0_[1] = p.get<double>("dx0_2"), x0_[2] = p.get<double>("dx0_3");
    d_[0] = p.get<double>("d_1"), d_[1] = p.get<double>("d_2"), d_[2] = p.get<double>("d_3");
    if (!(x0_[0] < x0_[1] && x0_[1] < x0_[2])) throw catsim::Error("dx0_1, dx0_2, dx0_3: must increase");
    up_ = p.get<double>("accel_limit"), down_ = p.get<double>("decel_limit");
    dt_ = 1 / p.get<double>("updateRate");
    io_.configure(ctx);
  }
  void preStep(const catsim::sdk::StepInfo& info) {
    if (!io_.update(info)) {
      started_ = false;
      return;
    }
    double s = io_.gap(), vl = io_.leaderSpeed(), v = io_.speed();
    double dvm = std::min(vl - v, 0.0), x[3];
    for (int k = 0; k < 3; ++k) x[k] = x0_[k] + dvm * dvm / (2 * d_[k]);
    double vs = std::min(std::max(vl, 0.0), r_), cmd;
    if (s <= x[0])
      cmd = 0;
    else if (s <= x[1])
      cmd = vs * (s - x[0]) / (x[1] - x[0]);
    else if (s <= x[2])
      cmd = vs + (r_ - vs) * (s - x[1]) / (x[2] - x[1]);
    else
      cmd = r_;
    // the command changes within the acceleration limits, starting from the car's speed
    double prev = started_ ? io_.lastCommand() : v;
    cmd = std::clamp(cmd, prev - down_ * dt_, prev + up_ * dt_);
    started_ = true;
    io_.commandSpeed(cmd);
  }

 private:
  double r_{6}, x0_[3]{}, d_[3]{}, up_{1}, down_{3}, dt_{0.1};
  bool started_{false};
  catsim::sdk::Follower io_;
};

}  // namespace

CATSIM_PLUGIN(FollowerStopper)
