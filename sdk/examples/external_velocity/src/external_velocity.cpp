// The tutorial's car-following law (plugins/velocity_control) in a process of its own:
// v_lead = v + rel_vel; v_cmd = r + gain v_lead above the headway, r - gain v_lead below, r at it.
//   external_velocity ROBOT [r] [gain] [headway]
#include <catsim/client/client.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

namespace msg = catsim::msg;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: external_velocity ROBOT [r 20] [gain 0.5] [headway 30]\n");
    return 2;
  }
  std::string robot = argv[1];
  double r = argc > 2 ? std::atof(argv[2]) : 20.0, gain = argc > 3 ? std::atof(argv[3]) : 0.5,
         h0 = argc > 4 ? std::atof(argv[4]) : 30.0;
  try {
    catsim::client::Controller c(robot, "external_velocity");
    const auto& twist = msg::Traits<msg::geometry_msgs::Twist>::info();
    auto vel = c.session().subscribe("/" + robot + "/vel", twist);
    auto rel = c.session().subscribe("/" + robot + "/rel_vel", twist);
    auto dist = c.session().subscribe("/" + robot + "/lead_dist", msg::Traits<msg::std_msgs::Float64>::info());
    auto cmd = c.session().advertise("/" + robot + "/cmd_vel", twist);
    double v = 0, rel_vel = 0, h = 0;
    bool have_h = false;
    while (c.next()) {
      // the newest of each input published before this period
      while (auto m = vel.take()) v = static_cast<const msg::geometry_msgs::Twist*>(m.data())->linear.x;
      while (auto m = rel.take()) rel_vel = static_cast<const msg::geometry_msgs::Twist*>(m.data())->linear.z;
      while (auto m = dist.take()) h = static_cast<const msg::std_msgs::Float64*>(m.data())->data, have_h = true;
      auto* out = new (cmd.loan(sizeof(msg::geometry_msgs::Twist))) msg::geometry_msgs::Twist{};
      if (have_h) {
        double v_lead = v + rel_vel;
        out->linear.x = h > h0 ? r + gain * v_lead : h < h0 ? r - gain * v_lead : r;
      }
      cmd.publish(out, sizeof *out);
      c.done();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "external_velocity: %s\n", e.what());
    return 1;
  }
  catsim::client::exit(0);
}
