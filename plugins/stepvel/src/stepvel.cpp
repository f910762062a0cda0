// stepvel: a constant speed and steering command, so a car can be driven
// before any controller exists.
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/plugin.hpp>

namespace {

class StepVel {
 public:
  void configure(catsim::sdk::Context& ctx) {
    speed_ = ctx.params().get<double>("constVel");
    steer_ = ctx.params().get<double>("strAngle");
    start_ns_ = static_cast<int64_t>(ctx.params().get<double>("startTime") * 1e9);
    pub_ = ctx.advertise<catsim::msg::geometry_msgs::Twist>("~/cmd_vel");
  }
  void preStep(const catsim::sdk::StepInfo& info) {
    catsim::msg::geometry_msgs::Twist cmd;
    if (info.sim_time_ns >= start_ns_) {
      cmd.linear.x = speed_;
      cmd.angular.z = steer_;
    }
    pub_.publish(cmd);
  }

 private:
  double speed_{0}, steer_{0};
  int64_t start_ns_{0};
  catsim::sdk::Publisher<catsim::msg::geometry_msgs::Twist> pub_;
};

}  // namespace

CATSIM_PLUGIN(StepVel)
