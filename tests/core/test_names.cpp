#include "bus/bus.hpp"
#include "config/scenario.hpp"

#include <catch2/catch.hpp>

using namespace catsim::core;

TEST_CASE("checkTopicName accepts ROS names and refuses what iceoryx cannot hold", "[core][names]") {
  CHECK(checkTopicName("/ego/vel").empty());
  CHECK(checkTopicName("/a_1/b2/c").empty());
  CHECK(checkTopicName("/clock").empty());
  CHECK_THAT(checkTopicName("ego/vel"), Catch::Contains("start with '/'"));
  CHECK_THAT(checkTopicName("/ego,vel"), Catch::Contains("','"));
  CHECK_THAT(checkTopicName("/ego vel"), Catch::Contains("' '"));
  CHECK_THAT(checkTopicName("/ego//vel"), Catch::Contains("empty segment"));
  CHECK_THAT(checkTopicName("/ego/"), Catch::Contains("ends with"));
  CHECK_THAT(checkTopicName("/1ego"), Catch::Contains("digit"));
  CHECK(checkTopicName("/" + std::string(99, 'a')).empty());
  CHECK_THAT(checkTopicName("/" + std::string(100, 'a')), Catch::Contains("at most 100"));
}

TEST_CASE("resolveTopic expands ~ to the robot namespace", "[core][names]") {
  CHECK(resolveTopic("~/vel", "ego", "") == "/ego/vel");
  CHECK(resolveTopic("vel", "ego", "") == "/ego/vel");
  CHECK(resolveTopic("/clock", "ego", "") == "/clock");
  CHECK_THROWS_WITH(resolveTopic("~/vel", "", "x: "), Catch::Contains("no robot"));
}

TEST_CASE("toServiceName maps a channel to an iceoryx service triple", "[core][bus]") {
  ServiceName n;
  REQUIRE(toServiceName("/ego/vel", "geometry_msgs/Twist", n).empty());
  CHECK(n.service == "/ego/vel");
  CHECK(n.instance == "geometry_msgs/Twist");
  CHECK(n.event == "catsim");
  CHECK_THAT(toServiceName("/a,b", "t", n), Catch::Contains("','"));
  CHECK_THAT(toServiceName("/" + std::string(120, 'x'), "t", n), Catch::Contains("at most 100"));
  CHECK_THAT(toServiceName("/a", "", n), Catch::Contains("empty"));
}

TEST_CASE("checkRobotName takes one segment", "[core][names]") {
  CHECK(checkRobotName("catvehicle").empty());
  CHECK_FALSE(checkRobotName("a/b").empty());
  CHECK_FALSE(checkRobotName("").empty());
  CHECK_FALSE(checkRobotName("my car").empty());
}

TEST_CASE("parseOverride reads roslaunch-style name:=value", "[core][config]") {
  std::map<std::string, std::string> m;
  CHECK(parseOverride("robot:=ego", m));
  CHECK(parseOverride("X:=0.0", m));
  CHECK(parseOverride("empty:=", m));
  CHECK_FALSE(parseOverride("configs/a.yaml", m));
  CHECK_FALSE(parseOverride(":=x", m));
  CHECK(m["robot"] == "ego");
  CHECK(m["X"] == "0.0");
  CHECK(m["empty"].empty());
}
