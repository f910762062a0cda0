// velocity_control: the tutorial's law, step for step, on the newest inputs at each step.
// Until a first headway arrives it commands 0 m/s (the tutorial started it with the car
// standing and the estimator already running).
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <algorithm>

namespace msg = catsim::msg;

namespace {

class VelocityControl {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    r_ = p.get<double>("r");
    gain_ = p.get<double>("gain");
    h0_ = p.get<double>("headway");
    lo_ = p.get<double>("min_cmd");
    hi_ = p.get<double>("max_cmd");
    if (hi_ < lo_) throw catsim::Error("max_cmd: is below min_cmd");
    vel_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/vel");
    rel_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/rel_vel");
    dist_ = ctx.subscribe<msg::std_msgs::Float64>("~/lead_dist");
    pub_ = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel");
  }

  void preStep(const catsim::sdk::StepInfo&) {
    if (auto m = vel_.takeLatest()) v_ = m->linear.x;
    if (auto m = rel_.takeLatest()) rel_vel_ = m->linear.z;
    if (auto m = dist_.takeLatest()) h_ = m->data, have_h_ = true;
    msg::geometry_msgs::Twist cmd;
    if (have_h_) {
      double v_lead = v_ + rel_vel_;
      double v = h_ > h0_ ? r_ + gain_ * v_lead : h_ < h0_ ? r_ - gain_ * v_lead : r_;
      cmd.linear.x = std::clamp(v, lo_, hi_);
    }
    pub_.publish(cmd);
  }

 private:
  double r_{20}, gain_{0.5}, h0_{30}, lo_{-40}, hi_{40};
  double v_{0}, rel_vel_{0}, h_{0};
  bool have_h_{false};
  catsim::sdk::Subscriber<msg::geometry_msgs::Twist> vel_, rel_;
  catsim::sdk::Subscriber<msg::std_msgs::Float64> dist_;
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> pub_;
};

}  // namespace

CATSIM_PLUGIN(VelocityControl)
