// A host inside this program: one car on an empty world (physics_bullet, found on the
// plugin search path of the catsim it was built against), driven by a cruise law that runs
// here between ticks: read /car/vel, publish /car/cmd_vel, step. Prints the speed each second.
//   embed_cruise [target m/s, 8] [seconds, 20]
#include <catsim/host.hpp>
#include <catsim/msg/geometry_msgs.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace msg = catsim::msg;

int main(int argc, char** argv) {
  const double target = argc > 1 ? std::atof(argv[1]) : 8.0, seconds = argc > 2 ? std::atof(argv[2]) : 20.0;
  catsim::stopOnSignals();  // Ctrl-C ends the run cleanly after the current tick
  try {
    catsim::HostOptions o;
    o.duration = seconds;
    o.broker = false;  // nothing else attaches: no shared-memory broker at all
    o.quiet = true;
    auto host = catsim::Host::fromText(
        "step: 0.01\n"
        "vehicles:\n  - {robot: car, X: 0.0}\n"
        "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n",
        "embed_cruise", o);
    auto vel = host.subscribe<msg::geometry_msgs::Twist>("/car/vel");
    auto cmd = host.advertise<msg::geometry_msgs::Twist>("/car/cmd_vel");
    double v = 0;
    int64_t next_print = 0;
    while (!host.ended()) {
      if (auto m = vel.takeLatest()) v = m->linear.x;
      // the set-point leads the target by the speed still missing, at most 2 m/s over it
      msg::geometry_msgs::Twist c{};
      c.linear.x = std::fmin(target + 2.0, target + (target - v));
      cmd.publish(c);
      host.step();
      if (host.timeNs() >= next_print) {
        std::printf("t %5.1f s  speed %6.3f m/s\n", host.time(), v);
        next_print += 1000000000;
      }
    }
    std::printf("ended: %s at %.2f s, speed %.3f m/s\n",
                host.endReason() == catsim::EndReason::kDuration ? "duration" : "stopped", host.time(), v);
    return std::fabs(v - target) < 0.1 ? 0 : 1;
  } catch (const catsim::Error& e) {
    std::fprintf(stderr, "embed_cruise: %s\n", e.what());
    return 1;
  }
}
