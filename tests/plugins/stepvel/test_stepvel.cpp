// stepvel through the SDK's test fixture (the real host, in-process).
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

namespace gm = catsim::msg::geometry_msgs;

static catsim::testing::FixtureOptions on(const std::string& robot, std::map<std::string, std::string> params) {
  catsim::testing::FixtureOptions o;
  o.robot = robot;
  o.params = std::move(params);
  return o;
}

TEST_CASE("stepvel publishes its constant command at updateRate", "[plugins][stepvel]") {
  catsim::testing::PluginFixture fx("stepvel",
                                    on("ego", {{"constVel", "2.5"}, {"strAngle", "-0.2"}, {"updateRate", "20"}}));
  auto cmd = fx.output<gm::Twist>("/ego/cmd_vel");
  fx.run(1.0);
  int n = 0;
  double last_x = 0, last_z = 0;
  while (auto m = cmd.take()) {
    ++n;
    last_x = m->linear.x;
    last_z = m->angular.z;
  }
  CHECK(n == 21);  // at the first tick, then every 50 ms up to and including 1 s
  CHECK(last_x == 2.5);
  CHECK(last_z == -0.2);
  CHECK(fx.simTimeNs() == 1000000000);
}

TEST_CASE("stepvel sends zero before startTime", "[plugins][stepvel]") {
  catsim::testing::PluginFixture fx("stepvel", on("car", {{"constVel", "4"}, {"startTime", "0.5"}}));
  auto cmd = fx.output<gm::Twist>("/car/cmd_vel");
  fx.run(0.4);
  auto early = cmd.takeLatest();
  REQUIRE(early);
  CHECK(early->linear.x == 0.0);
  fx.run(0.2);
  auto late = cmd.takeLatest();
  REQUIRE(late);
  CHECK(late->linear.x == 4.0);
  CHECK(late.info().sim_time_ns >= 500000000);
}

TEST_CASE("stepvel refuses a steering angle beyond the car's lock", "[plugins][stepvel]") {
  CHECK_THROWS_WITH(catsim::testing::PluginFixture("stepvel", on("ego", {{"strAngle", "0.8"}})),
                    Catch::Contains("strAngle") && Catch::Contains("out of range"));
}

TEST_CASE("PluginFixture errors name the fixture and the option the test set", "[plugins][fixture]") {
  try {
    catsim::testing::PluginFixture fx("stepvel", on("ego", {{"constVel", "fast"}}));
    FAIL("the fixture accepted constVel: fast");
  } catch (const catsim::Error& e) {
    std::string what = e.what();
    CHECK_THAT(what, Catch::StartsWith("PluginFixture(\"stepvel\"): plugins[0].params.constVel: expected double"));
    CHECK_THAT(what, !Catch::Contains("/tmp") && !Catch::Contains(".yaml"));
  }
  CHECK_THROWS_WITH(catsim::testing::PluginFixture("warp_drive"),
                    Catch::StartsWith("PluginFixture(\"warp_drive\"): plugins[0].plugin: unknown plugin 'warp_drive'"));
}
