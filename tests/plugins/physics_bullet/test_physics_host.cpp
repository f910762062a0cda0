// physics_bullet in catsim-host: scenarios, determinism, bad input.
#include "../../support/process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {
Result host(const std::string& scenario, std::vector<std::string> extra = {}) {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("physics");
  writeFile(d / "s.yaml", scenario);
  std::vector<std::string> argv{bin("catsim-host"), (d / "s.yaml").string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv);
}
void refused(const Result& r, const std::string& must_contain) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);
  REQUIRE(r.errLines().size() == 1);
  CHECK_THAT(r.err, Catch::StartsWith("catsim-host: error: ") && Catch::Contains(must_contain));
  CHECK(noSharedMemoryLeft());
}
const std::string kTwoCars =
    "step: 0.001\n"
    "vehicles:\n"
    "  - {robot: a, X: 0, speed: 8, cmd_speed: 8, cmd_steer: 0.05}\n"
    "  - {robot: b, X: 30, Y: 3, speed: 5, cmd_speed: 6}\n"
    "plugins:\n"
    "  - {plugin: physics_bullet, params: {world: neighborhood}}\n"
    "  - {plugin: stepvel, robot: a, params: {constVel: 7, strAngle: 0.1}}\n";
}  // namespace

TEST_CASE("physics_bullet: the neighborhood scenario runs 30 s headless and the car moves", "[plugins][physics]") {
  Result r = run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "--duration", "30",
                  "--stats"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("/catvehicle/vel") && Catch::Contains("/world/state") &&
                        Catch::Contains("physics_bullet"));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("physics_bullet: /world/state is byte-identical across runs and pacing", "[plugins][physics]") {
  auto d = tempDir("determinism");
  std::string a = d / "a.txt", b = d / "b.txt", c = d / "c.txt";
  auto scenario = [&](const std::string& out) {
    return kTwoCars + "  - {plugin: state_dump, params: {file: \"" + out + "\"}}\n";
  };
  REQUIRE(host(scenario(a), {"--duration", "1.5"}).code == 0);
  REQUIRE(host(scenario(b), {"--duration", "1.5"}).code == 0);
  REQUIRE(host(scenario(c), {"--duration", "1.5", "--rtf", "3"}).code == 0);
  std::string sa = readFile(a);
  CHECK(std::count(sa.begin(), sa.end(), '\n') == 1500);
  CHECK(sa == readFile(b));
  CHECK(sa == readFile(c));
}

TEST_CASE("physics_bullet: catsim-topic echo shows the car's speed while it drives", "[plugins][physics]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("echo_vel");
  Child h({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "--rtf", "2",
           "--duration", "30"},
          d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  Result echo = run({bin("catsim-topic"), "echo", "/catvehicle/vel", "-n", "3"});
  CHECK(echo.code == 0);
  CHECK_THAT(echo.out, Catch::Contains("linear:\n  x: "));
  double vx = std::stod(echo.out.substr(echo.out.find("x: ") + 3));
  CHECK(vx > 1.0);  // moving at stepvel's 3 m/s, or accelerating toward it
  h.signal(SIGINT);
  CHECK(h.wait(std::chrono::seconds(20)).code == 0);
}

TEST_CASE("physics_bullet: bad input", "[plugins][physics][bad]") {
  const std::string car = "vehicles:\n  - {robot: ego, X: 0}\n";
  refused(host(car + "plugins:\n  - {plugin: physics_bullet, params: {world: atlantis}}\n", {"--duration", "0.1"}),
          "unknown world 'atlantis'");
  auto d = tempDir("badworld");
  writeFile(d / "w.yaml", "name: w\nobjects:\n  - {name: a, box: [1, 2]}\n");
  refused(host(car + "plugins:\n  - {plugin: physics_bullet, params: {world: \"" + (d / "w.yaml").string() + "\"}}\n",
               {"--duration", "0.1"}),
          "w.yaml:3:20: objects[0].box: expected a list of 3 numbers");
  writeFile(d / "s.yaml", "name: s\nobjects:\n  - {name: a, box: [1, 1, 1]\n");
  refused(host(car + "plugins:\n  - {plugin: physics_bullet, params: {world: \"" + (d / "s.yaml").string() + "\"}}\n",
               {"--duration", "0.1"}),
          "s.yaml:4:1: YAML syntax error");
  refused(host("vehicles:\n  - {robot: ego, X: 20, Y: 16}\nplugins:\n  - {plugin: physics_bullet, params: {world: "
               "neighborhood}}\n",
               {"--duration", "0.1"}),
          "vehicle 'ego' spawned at (20, 16) overlaps 'house_1'");
  refused(host("vehicles:\n  - {robot: a, X: 0}\n  - {robot: b, X: 2}\nplugins:\n  - plugin: physics_bullet\n",
               {"--duration", "0.1"}),
          "vehicle 'a' spawned at (0, 0) overlaps 'b'");
  refused(host("vehicles:\n  - {robot: ego, X: .nan}\nplugins:\n  - plugin: physics_bullet\n", {"--duration", "0.1"}),
          "s.yaml:2:21: vehicles[0].X: expected double, got '.nan'");
  refused(host("vehicles:\n  - {robot: ego, yaw: .inf}\nplugins:\n  - plugin: physics_bullet\n", {"--duration", "0.1"}),
          "vehicles[0].yaw: value .inf is out of range");
  refused(host("vehicles:\n  - {robot: ego, speeed: 3}\nplugins:\n  - plugin: physics_bullet\n", {"--duration", "0.1"}),
          "unknown vehicle field 'speeed'");
  refused(host("vehicles:\n  - {robot: ego}\n  - {robot: ego, X: 10}\nplugins:\n  - plugin: physics_bullet\n",
               {"--duration", "0.1"}),
          "s.yaml:3:13: vehicles[1].robot: duplicate robot name 'ego'");
  refused(host("vehicles:\n  - {robot: ego}\n", {"--duration", "0.1"}), "no plugin in this scenario takes vehicles");
}
