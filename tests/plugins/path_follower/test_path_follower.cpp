// path_follower through the SDK's test fixture: pure pursuit's angle from a pose it is given, and
// on the ring with the kinematic car, the angle each tick from the odometry it read, at speeds
// whose lookahead changes.
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;

namespace {

void publishPose(catsim::sdk::Publisher<msg::nav_msgs::Odometry>& pub, double x, double y, double yaw, double v) {
  auto o = pub.loan();
  o->pose.pose.position = {x, y, 0};
  o->pose.pose.orientation = {0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
  o->twist.twist.linear.x = v;
  pub.publish(std::move(o));
}

msg::geometry_msgs::Twist speed(double v) {
  msg::geometry_msgs::Twist t;
  t.linear.x = v;
  t.angular.z = 0.7;  // whatever the speed's sender puts there is replaced
  return t;
}

}  // namespace

TEST_CASE("path_follower: on a line it passes the speed on and steers back by pure pursuit's angle",
          "[plugins][path_follower]") {
  FixtureOptions o;
  o.robot = "ego";
  o.params = {{"path", "line"}, {"line_from_start", "false"}, {"line_y", "0"}};
  o.step = 0.05;  // its 20 Hz
  PluginFixture fx("path_follower", o);
  auto odom = fx.input<msg::nav_msgs::Odometry>("/ego/odom");
  auto cmd = fx.input<msg::geometry_msgs::Twist>("/ego/cmd_vel");
  auto out = fx.output<msg::geometry_msgs::Twist>("/ego/cmd_vel_steered");

  // no speed command yet: nothing to steer
  publishPose(odom, 0, 1, 0, 0);
  fx.step(2);
  CHECK_FALSE(out.take());

  // 1 m left of the line, heading along it, at rest: the lookahead is its least, 4 m, from the
  // rear axle (the wheelbase 2.6 m before a world says otherwise): the target is 4 m ahead on the
  // line, 1 m to the right, and the angle atan(2 L y / d^2) = atan(2 * 2.6 * -1 / 17)
  cmd.publish(speed(3));
  fx.step(1);
  auto m = out.takeLatest();
  REQUIRE(m);
  CHECK(m->linear.x == 3.0);
  CHECK(m->angular.z == Approx(std::atan(2 * 2.6 * -1 / 17.0)).epsilon(0).margin(1e-12));

  // mirrored: right of the line it steers left; faster, the lookahead grows (0.8 s * 10 m/s)
  publishPose(odom, 0, -1, 0, 10);
  cmd.publish(speed(10));
  fx.step(1);
  m = out.takeLatest();
  REQUIRE(m);
  CHECK(m->linear.x == 10.0);
  CHECK(m->angular.z == Approx(std::atan(2 * 2.6 * 1 / (64.0 + 1))).epsilon(0).margin(1e-12));

  // the newest of several commands counts
  cmd.publish(speed(1));
  cmd.publish(speed(2));
  fx.step(1);
  m = out.takeLatest();
  REQUIRE(m);
  CHECK(m->linear.x == 2.0);
}

TEST_CASE(
    "path_follower: on the ring with the kinematic car each angle is the law's from the pose it read, "
    "and the car keeps to the circle as its speed and lookahead change",
    "[plugins][path_follower]") {
  const double circumference = 260, r = circumference / (2 * M_PI);
  FixtureOptions o;
  o.robot = "ego";
  o.step = 0.05;
  o.extra_plugins = {"physics_kinematic"};
  o.extra_params = {{"physics_kinematic", {{"world", "ring"}, {"circumference", "260"}}}};
  o.vehicles = {{{"robot", "ego"}, {"X", std::to_string(r)}, {"Y", "0"}, {"yaw", std::to_string(M_PI / 2)}}};
  PluginFixture fx("path_follower", o);
  auto cmd = fx.input<msg::geometry_msgs::Twist>("/ego/cmd_vel");
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto out = fx.output<msg::geometry_msgs::Twist>("/ego/cmd_vel_steered");
  auto desc = fx.output<msg::catsim_msgs::WorldDescription>("/world/description");

  fx.step(1);
  auto d = desc.takeLatest();
  REQUIRE(d);
  REQUIRE(d->vehicles.size() == 1);
  // as the road's layout keeps a car's shape (in floats)
  const double wheelbase = static_cast<float>(d->models[d->vehicles[0].model].wheelbase);
  REQUIRE(wheelbase > 2);

  // pure pursuit toward the point of the circle an arc of ld ahead of the rear axle's angle
  auto law = [&](double x, double y, double yaw, double v) {
    const double rx = x - std::cos(yaw) * wheelbase / 2, ry = y - std::sin(yaw) * wheelbase / 2;
    const double ld = std::max(4.0, 0.8 * std::abs(v)), turn = ld / r, rr = std::hypot(rx, ry);
    const double ux = rx / rr, uy = ry / rr;
    const double tx = r * (ux * std::cos(turn) - uy * std::sin(turn)),
                 ty = r * (uy * std::cos(turn) + ux * std::sin(turn));
    const double dx = tx - rx, dy = ty - ry;
    const double ly = -std::sin(yaw) * dx + std::cos(yaw) * dy, d2 = dx * dx + dy * dy;
    return std::clamp(std::atan(2 * wheelbase * ly / d2), -0.5297, 0.5297);
  };

  // a pose as the follower reads it: from the odometry of the tick before its own
  struct Pose {
    double x, y, yaw, v;
  };
  std::optional<Pose> seen;
  int checked = 0;
  double worst_off = 0;
  for (double v : {2.0, 12.0, 6.0, 3.0}) {
    for (int k = 0; k < 300; ++k) {  // 15 s at each speed
      cmd.publish(speed(v));
      fx.step(1);
      if (auto m = out.takeLatest(); m && seen) {
        CHECK(m->linear.x == v);
        CHECK(m->angular.z == Approx(law(seen->x, seen->y, seen->yaw, seen->v)).epsilon(0).margin(1e-9));
        ++checked;
      }
      if (auto p = odom.takeLatest()) {
        const auto& q = p->pose.pose.orientation;
        seen = Pose{p->pose.pose.position.x, p->pose.pose.position.y,
                    std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)), p->twist.twist.linear.x};
        if (k > 100) worst_off = std::max(worst_off, std::abs(std::hypot(seen->x, seen->y) - r));
      }
    }
  }
  CHECK(checked > 1100);
  CHECK(worst_off < 0.1);  // m off the centre line once each speed has settled (0.02 here)
}
