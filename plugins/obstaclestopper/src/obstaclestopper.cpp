// obstaclestopper: the CAT Vehicle's safety layer as it was meant to work. The original
// listened to a topic nothing published, so it zeroed every forward command ("the car
// reverses but won't go forward"); this one listens to lead_dist.
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace msg = catsim::msg;

namespace {

class ObstacleStopper {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    th_ = p.get<double>("time_headway");
    stop_ = p.get<double>("stop_distance");
    stale_ns_ = static_cast<int64_t>(std::llround(p.get<double>("stale_after") * 1e9));
    cmd_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/cmd_vel");
    dist_ = ctx.subscribe<msg::std_msgs::Float64>("~/lead_dist");
    vel_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/vel");
    pub_ = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel_safe");
    ctx_ = &ctx;
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    if (auto m = vel_.takeLatest()) v_ = m->linear.x;
    if (auto m = dist_.takeLatest()) h_ = m->data, h_ns_ = info.sim_time_ns, have_h_ = true;
    bool fresh = false;
    while (auto m = cmd_.take()) last_ = *m, fresh = true, have_cmd_ = true;
    if (!have_cmd_) return;
    bool stale = !have_h_ || info.sim_time_ns - h_ns_ > stale_ns_;
    if (stale && !warned_ && info.sim_time_ns > stale_ns_) {
      ctx_->logWarn("no lead_dist for " + std::to_string(stale_ns_ / 1000000) +
                    " ms: commands pass unchanged (is laser_sensor on for this car?)");
      warned_ = true;
    }
    msg::geometry_msgs::Twist out = last_;
    if (!stale && out.linear.x > 0) {
      // the 3-second rule counted from the stop distance: at most (h - stop) / time_headway,
      // so the car closes in on a standing obstacle exponentially and comes to rest at
      // stop_distance rather than inside it; under stop_distance, no forward speed at all
      double cap = std::max(0.0, (h_ - stop_) / th_);
      out.linear.x = std::min(out.linear.x, cap);
    }
    // every command goes on; between commands, a change the headway makes goes on at once
    if (fresh || out.linear.x != sent_.linear.x) {
      pub_.publish(out);
      sent_ = out;
    }
  }

 private:
  double th_{3}, stop_{5}, v_{0}, h_{0};
  int64_t stale_ns_{1000000000}, h_ns_{0};
  bool have_h_{false}, have_cmd_{false}, warned_{false};
  msg::geometry_msgs::Twist last_{}, sent_{};
  catsim::sdk::Context* ctx_{nullptr};
  catsim::sdk::Subscriber<msg::geometry_msgs::Twist> cmd_, vel_;
  catsim::sdk::Subscriber<msg::std_msgs::Float64> dist_;
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> pub_;
};

}  // namespace

CATSIM_PLUGIN(ObstacleStopper)
