// gap_truth through the SDK's test fixture, with the kinematic car: the bumper-to-bumper gap to
// the car ahead and the leader's speed less one's own, against the cars' poses in /world/state
// worked out here by other means (angles, not arcs), across the ring's seam and on a straight road.
#include "../../support/ring_cars.hpp"

#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;

namespace {

struct Car {
  std::string robot;
  double deg, speed;  // where on the ring (degrees, counter-clockwise from +x) and how fast
};

}  // namespace

TEST_CASE(
    "gap_truth: on the ring each car's gap is the arc to the next car round less the two overhangs, "
    "across the seam at 180 degrees as anywhere, and rel_vel the leader's speed less its own",
    "[plugins][gap_truth]") {
  const double circumference = 260, r = circumference / (2 * M_PI);
  // in counter-clockwise order from the seam's near side: a at 170, b past the seam at 190,
  // c at 300 (the arc's wrap takes both of its branches: a's arc lies past the circumference)
  const std::vector<Car> cars = {{"a", 170, 5}, {"b", 190, 8}, {"c", 300, 3}};
  FixtureOptions o;
  o.step = 0.05;
  o.extra_plugins = {"physics_kinematic"};
  o.extra_params = {{"physics_kinematic", {{"world", "ring"}, {"circumference", "260"}}}};
  for (auto& c : cars) o.vehicles.push_back(catsim::test::ringCar(c.robot, c.deg, c.speed, r));
  PluginFixture fx("gap_truth", o);
  auto desc = fx.output<msg::catsim_msgs::WorldDescription>("/world/description");
  auto state = fx.output<msg::gazebo_msgs::ModelStates>("/world/state");
  std::vector<catsim::sdk::Subscriber<msg::std_msgs::Float64>> dist;
  std::vector<catsim::sdk::Subscriber<msg::geometry_msgs::Twist>> rel;
  for (auto& c : cars) {
    dist.push_back(fx.output<msg::std_msgs::Float64>("/" + c.robot + "/lead_dist"));
    rel.push_back(fx.output<msg::geometry_msgs::Twist>("/" + c.robot + "/rel_vel"));
  }

  fx.step(1);
  auto d = desc.takeLatest();
  REQUIRE(d);
  const auto shape = catsim::test::overhangsOf(*d);
  REQUIRE(shape.front > 1);
  REQUIRE(shape.rear > 0.5);
  for (int tick = 0; tick < 20; ++tick) {
    auto st = state.takeLatest();
    REQUIRE(st);
    REQUIRE(st->name.size() == cars.size());
    // each car's angle and speed along the circle, from its pose and twist
    std::vector<double> angle, along;
    for (size_t i = 0; i < cars.size(); ++i) {
      const auto& p = st->pose[i].position;
      const auto& v = st->twist[i].linear;
      angle.push_back(std::atan2(p.y, p.x));
      along.push_back((-p.y * v.x + p.x * v.y) / std::hypot(p.x, p.y));
    }
    for (size_t i = 0; i < cars.size(); ++i) {
      const size_t lead = (i + 1) % cars.size();  // the next one counter-clockwise
      double turn = angle[lead] - angle[i];       // in (0, 2 pi), by whole turns
      while (turn <= 0) turn += 2 * M_PI;
      auto g = dist[i].takeLatest();
      auto v = rel[i].takeLatest();
      REQUIRE(g);
      REQUIRE(v);
      CAPTURE(tick, cars[i].robot);
      CHECK(g->data == Approx(turn * r - shape.front - shape.rear).epsilon(0).margin(1e-9));
      CHECK(v->linear.z == Approx(along[lead] - along[i]).epsilon(0).margin(1e-9));
      if (tick == 0) {
        // and the numbers are the layout's (the cars have driven one 50 ms tick): a's leader
        // is 20 degrees on, b's 110, c's 230; the leader's speed less its own, 3, -5, 2 m/s
        const double deg[] = {20, 110, 230};
        CHECK(g->data == Approx(deg[i] * M_PI / 180 * r - shape.front - shape.rear).margin(0.5));
        CHECK(v->linear.z == Approx(cars[lead].speed - cars[i].speed).margin(0.3));
      }
    }
    fx.step(1);
  }
}

TEST_CASE(
    "gap_truth: on a straight road the gap is to the nearest car ahead in the lane, and a car with "
    "none ahead reads empty_value",
    "[plugins][gap_truth]") {
  FixtureOptions o;
  o.step = 0.05;
  o.params = {{"empty_value", "250"}};
  o.extra_plugins = {"physics_kinematic"};
  o.vehicles = {{{"robot", "back"}, {"X", "0"}, {"speed", "6"}, {"cmd_speed", "6"}},
                {{"robot", "front"}, {"X", "30"}, {"speed", "4"}, {"cmd_speed", "4"}},
                {{"robot", "aside"}, {"X", "15"}, {"Y", "6"}, {"speed", "4"}, {"cmd_speed", "4"}}};
  PluginFixture fx("gap_truth", o);
  auto desc = fx.output<msg::catsim_msgs::WorldDescription>("/world/description");
  auto state = fx.output<msg::gazebo_msgs::ModelStates>("/world/state");
  auto back = fx.output<msg::std_msgs::Float64>("/back/lead_dist");
  auto back_rel = fx.output<msg::geometry_msgs::Twist>("/back/rel_vel");
  auto front = fx.output<msg::std_msgs::Float64>("/front/lead_dist");
  auto front_rel = fx.output<msg::geometry_msgs::Twist>("/front/rel_vel");
  fx.step(1);
  auto d = desc.takeLatest();
  REQUIRE(d);
  const auto shape = catsim::test::overhangsOf(*d);
  fx.step(5);
  auto st = state.takeLatest();
  REQUIRE(st);
  // /world/state in the scenario's order: back, front, aside (6 m to the side: not in the lane)
  const double dx = st->pose[1].position.x - st->pose[0].position.x;
  auto g = back.takeLatest();
  REQUIRE(g);
  CHECK(g->data == Approx(dx - shape.front - shape.rear).epsilon(0).margin(1e-9));
  CHECK(back_rel.takeLatest()->linear.z ==
        Approx(st->twist[1].linear.x - st->twist[0].linear.x).epsilon(0).margin(1e-9));
  auto none = front.takeLatest();
  REQUIRE(none);
  CHECK(none->data == 250.0);
  CHECK(front_rel.takeLatest()->linear.z == 0.0);
}
