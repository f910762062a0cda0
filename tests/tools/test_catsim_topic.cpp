// catsim-topic as a second process attached to a running host.
#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {
// a host that runs until stopped, paced at real time
struct RunningHost {
  fs::path dir = tempDir("topic");
  std::unique_ptr<Child> child;
  explicit RunningHost(const std::string& scenario) {
    ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
    writeFile(dir / "s.yaml", scenario);
    child = std::make_unique<Child>(
        std::vector<std::string>{bin("catsim-host"), (dir / "s.yaml").string(), "--rtf", "1"}, dir);
    REQUIRE(eventually([] { return hostStarted(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
  }
  Result stop() {
    child->signal(SIGINT);
    return child->wait(std::chrono::seconds(20));
  }
};
Result topic(std::vector<std::string> args) {
  args.insert(args.begin(), bin("catsim-topic"));
  return run(args, std::chrono::seconds(30));
}
}  // namespace

TEST_CASE("catsim-topic says at once when no host runs", "[integration][tools]") {
  REQUIRE(noSharedMemoryLeft());
  auto t0 = std::chrono::steady_clock::now();
  Result r = topic({"list"});
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("no catsim-host is running"));
}

TEST_CASE("catsim-topic list, info, echo, hz and pub against a running host", "[integration][tools]") {
  auto log = tempDir("topiclog") / "probe.txt";
  RunningHost h(
      "plugins:\n"
      "  - {plugin: stepvel, robot: ego, params: {constVel: 2.5, strAngle: 0.1}}\n"
      "  - {plugin: probe, robot: p, remap: {~/in: /p/inbox}, params: {file: \"" +
      log.string() + "\"}}\n");

  Result list = topic({"list"});
  INFO(list.err);
  REQUIRE(list.code == 0);
  CHECK_THAT(list.out, Catch::Contains("/ego/cmd_vel") && Catch::Contains("geometry_msgs/Twist") &&
                           Catch::Contains("ego.stepvel") && Catch::Contains("/clock") &&
                           Catch::Contains("rosgraph_msgs/Clock") && Catch::Contains("/p/inbox") &&
                           Catch::Contains("p.probe"));

  Result info = topic({"info", "/ego/cmd_vel"});
  CHECK(info.code == 0);
  CHECK_THAT(info.out, Catch::Contains("9f195f881246fdfa2798d1d3eebca84a") && Catch::Contains("Vector3  linear"));

  Result echo = topic({"echo", "/ego/cmd_vel", "-n", "2"});
  CHECK(echo.code == 0);
  CHECK_THAT(echo.out,
             Catch::Contains("linear:\n  x: 2.5") && Catch::Contains("angular:\n  x: 0.0\n  y: 0.0\n  z: 0.1"));

  // simulation time advances on /clock
  Result clock = topic({"echo", "/clock", "-n", "200", "--csv"});
  REQUIRE(clock.code == 0);
  std::stringstream ss(clock.out);
  std::string header, first, line, last;
  std::getline(ss, header);
  std::getline(ss, first);
  while (std::getline(ss, line))
    if (!line.empty()) last = line;
  CHECK(header == "Time,clock.secs,clock.nsecs");
  CHECK(std::stod(last) > std::stod(first));

  Result hz = topic({"hz", "/ego/cmd_vel", "-n", "2"});
  CHECK(hz.code == 0);
  CHECK_THAT(hz.out, Catch::Contains("average rate: 20.000 Hz sim time"));

  Result pub = topic({"pub", "/p/inbox", "std_msgs/UInt32", "{data: 4242}"});
  CHECK(pub.code == 0);
  Result wrong = topic({"pub", "/p/inbox", "std_msgs/Float64", "{data: 1}"});
  CHECK(wrong.code == 2);
  CHECK_THAT(wrong.err, Catch::Contains("carries std_msgs/UInt32"));
  Result badyaml = topic({"pub", "/p/inbox", "std_msgs/UInt32", "{dta: 1}"});
  CHECK(badyaml.code == 2);
  CHECK_THAT(badyaml.err, Catch::Contains("unknown key 'dta'"));

  Result stopped = h.stop();
  CHECK(stopped.code == 0);
  CHECK_THAT(readFile(log), Catch::Contains("value=4242"));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("catsim-topic echo ends when the host stops", "[integration][tools]") {
  RunningHost h("plugins:\n  - {plugin: stepvel, robot: ego}\n");
  fs::create_directories(h.dir / "echo");
  Child echo({bin("catsim-topic"), "echo", "/ego/cmd_vel"}, h.dir / "echo");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(h.stop().code == 0);
  Result r = echo.wait(std::chrono::seconds(10));
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("the host has stopped"));
  CHECK_THAT(r.out, Catch::Contains("linear:"));
}

TEST_CASE("catsim-topic hz and echo leave with our one line when the host stops, never iceoryx's",
          "[integration][tools]") {
  for (int round = 0; round < 3; ++round) {
    RunningHost h("plugins:\n  - {plugin: stepvel, robot: ego}\n");
    auto hz_dir = tempDir("hz_stop"), echo_dir = tempDir("echo_stop");
    Child hz({bin("catsim-topic"), "hz", "/ego/cmd_vel"}, hz_dir);
    Child echo({bin("catsim-topic"), "echo", "/nobody/publishes"}, echo_dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    REQUIRE(h.stop().code == 0);
    for (Child* c : {&hz, &echo}) {
      Result r = c->wait(std::chrono::seconds(20));
      INFO("round " << round << " stderr: " << r.err);
      CHECK(r.code < 128);
      for (auto& line : r.errLines()) CHECK_THAT(line, Catch::StartsWith("catsim-topic: "));
    }
    CHECK(noSharedMemoryLeft());
  }
}

TEST_CASE("catsim-topic echo -n 1 prints the newest message, not one kept from a tool that left",
          "[integration][tools]") {
  RunningHost h(
      "vehicles:\n  - {robot: ego}\nplugins:\n  - {plugin: physics_kinematic, params: {world: empty}}\n"
      "  - {plugin: stepvel, robot: ego, params: {constVel: 2.0}}\n");
  auto stamp = [](const std::string& out) {
    // the odometry's header stamp: secs, then nsecs
    auto s = out.find("secs: "), n = out.find("nsecs: ");
    REQUIRE(s != std::string::npos);
    REQUIRE(n != std::string::npos);
    return std::stod(out.substr(s + 6)) + std::stod(out.substr(n + 7)) * 1e-9;
  };
  Result first = topic({"echo", "/ego/odom", "-n", "1"});
  INFO(first.err);
  REQUIRE(first.code == 0);
  double t1 = stamp(first.out);
  // the run goes on at real time with nobody on /ego/odom for 2 s
  std::this_thread::sleep_for(std::chrono::seconds(2));
  Result second = topic({"echo", "/ego/odom", "-n", "1"});
  REQUIRE(second.code == 0);
  double t2 = stamp(second.out);
  INFO("first stamp " << t1 << " s, second " << t2 << " s");
  CHECK(t2 >= t1 + 1.5);
  // a latched channel still gives what it keeps at once (the world's description)
  Result desc = topic({"echo", "/world/description", "-n", "1"});
  CHECK(desc.code == 0);
  CHECK_THAT(desc.out, Catch::Contains("world: \"empty\""));
  CHECK(h.stop().code == 0);
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("the README's catsim-topic block: pub drives the neighbourhood's car that nothing else drives",
          "[integration][tools]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("readme_pub");
  Child host({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "driver:=none",
              "--rtf", "1", "--duration", "120", "--quiet"},
             d);
  REQUIRE(eventually([] { return hostStarted(); }));
  for (const char* cmd : {"list", "types"}) CHECK(topic({cmd}).code == 0);
  CHECK(topic({"echo", "/clock", "-n", "3"}).code == 0);
  CHECK(topic({"echo", "/catvehicle/vel", "-n", "1"}).code == 0);
  CHECK(topic({"hz", "/catvehicle/odom", "-n", "1"}).code == 0);
  Child pub({bin("catsim-topic"), "pub", "/catvehicle/cmd_vel", "geometry_msgs/Twist",
             "{linear: {x: 5.0}, angular: {z: 0.2}}", "-r", "20"},
            tempDir("readme_pub_pub"));
  // the car settles at the commanded 5 m/s (with stepvel also driving it, it sat between 5 and 3)
  double v = 0;
  bool settled = eventually(
      [&] {
        Result e = topic({"echo", "/catvehicle/vel", "-n", "1"});
        auto at = e.out.find("linear:\n  x: ");
        if (e.code != 0 || at == std::string::npos) return false;
        v = std::stod(e.out.substr(at + 13));
        return std::abs(v - 5.0) < 0.15;
      },
      std::chrono::seconds(40));
  INFO("speed " << v);
  CHECK(settled);
  pub.signal(SIGINT);
  CHECK(pub.wait(std::chrono::seconds(20)).code == 0);
  host.signal(SIGINT);
  CHECK(host.wait(std::chrono::seconds(20)).code == 0);
  CHECK(noSharedMemoryLeft());
}
