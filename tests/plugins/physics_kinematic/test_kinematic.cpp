// physics_kinematic against physics_bullet, each through the SDK fixture: the real plugins,
// the same vehicles and commands, side by side.
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <vector>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using Fields = std::map<std::string, std::string>;

namespace {

struct Sample {
  double t, x, y, yaw, v;
};

FixtureOptions world(std::vector<Fields> vehicles, Fields params = {}, double step = 0.001) {
  FixtureOptions o;
  o.vehicles = std::move(vehicles);
  o.params = std::move(params);
  o.step = step;
  return o;
}

/// runs `seconds` of the plugin with these vehicles, returning /ego/odom
std::vector<Sample> odomOf(const std::string& plugin, const FixtureOptions& o, double seconds,
                           const std::function<void(PluginFixture&, double)>& each_second = {}) {
  PluginFixture fx(plugin, o);
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  std::vector<Sample> out;
  for (double done = 0; done < seconds - 1e-9; done += 1.0) {
    if (each_second) each_second(fx, done);
    fx.run(std::min(1.0, seconds - done));
    while (auto m = odom.take()) {
      const auto& q = m->pose.pose.orientation;
      out.push_back({m->header.stamp.toSec(), m->pose.pose.position.x, m->pose.pose.position.y,
                     std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)),
                     m->twist.twist.linear.x});
    }
  }
  return out;
}

double riseTime(const std::vector<Sample>& s, double lo, double hi) {
  double t_lo = -1, t_hi = -1;
  for (auto& p : s) {
    if (t_lo < 0 && p.v >= lo) t_lo = p.t;
    if (t_hi < 0 && p.v >= hi) t_hi = p.t;
  }
  return t_hi - t_lo;
}

double radius(const std::vector<Sample>& s, double after) {
  double cx = 0, cy = 0;
  int n = 0;
  for (auto& p : s)
    if (p.t > after) cx += p.x, cy += p.y, ++n;
  cx /= n, cy /= n;
  double r = 0;
  for (auto& p : s)
    if (p.t > after) r += std::hypot(p.x - cx, p.y - cy);
  return r / n;
}

}  // namespace

TEST_CASE("physics_kinematic: its speed step, braking distance and top speed are the Bullet car's within 5 %",
          "[plugins][physics]") {
  Fields ego{{"robot", "ego"}, {"updateRate", "100"}, {"cmd_speed", "10"}};
  for (double step : {0.001, 0.01, 0.1}) {
    INFO("kinematic step " << step);
    auto b = odomOf("physics_bullet", world({ego}), 12);
    auto k = odomOf("physics_kinematic", world({ego}, {}, step), 12);
    CHECK(riseTime(k, 1, 9) == Approx(riseTime(b, 1, 9)).epsilon(0.05));
    CHECK(k.back().v == Approx(b.back().v).epsilon(0.01));
  }
  // braking from 20 m/s at max_decel
  Fields fast{{"robot", "ego"}, {"updateRate", "100"}, {"speed", "20"}, {"cmd_speed", "20"}};
  auto stop = [](PluginFixture& fx, double t) {
    static std::optional<catsim::sdk::Publisher<msg::geometry_msgs::Twist>> cmd;
    if (t == 0) cmd = fx.input<msg::geometry_msgs::Twist>("/ego/cmd_vel");
    msg::geometry_msgs::Twist c;
    c.linear.x = t < 2 ? 20 : 0;
    cmd->publish(c);
  };
  auto distance = [](const std::vector<Sample>& s) {
    double x0 = -1, x1 = -1;
    for (auto& p : s) {
      if (x0 < 0 && p.t >= 2.0) x0 = p.x;
      if (x0 >= 0 && x1 < 0 && std::abs(p.v) < 0.05) x1 = p.x;
    }
    return x1 - x0;
  };
  Fields no_timeout{{"cmd_timeout", "0"}};
  double db = distance(odomOf("physics_bullet", world({fast}, no_timeout), 9, stop));
  double dk = distance(odomOf("physics_kinematic", world({fast}, no_timeout, 0.01), 9, stop));
  INFO("braking distance: bullet " << db << " m, kinematic " << dk << " m");
  CHECK(dk == Approx(db).epsilon(0.05));
  // the top speed: the power against drag and rolling resistance, at a set-point above it
  Fields flat_out{{"robot", "ego"}, {"updateRate", "10"}, {"speed", "40"}, {"cmd_speed", "60"}};
  double vb = odomOf("physics_bullet", world({flat_out}, {}, 0.005), 60).back().v;
  double vk = odomOf("physics_kinematic", world({flat_out}, {}, 0.1), 60).back().v;
  INFO("top speed after 60 s: bullet " << vb << ", kinematic " << vk);
  CHECK(vk == Approx(vb).epsilon(0.05));
}

TEST_CASE("physics_kinematic: a full-lock turn has the Bullet car's radius within 5 %, to the left",
          "[plugins][physics]") {
  Fields ego{{"robot", "ego"}, {"updateRate", "50"}, {"cmd_speed", "2"}, {"cmd_steer", "0.5297"}};
  double rb = radius(odomOf("physics_bullet", world({ego}), 30), 10);
  auto k = odomOf("physics_kinematic", world({ego}, {}, 0.05), 30);
  double rk = radius(k, 10);
  INFO("radius: bullet " << rb << " m, kinematic " << rk << " m");
  CHECK(rk == Approx(rb).epsilon(0.05));
  double cy = 0;
  for (auto& p : k) cy += p.y;
  CHECK(cy > 0);  // positive steering turns left
}

TEST_CASE("physics_kinematic: a re-run is the same run, and it publishes Bullet's topics, types and frames",
          "[plugins][physics]") {
  Fields ego{{"robot", "ego"}, {"updateRate", "20"}, {"cmd_speed", "5"}, {"cmd_steer", "0.1"}};
  auto a = odomOf("physics_kinematic", world({ego}, {}, 0.1), 20);
  auto b = odomOf("physics_kinematic", world({ego}, {}, 0.1), 20);
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].x == b[i].x);
    CHECK(a[i].yaw == b[i].yaw);
  }
  // every topic of physics_bullet, of its type (a subscription to another type is refused)
  PluginFixture k("physics_kinematic", world({ego}, {}, 0.1));
  auto vel = k.output<msg::geometry_msgs::Twist>("/ego/vel");
  auto steering = k.output<msg::geometry_msgs::Wrench>("/ego/steering");
  auto path = k.output<msg::nav_msgs::Path>("/ego/path");
  auto state = k.output<msg::gazebo_msgs::ModelStates>("/world/state");
  auto description = k.output<msg::catsim_msgs::WorldDescription>("/world/description");
  auto odom = k.output<msg::nav_msgs::Odometry>("/ego/odom");
  auto hits = k.output<msg::std_msgs::String>("/ego/collisions");
  k.run(4.0);
  auto m = odom.takeLatest();
  REQUIRE(m);
  CHECK(m->header.frame_id.view() == "ego/odom");
  CHECK(m->child_frame_id.view() == "ego/base_link");
  CHECK(m->pose.pose.position.z == 0.0);
  CHECK(vel.takeLatest()->linear.x == Approx(5).epsilon(0.01));
  CHECK(steering.takeLatest()->torque.z == Approx(0.1).epsilon(0.02));
  CHECK(path.takeLatest()->poses.size() >= 4);
  auto st = state.takeLatest();
  REQUIRE(st);
  CHECK(st->name.size() == 1);
  auto desc = description.takeLatest();
  REQUIRE(desc);
  CHECK(desc->vehicles.size() == 1);
  CHECK(desc->file.view() == "data/worlds/empty.yaml");  // catsim's own world: no machine's folders in a bag
  CHECK_FALSE(hits.takeLatest());
}

TEST_CASE("physics_kinematic: cars that overlap report the contact once, and a spawn inside another is refused",
          "[plugins][physics]") {
  FixtureOptions o =
      world({Fields{{"robot", "ego"}, {"X", "0"}, {"speed", "10"}, {"cmd_speed", "10"}},
             Fields{{"robot", "b"}, {"X", "30"}, {"yaw", "3.14159"}, {"speed", "10"}, {"cmd_speed", "10"}}},
            {}, 0.1);
  {
    PluginFixture fx("physics_kinematic", o);
    auto hits = fx.output<msg::std_msgs::String>("/ego/collisions");
    fx.run(3.0);
    std::vector<std::string> lines;
    while (auto m = hits.take()) lines.emplace_back(m->data.view());
    REQUIRE(lines.size() == 1);  // they meet head-on at 20 m/s and pass through: one contact
    CHECK_THAT(lines[0], Catch::Contains("ego hit b impulse=18850"));
  }
  FixtureOptions inside = world({Fields{{"robot", "ego"}, {"X", "0"}}, Fields{{"robot", "b"}, {"X", "2"}}}, {}, 0.1);
  CHECK_THROWS_WITH(PluginFixture("physics_kinematic", inside),
                    Catch::Contains("vehicle 'ego' spawned at (0, 0) overlaps 'b'"));
}

TEST_CASE("physics_kinematic: above 8 cars the sweep finds the one contact among them, once, along x and along y",
          "[plugins][physics]") {
  // 60 cars standing 20 m apart on a line, and two that meet head-on at its far end: the
  // sweep (not every pair) finds them, and nobody else; on a line along x and along y (the
  // sweep runs along the longer spread: along the other, every car's circle meets every other's)
  for (bool along_y : {false, true}) {
    DYNAMIC_SECTION((along_y ? "along y" : "along x")) {
      auto at = [&](double along, double across, Fields f) {
        f[along_y ? "Y" : "X"] = std::to_string(along);
        f[along_y ? "X" : "Y"] = std::to_string(along_y ? -across : across);
        return f;
      };
      const double heading = along_y ? 1.5707963 : 0.0;
      std::vector<Fields> cars;
      for (int i = 0; i < 60; ++i)
        cars.push_back(
            at(20 * i - 600, 0, Fields{{"robot", "c" + std::to_string(i)}, {"yaw", std::to_string(heading)}}));
      cars.push_back(
          at(-1000, -3.9,
             Fields{{"robot", "ego"}, {"yaw", std::to_string(heading)}, {"speed", "10"}, {"cmd_speed", "10"}}));
      cars.push_back(
          at(-970, -4.1,
             Fields{{"robot", "b"}, {"yaw", std::to_string(heading + 3.14159)}, {"speed", "10"}, {"cmd_speed", "10"}}));
      PluginFixture fx("physics_kinematic", world(cars, {}, 0.1));
      auto hits = fx.output<msg::std_msgs::String>("/ego/collisions");
      auto standing = fx.output<msg::std_msgs::String>("/c30/collisions");
      fx.run(3.0);
      std::vector<std::string> lines;
      while (auto m = hits.take()) lines.emplace_back(m->data.view());
      REQUIRE(lines.size() == 1);
      CHECK_THAT(lines[0], Catch::Contains("ego hit b impulse=18850"));
      CHECK_FALSE(standing.takeLatest());
    }
  }
}

TEST_CASE("physics_kinematic: a step above 0.1 s, a terrain mesh and parameters out of range are one line each",
          "[plugins][physics][bad]") {
  Fields ego{{"robot", "ego"}};
  CHECK_THROWS_WITH(PluginFixture("physics_kinematic", world({ego}, {}, 0.2)),
                    Catch::Contains("step: 0.2 s; this model takes steps from 1e-06 to 0.1 s"));
  auto dir = std::filesystem::temp_directory_path() / "catsim_kinematic_terrain";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "hills.yaml") << "name: hills\nobjects:\n"
                                       "  - name: hill\n    at: [0, 0, 0]\n    mesh:\n"
                                       "      vertices: [[-50, -50, 0], [50, -50, 0], [0, 50, 0.2]]\n"
                                       "      triangles: [[0, 1, 2]]\n";
  CHECK_THROWS_WITH(PluginFixture("physics_kinematic", world({Fields{{"robot", "ego"}, {"X", "200"}}},
                                                             {{"world", (dir / "hills.yaml").string()}}, 0.1)),
                    Catch::Contains("mesh 'hill' is terrain") && Catch::Contains("vehicle_model:=bullet"));
  CHECK_THROWS_WITH(PluginFixture("physics_kinematic", world({ego}, {{"tau", "0"}}, 0.1)),
                    Catch::Contains("tau") && Catch::Contains("out of range"));
  std::filesystem::remove_all(dir);
}
