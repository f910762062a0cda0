#include "bus/bus.hpp"
#include "bus/protocol.hpp"
#include "config/scenario.hpp"

#include <catch2/catch.hpp>

using namespace catsim::core;

TEST_CASE("checkTopicName accepts ROS names and refuses what iceoryx cannot hold", "[core][names]") {
  CHECK(checkTopicName("/ego/vel").ok());
  CHECK(checkTopicName("/a_1/b2/c").ok());
  CHECK(checkTopicName("/clock").ok());
  CHECK_THAT(checkTopicName("ego/vel").why(), Catch::Contains("start with '/'"));
  CHECK_THAT(checkTopicName("/ego,vel").why(), Catch::Contains("','"));
  CHECK_THAT(checkTopicName("/ego vel").why(), Catch::Contains("' '"));
  CHECK_THAT(checkTopicName("/ego//vel").why(), Catch::Contains("empty segment"));
  CHECK_THAT(checkTopicName("/ego/").why(), Catch::Contains("ends with"));
  CHECK_THAT(checkTopicName("/1ego").why(), Catch::Contains("digit"));
  CHECK(checkTopicName("/" + std::string(99, 'a')).ok());
  CHECK_THAT(checkTopicName("/" + std::string(100, 'a')).why(), Catch::Contains("at most 100"));
}

TEST_CASE("resolveTopic expands ~ to the robot namespace", "[core][names]") {
  CHECK(resolveTopic("~/vel", "ego", "") == "/ego/vel");
  CHECK(resolveTopic("vel", "ego", "") == "/ego/vel");
  CHECK(resolveTopic("/clock", "ego", "") == "/clock");
  CHECK_THROWS_WITH(resolveTopic("~/vel", "", "x: "), Catch::Contains("no robot"));
}

TEST_CASE("toServiceName maps a channel to an iceoryx service triple", "[core][bus]") {
  auto n = toServiceName("/ego/vel", "geometry_msgs/Twist");
  REQUIRE(n);
  CHECK(n->service == "/ego/vel");
  CHECK(n->instance == "geometry_msgs/Twist");
  CHECK(n->event == "catsim");
  CHECK_THAT(toServiceName("/a,b", "t").why(), Catch::Contains("','"));
  CHECK_THAT(toServiceName("/" + std::string(120, 'x'), "t").why(), Catch::Contains("at most 100"));
  CHECK_THAT(toServiceName("/a", "").why(), Catch::Contains("empty"));
  CHECK_THROWS_WITH(*toServiceName("/a b", "t"), Catch::Contains("space"));  // a refusal read as a value
}

TEST_CASE("checkRobotName takes one segment", "[core][names]") {
  CHECK(checkRobotName("catvehicle").ok());
  CHECK_FALSE(checkRobotName("a/b").ok());
  CHECK_FALSE(checkRobotName("").ok());
  CHECK_FALSE(checkRobotName("my car").ok());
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

TEST_CASE("the graph text reads back as written, whatever its names hold, and a cut one still reads", "[core][names]") {
  Graph g;
  g.host_pid = 4242;
  g.scenario = "/tmp/a \"quoted\" path\\with: colons, [brackets] # and a hash\n\tand\x01 more \xc3\xa9";
  g.step_ns = 10000000;
  CHECK(readGraph(writeGraph(g, 100000))->topics.empty());
  for (int i = 0; i < 3000; ++i)
    g.topics.push_back({"/car" + std::to_string(i) + "/vel",
                        "geometry_msgs/Twist",
                        48u + static_cast<uint32_t>(i),
                        {"physics_bullet"},
                        i % 2 ? std::vector<std::string>{} : std::vector<std::string>{"a", "b"}});
  g.topics.push_back({"/odd", "std_msgs/String", 0, {"x\"y", "back\\slash", "{not: a map}"}, {"- dash", "'q'"}});
  std::string text = writeGraph(g, 1 << 24);
  auto back = readGraph(text);
  REQUIRE(back);
  CHECK(back->host_pid == 4242);
  CHECK(back->scenario == g.scenario);
  CHECK(back->step_ns == g.step_ns);
  REQUIRE(back->topics.size() == g.topics.size());
  for (size_t i = 0; i < g.topics.size(); ++i) {
    CHECK(back->topics[i].name == g.topics[i].name);
    CHECK(back->topics[i].type == g.topics[i].type);
    CHECK(back->topics[i].max_size == g.topics[i].max_size);
    CHECK(back->topics[i].publishers == g.topics[i].publishers);
    CHECK(back->topics[i].subscribers == g.topics[i].subscribers);
  }
  // read without YAML (the fast path), and a graph in another YAML style still reads
  auto fast = readWrittenGraph(text);
  REQUIRE(fast);
  CHECK(fast->topics.size() == g.topics.size());
  CHECK(fast->topics.back().publishers == g.topics.back().publishers);
  const char* block =
      "host_pid: 7\nscenario: s.yaml\nstep_ns: 1000\ntopics:\n  - name: /a\n    type: std_msgs/String\n"
      "    max_size: 9\n    publishers: [x]\n    subscribers: []\n";
  CHECK_FALSE(readWrittenGraph(block));
  auto other = readGraph(block);
  REQUIRE(other);
  REQUIRE(other->topics.size() == 1);
  CHECK(other->topics[0].publishers == std::vector<std::string>{"x"});
  // cut to fit: whole topics only, and it still reads
  auto cut = readGraph(writeGraph(g, 4000));
  REQUIRE(cut);
  CHECK(cut->topics.size() > 10);
  CHECK(cut->topics.size() < g.topics.size());
  CHECK(cut->topics.back().name == "/car" + std::to_string(cut->topics.size() - 1) + "/vel");
}
