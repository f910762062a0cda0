// The example plugin tested the way catsim tests its own: the SDK's fixture runs
// it in a real host, here with the installed physics_bullet driving a real car.
//   ctest --test-dir build      (after building against an installed catsim)
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <cmath>
#include <cstdio>

namespace gm = catsim::msg::geometry_msgs;

static int failures = 0;
static void check(bool ok, const char* what, double value) {
  std::printf("%s %s (%.3f)\n", ok ? "ok  " : "FAIL", what, value);
  failures += ok ? 0 : 1;
}

int main() {
  catsim::testing::FixtureOptions o;
  o.robot = "car";
  o.params = {{"max_speed", "5"}};
  o.extra_plugins = {"physics_bullet"};  // found where the installed catsim-host finds it
  o.vehicles = {{{"robot", "car"}}};
  catsim::testing::PluginFixture fx("speed_limiter", o);
  auto in = fx.input<gm::Twist>("/car/cmd_in");
  auto vel = fx.output<gm::Twist>("/car/vel");
  auto limited = fx.output<catsim::msg::std_msgs::Bool>("/car/limited");

  gm::Twist fast;
  fast.linear.x = 12.0;
  double speed = 0;
  bool clamped = false;
  for (int i = 0; i < 160; ++i) {  // 8 s, a command every 50 ms
    in.publish(fast);
    fx.run(0.05);
    if (auto v = vel.takeLatest()) speed = v->linear.x;
    if (auto l = limited.takeLatest()) clamped = l->data;
  }
  check(clamped, "the limiter reports that it clamps 12 m/s", clamped ? 1 : 0);
  check(std::abs(speed - 5.0) < 0.1, "the car settles on the limit, 5 m/s", speed);
  return failures == 0 ? 0 : 1;
}
