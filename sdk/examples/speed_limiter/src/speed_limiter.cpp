// speed_limiter: the SDK example. Reads a command, clamps its speed, passes it on.
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <algorithm>

namespace msg = catsim::msg;

class SpeedLimiter {
 public:
  void configure(catsim::sdk::Context& ctx) {
    max_ = ctx.params().get<double>("max_speed");
    in_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/cmd_in");
    out_ = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel");
    limited_ = ctx.advertise<msg::std_msgs::Bool>("~/limited");
  }
  void preStep(const catsim::sdk::StepInfo&) {
    while (auto cmd = in_.take()) {
      msg::geometry_msgs::Twist t = *cmd;
      t.linear.x = std::clamp(t.linear.x, -max_, max_);
      out_.publish(t);
      limited_.publish(msg::std_msgs::Bool{t.linear.x != cmd->linear.x});
    }
  }

 private:
  double max_{0};
  catsim::sdk::Subscriber<msg::geometry_msgs::Twist> in_;
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> out_;
  catsim::sdk::Publisher<msg::std_msgs::Bool> limited_;
};

CATSIM_PLUGIN(SpeedLimiter)
