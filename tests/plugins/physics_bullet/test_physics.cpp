// physics_bullet through the SDK fixture: the real plugin, real Bullet, real channels.
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using Fields = std::map<std::string, std::string>;

namespace {

FixtureOptions world(std::vector<Fields> vehicles, Fields params = {}) {
  FixtureOptions o;
  o.vehicles = std::move(vehicles);
  o.params = std::move(params);
  return o;
}

struct Sample {
  double t, x, y, z, v;
};

/// runs `seconds`, draining /<robot>/odom every simulated second
std::vector<Sample> drive(PluginFixture& fx, catsim::sdk::Subscriber<msg::nav_msgs::Odometry>& odom, double seconds) {
  std::vector<Sample> out;
  for (double done = 0; done < seconds - 1e-9; done += 1.0) {
    fx.run(std::min(1.0, seconds - done));
    while (auto m = odom.take())
      out.push_back({m->header.stamp.toSec(), m->pose.pose.position.x, m->pose.pose.position.y, m->pose.pose.position.z,
                     m->twist.twist.linear.x});
  }
  return out;
}

}  // namespace

TEST_CASE("physics_bullet: speed step 0 -> 10 m/s settles within 1 % with the documented rise time",
          "[plugins][physics]") {
  PluginFixture fx("physics_bullet", world({Fields{{"robot", "ego"}, {"updateRate", "100"}, {"cmd_speed", "10"}}}));
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto s = drive(fx, odom, 12);
  REQUIRE(s.size() > 1000);
  double peak = 0, t10 = -1, t90 = -1;
  for (auto& p : s) {
    peak = std::max(peak, p.v);
    if (t10 < 0 && p.v >= 1.0) t10 = p.t;
    if (t90 < 0 && p.v >= 9.0) t90 = p.t;
  }
  // documented: 3 m/s^2 until within 1.5 m/s of the set-point (a_max * tau), then a 0.5 s
  // exponential: 1 m/s at 0.333 s, 9 m/s at 2.833 + 0.5 ln(1.5) = 3.036 s: rise 2.70 s
  double rise = t90 - t10;
  INFO("rise " << rise << " s, peak " << peak);
  CHECK(rise == Approx(2.70).epsilon(0.10));
  CHECK(peak < 10.0 * 1.01);  // a first-order loop: no overshoot beyond 1 %
  CHECK(s.back().v == Approx(10.0).epsilon(0.01));
}

TEST_CASE("physics_bullet: a full-lock turn at 2 m/s has a 4.47 m radius", "[plugins][physics]") {
  PluginFixture fx(
      "physics_bullet",
      world({Fields{{"robot", "ego"}, {"updateRate", "50"}, {"cmd_speed", "2"}, {"cmd_steer", "0.5297"}}}));
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto s = drive(fx, odom, 40);
  // fit the circle: centroid of the samples after the car has settled, mean distance to it
  double cx = 0, cy = 0;
  int n = 0;
  for (auto& p : s)
    if (p.t > 10) cx += p.x, cy += p.y, ++n;
  REQUIRE(n > 500);
  cx /= n, cy /= n;
  double r = 0;
  for (auto& p : s)
    if (p.t > 10) r += std::hypot(p.x - cx, p.y - cy);
  r /= n;
  INFO("radius " << r);
  CHECK(r == Approx(4.47).epsilon(0.05));
  CHECK(cy > 0);  // positive steering turns left
}

TEST_CASE("physics_bullet: 100 m straight at 15 m/s drifts less than 5 cm", "[plugins][physics]") {
  PluginFixture fx("physics_bullet",
                   world({Fields{{"robot", "ego"}, {"updateRate", "100"}, {"speed", "15"}, {"cmd_speed", "15"}}}));
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto s = drive(fx, odom, 8);
  double drift = 0, x0 = s.front().x;
  for (auto& p : s)
    if (p.x - x0 <= 100) drift = std::max(drift, std::abs(p.y));
  REQUIRE(s.back().x - x0 > 100);
  INFO("drift " << drift);
  CHECK(drift < 0.05);
  CHECK(s.back().v == Approx(15).epsilon(0.01));
}

TEST_CASE("physics_bullet: hard braking from 20 m/s stops within the documented distance", "[plugins][physics]") {
  PluginFixture fx("physics_bullet",
                   world({Fields{{"robot", "ego"}, {"updateRate", "100"}, {"speed", "20"}}}, {{"cmd_timeout", "0"}}));
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto cmd = fx.input<msg::geometry_msgs::Twist>("/ego/cmd_vel");
  msg::geometry_msgs::Twist go;
  go.linear.x = 20;
  cmd.publish(go);
  auto before = drive(fx, odom, 2);
  REQUIRE(before.back().v == Approx(20).epsilon(0.01));
  double x0 = before.back().x;
  cmd.publish(msg::geometry_msgs::Twist{});  // stop: the speed loop brakes at max_decel
  auto after = drive(fx, odom, 8);
  double stop_x = -1;
  for (auto& p : after)
    if (stop_x < 0 && std::abs(p.v) < 0.05) stop_x = p.x;
  REQUIRE(stop_x > 0);
  double d = stop_x - x0, documented = 20.0 * 20.0 / (2 * 6.0);
  INFO("stopping distance " << d << " m, documented " << documented);
  CHECK(d == Approx(documented).epsilon(0.10));
  CHECK(std::abs(after.back().v) < 0.05);
}

TEST_CASE("physics_bullet: two cars meeting head-on report contact without tunnelling", "[plugins][physics]") {
  PluginFixture fx(
      "physics_bullet",
      world({Fields{{"robot", "a"}, {"X", "0"}, {"speed", "15"}, {"cmd_speed", "15"}},
             Fields{{"robot", "b"}, {"X", "40"}, {"yaw", "3.14159265"}, {"speed", "15"}, {"cmd_speed", "15"}}}));
  auto hits = fx.output<msg::std_msgs::String>("/a/collisions");
  auto state = fx.output<msg::gazebo_msgs::ModelStates>("/world/state");
  std::vector<std::string> lines;
  double max_speed = 0, min_gap = 1e9, max_z = 0;
  for (int i = 0; i < 40; ++i) {
    fx.run(0.1);
    while (auto h = hits.take()) lines.emplace_back(h->data.view());
    while (auto s = state.take()) {
      REQUIRE(s->name.size() == 2);
      min_gap = std::min(min_gap, s->pose[1].position.x - s->pose[0].position.x);
      for (int k = 0; k < 2; ++k) {
        max_speed = std::max(max_speed, std::hypot(s->twist[k].linear.x, s->twist[k].linear.y, s->twist[k].linear.z));
        max_z = std::max(max_z, s->pose[k].position.z);
      }
    }
  }
  REQUIRE(!lines.empty());
  CHECK_THAT(lines[0], Catch::Contains("a hit b"));
  INFO("closest centre gap " << min_gap << ", max speed " << max_speed);
  CHECK(min_gap > 0);     // a never passed through b
  CHECK(max_speed < 20);  // no explosion of velocities
  CHECK(max_z < 3);       // nothing launched into the air
}

TEST_CASE("physics_bullet: a stale cmd_vel brakes to a stop, compat catvehicle keeps the speed", "[plugins][physics]") {
  for (bool compat : {false, true}) {
    PluginFixture fx("physics_bullet", world({Fields{{"robot", "ego"}, {"updateRate", "100"}, {"speed", "10"}}},
                                             {{"compat", compat ? "catvehicle" : "none"}}));
    auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
    auto cmd = fx.input<msg::geometry_msgs::Twist>("/ego/cmd_vel");
    msg::geometry_msgs::Twist go;
    go.linear.x = 10;
    for (int i = 0; i < 40; ++i) {  // 20 Hz for 2 s, then silence
      cmd.publish(go);
      fx.run(0.05);
    }
    while (odom.take()) {
    }
    auto after = drive(fx, odom, 6);
    double x0 = after.front().x;
    if (!compat) {
      // documented: 0.5 s at speed, then braking at 6 m/s^2: 5 + 100/12 = 13.3 m
      CHECK(std::abs(after.back().v) < 0.05);
      CHECK(after.back().x - x0 < 13.3 * 1.1);
    } else {
      // the original holds the last command, 4 % low (its 2.6101 gain)
      CHECK(after.back().v == Approx(10 * 2.6101 * 0.367).epsilon(0.01));
    }
  }
}

TEST_CASE("physics_bullet: vehicle topics can be switched off and /world/state still carries the car",
          "[plugins][physics]") {
  PluginFixture fx("physics_bullet", world({Fields{{"robot", "quiet"}, {"topics", "false"}, {"cmd_speed", "3"}},
                                            Fields{{"robot", "loud"}, {"Y", "10"}}}));
  auto state = fx.output<msg::gazebo_msgs::ModelStates>("/world/state");
  CHECK_THROWS_WITH(fx.output<msg::nav_msgs::Odometry>("/quiet/odom"), Catch::Contains("declares no such topic"));
  auto loud = fx.output<msg::nav_msgs::Odometry>("/loud/odom");
  fx.run(2.0);
  auto s = state.takeLatest();
  REQUIRE(s);
  CHECK(s->name[0].view() == "quiet");
  CHECK(s->pose[0].position.x > 2);
  CHECK(loud.take());
}

TEST_CASE("physics_bullet: 10 ms steps are stable (the CAT Vehicle's empty world)", "[plugins][physics]") {
  FixtureOptions o = world(
      {Fields{{"robot", "ego"}, {"updateRate", "20"}, {"cmd_speed", "10"}},
       Fields{{"robot", "turner"}, {"Y", "30"}, {"updateRate", "20"}, {"cmd_speed", "5"}, {"cmd_steer", "0.5297"}}});
  o.step = 0.01;
  PluginFixture fx("physics_bullet", o);
  auto ego = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto turner = fx.output<msg::nav_msgs::Odometry>("/turner/odom");
  auto straight = drive(fx, ego, 12);
  std::vector<Sample> turn;
  while (auto m = turner.take())
    turn.push_back({m->header.stamp.toSec(), m->pose.pose.position.x, m->pose.pose.position.y, m->pose.pose.position.z,
                    m->twist.twist.linear.x});
  REQUIRE(!straight.empty());
  REQUIRE(!turn.empty());
  CHECK(straight.back().v == Approx(10.0).epsilon(0.01));
  for (auto& p : straight) CHECK(std::abs(p.z) < 0.2);
  for (auto& p : turn) {
    CHECK(std::abs(p.z) < 0.2);  // stays on its wheels
    CHECK(std::abs(p.v) < 6.0);  // no numerical blow-up
  }
  CHECK(std::abs(turn.back().v - 5.0) < 0.25);
}

TEST_CASE("physics_bullet: /path gets a pose every metre at any speed", "[plugins][physics]") {
  PluginFixture fx("physics_bullet", world({Fields{{"robot", "ego"}, {"speed", "10"}, {"cmd_speed", "10"}}}));
  auto path = fx.output<msg::nav_msgs::Path>("/ego/path");
  fx.run(6.0);
  auto last = path.takeLatest();
  REQUIRE(last);
  REQUIRE(last->poses.size() > 50);  // 10 m/s for 6 s: about 60 poses
  for (uint32_t i = 1; i < last->poses.size(); ++i) {
    const auto& a = last->poses[i - 1].pose.position;
    const auto& b = last->poses[i].pose.position;
    double gap = std::hypot(b.x - a.x, b.y - a.y);
    INFO("poses " << i - 1 << " and " << i);
    CHECK(gap >= 1.0);
    CHECK(gap < 1.0 + 10.0 * 0.001 + 1e-6);  // at most one 1 ms tick past the metre
  }
}
