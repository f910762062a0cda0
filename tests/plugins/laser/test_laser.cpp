// The front laser and the distance estimator through the SDK fixture: real
// physics, the real shared scene (Embree), real channels.
#include "../../support/process.hpp"

#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cmath>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using namespace catsim::test;
namespace fs = std::filesystem;
using Fields = std::map<std::string, std::string>;

namespace {

/// a world file with a 40 m wide wall whose face is `face` metres ahead of the origin
fs::path wallWorld(double face) {
  auto d = tempDir("wall");
  writeFile(d / "wall.yaml", "name: wall\nground: {size: 400}\nobjects:\n  - {name: wall, box: [1, 40, 4], at: [" +
                                 std::to_string(face + 0.5) + ", 0, 2]}\n");
  return d / "wall.yaml";
}

FixtureOptions withPhysics(const std::string& world, std::vector<Fields> vehicles, Fields params = {}) {
  FixtureOptions o;
  o.vehicles = std::move(vehicles);
  o.params = std::move(params);
  o.extra_plugins = {"physics_bullet"};
  o.extra_params["physics_bullet"] = {{"world", world}};
  return o;
}

constexpr double kMountX = 2.466, kRear = 2.215;  // laser ahead of base_link; car's rear behind it

}  // namespace

TEST_CASE("laser: a wall 20 m ahead, every ray within 1 cm + resolution of the truth", "[plugins][laser]") {
  auto world = wallWorld(kMountX + 20.0);
  PluginFixture fx("laser", withPhysics(world.string(), {Fields{{"robot", "ego"}, {"laser_sensor", "true"}}}));
  auto scan = fx.output<msg::sensor_msgs::LaserScan>("/ego/front_laser_points");
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  fx.run(0.5);
  auto s = scan.takeLatest();
  auto o = odom.takeLatest();
  REQUIRE(s);
  REQUIRE(o);
  // declared geometry
  CHECK(s->ranges.size() == 180);
  CHECK(s->angle_min == Approx(-1.57f));
  CHECK(s->angle_max == Approx(1.57f));
  CHECK(s->angle_increment == Approx(3.14f / 179));
  CHECK(s->range_min == 1.5f);
  CHECK(s->range_max == 180.0f);
  CHECK(std::string(s->header.frame_id.view()) == "ego/front_laser_link");
  double sensor_x = o->pose.pose.position.x + kMountX;
  int on_wall = 0, beyond = 0;
  for (uint32_t i = 0; i < s->ranges.size(); ++i) {
    double a = s->angle_min + s->angle_increment * i;
    double truth = (kMountX + 20.0 - sensor_x) / std::cos(a);
    bool hits = std::abs(a) < M_PI / 2 - 1e-3 && std::abs((kMountX + 20.0 - sensor_x) * std::tan(a)) < 19.9;
    INFO("ray " << i << " at " << a << " rad: " << s->ranges[i] << " m, truth " << truth);
    if (hits && truth <= 180) {
      ++on_wall;
      CHECK(std::abs(s->ranges[i] - truth) <= 0.01 + 0.05);
    } else if (!hits) {
      ++beyond;
      CHECK(std::isinf(s->ranges[i]));  // REP 117: +inf, nothing within range
      CHECK(s->ranges[i] > 0);
    }
  }
  CHECK(on_wall > 80);
  CHECK(beyond > 60);
}

TEST_CASE("laser and distance_estimator: a car 25 m ahead, lead_dist is the gap to its rear", "[plugins][laser]") {
  double lead_x = kMountX + kRear + 25.0;
  PluginFixture fx("distance_estimator",
                   withPhysics("empty", {Fields{{"robot", "ego"}, {"laser_sensor", "true"}},
                                         Fields{{"robot", "lead"}, {"X", std::to_string(lead_x)}}}));
  auto dist = fx.output<msg::std_msgs::Float64>("/ego/lead_dist");
  auto rel = fx.output<msg::geometry_msgs::Twist>("/ego/rel_vel");
  auto odom = fx.output<msg::nav_msgs::Odometry>("/lead/odom");
  auto own = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  fx.run(1.0);
  auto d = dist.takeLatest();
  REQUIRE(d);
  double gap = odom.takeLatest()->pose.pose.position.x - kRear - (own.takeLatest()->pose.pose.position.x + kMountX);
  CHECK(std::abs(d->data - gap) < 0.05);
  CHECK(std::abs(d->data - 25.0) < 0.06);
  CHECK(std::abs(rel.takeLatest()->linear.z) < 0.05);  // both parked
}

TEST_CASE("laser: a second host in the same process sees its own cars, not the first one's", "[plugins][laser]") {
  // the ray-cast scene is the process's: a host started after another (an embedding program's
  // next episode) has its sim time from 0 again, and its states must still place its cars
  auto gapSeen = [](double ahead, double seconds) {
    PluginFixture fx("distance_estimator",
                     withPhysics("empty", {Fields{{"robot", "ego"}, {"laser_sensor", "true"}},
                                           Fields{{"robot", "lead"}, {"X", std::to_string(kMountX + kRear + ahead)}}}));
    auto dist = fx.output<msg::std_msgs::Float64>("/ego/lead_dist");
    fx.run(seconds);
    auto d = dist.takeLatest();
    REQUIRE(d);
    return d->data;
  };
  CHECK(std::abs(gapSeen(25.0, 2.0) - 25.0) < 0.06);
  CHECK(std::abs(gapSeen(40.0, 0.5) - 40.0) < 0.06);  // not the first host's 25 m, 1.5 s before its end
  CHECK(std::abs(gapSeen(12.0, 0.5) - 12.0) < 0.06);
}

TEST_CASE("distance_estimator: rel_vel follows a leader pulling away at 2 m/s", "[plugins][laser]") {
  double lead_x = kMountX + kRear + 25.0;
  PluginFixture fx(
      "distance_estimator",
      withPhysics("empty",
                  {Fields{{"robot", "ego"}, {"laser_sensor", "true"}},
                   Fields{{"robot", "lead"}, {"X", std::to_string(lead_x)}, {"speed", "2"}, {"cmd_speed", "2"}}}));
  auto rel = fx.output<msg::geometry_msgs::Twist>("/ego/rel_vel");
  fx.run(0.5);  // the default window: 10 scans, a third of a second
  while (rel.take()) {
  }
  fx.run(2.0);
  int n = 0;
  while (auto r = rel.take()) {
    ++n;
    INFO("scan " << n << ": rel_vel " << r->linear.z);
    CHECK(std::abs(r->linear.z - 2.0) < 0.2);  // 0.05 m range steps over a 1/3 s window
  }
  CHECK(n >= 55);
}

TEST_CASE("distance_estimator catvehicle mode: warm-up zeros, the 64/63 bias, 100 m when empty", "[plugins][laser]") {
  double lead_x = kMountX + kRear + 25.0;
  FixtureOptions o =
      withPhysics("empty",
                  {Fields{{"robot", "ego"}, {"laser_sensor", "true"}},
                   Fields{{"robot", "lead"}, {"X", std::to_string(lead_x)}, {"speed", "2"}, {"cmd_speed", "2"}}},
                  {{"mode", "catvehicle"}});
  o.extra_plugins.push_back("laser");
  o.extra_params["laser"] = {{"resolution", "0"}};  // exact ranges: the bias is 1.6 %
  {
    PluginFixture fx("distance_estimator", o);
    auto rel = fx.output<msg::geometry_msgs::Twist>("/ego/rel_vel");
    auto lead = fx.output<msg::nav_msgs::Odometry>("/lead/odom");
    fx.run(3.0);
    std::vector<double> v;
    while (auto r = rel.take()) v.push_back(r->linear.z);
    REQUIRE(v.size() >= 90);
    for (size_t i = 0; i < 63; ++i) CHECK(v[i] == 0.0);  // the original's warm-up
    double speed = lead.takeLatest()->twist.twist.linear.x;
    for (size_t i = 70; i < v.size(); ++i) {
      INFO("scan " << i + 1 << ": " << v[i] << " (leader at " << speed << " m/s)");
      CHECK(std::abs(v[i] - speed * 64.0 / 63.0) < 0.004);
    }
  }
  // nothing in view: the original's 100 m
  FixtureOptions empty =
      withPhysics("empty", {Fields{{"robot", "ego"}, {"laser_sensor", "true"}}}, {{"mode", "catvehicle"}});
  PluginFixture alone("distance_estimator", empty);
  auto d = alone.output<msg::std_msgs::Float64>("/ego/lead_dist");
  alone.run(0.2);
  REQUIRE(d.takeLatest());
  alone.run(0.1);
  CHECK(d.takeLatest()->data == 100.0);
}

TEST_CASE("laser: a sensor never sees its own vehicle, wherever it is mounted", "[plugins][laser]") {
  // inside the body, on the roof, behind the rear bumper facing back; a full circle each
  for (Fields mount : {Fields{{"x", "0"}, {"z", "0.9"}}, Fields{{"x", "0.5"}, {"z", "1.6"}},
                       Fields{{"x", "-2.3"}, {"z", "0.6"}, {"yaw", "3.1416"}}}) {
    mount["angle_min"] = "-3.1416";
    mount["angle_max"] = "3.1416";
    mount["samples"] = "720";
    mount["range_min"] = "0";
    PluginFixture fx("laser", withPhysics("empty", {Fields{{"robot", "ego"}, {"laser_sensor", "true"}}}, mount));
    auto scan = fx.output<msg::sensor_msgs::LaserScan>("/ego/front_laser_points");
    fx.run(0.2);
    auto s = scan.takeLatest();
    REQUIRE(s);
    int seen = 0;
    for (float r : s->ranges) seen += std::isfinite(r) ? 1 : 0;
    INFO("mount x " << mount["x"] << " z " << mount["z"]);
    CHECK(seen == 0);  // an empty world, and its own car invisible
  }
  // and another car is seen all the same from inside its own
  PluginFixture fx("laser", withPhysics("empty",
                                        {Fields{{"robot", "ego"}, {"laser_sensor", "true"}},
                                         Fields{{"robot", "other"}, {"X", "-20"}}},
                                        {{"x", "0"},
                                         {"z", "0.9"},
                                         {"angle_min", "-3.1416"},
                                         {"angle_max", "3.1416"},
                                         {"samples", "720"},
                                         {"range_min", "0"}}));
  auto scan = fx.output<msg::sensor_msgs::LaserScan>("/ego/front_laser_points");
  fx.run(0.2);
  auto s = scan.takeLatest();
  REQUIRE(s);
  int seen = 0;
  for (float r : s->ranges) seen += std::isfinite(r) ? 1 : 0;
  CHECK(seen > 5);
}

TEST_CASE("laser: bad input is one line naming the field", "[plugins][laser]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("laser_bad");
  auto run_with = [&](const std::string& laser) {
    writeFile(d / "s.yaml",
              "vehicles:\n  - {robot: ego, laser_sensor: true}\nplugins:\n  - plugin: physics_bullet\n" + laser);
    return run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "0.1"});
  };
  auto refused = [](const Result& r, const std::string& want) {
    INFO(r.err);
    CHECK(r.code == 1);
    REQUIRE(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(want));
    CHECK(noSharedMemoryLeft());
  };
  refused(run_with("  - {plugin: laser, params: {updateRate: 0}}\n"), "params.updateRate: value 0 is out of range");
  refused(run_with("  - {plugin: laser, params: {updateRate: -5}}\n"), "params.updateRate: value -5 is out of range");
  refused(run_with("  - {plugin: laser, params: {samples: 20000}}\n"),
          "params.samples: value 20000 is out of range [1.0, 16000.0]");
  refused(run_with("  - {plugin: laser, robot: ghost}\n"), "robot: 'ghost' is not a vehicle of this scenario");
  refused(run_with("  - {plugin: laser, params: {angle_min: 1, angle_max: -1}}\n"), "angle_max: is below angle_min");
}
