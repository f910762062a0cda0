// Scale: channels inside the host spend no broker port; other processes get a channel when
// they ask (within the broker's room, one line beyond it); a 1000-car ring runs with every
// per-vehicle topic recorded, a tool attaches to one car, and the bag does not change.
#include "../support/process.hpp"

#include <catsim/bag/bag.hpp>

#include <catch2/catch.hpp>

#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

std::string config(const std::string& name) {
  return std::string(CATSIM_SOURCE_DIR) + "/configs/" + name;
}

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// the isolated host's PID once tools can join it (its broker is up)
bool joinable(pid_t host) {
  Result r = run({bin("catsim-topic"), "--host", std::to_string(host), "list"}, std::chrono::seconds(10));
  return r.code == 0 && r.out.find("/clock") != std::string::npos;
}

/// a scenario (its text, written to d/s.yaml) in an isolated host at real time for `duration`
/// s, once tools can join it
std::unique_ptr<Child> joinedHost(const fs::path& d, const std::string& scenario, const std::string& duration) {
  writeFile(d / "s.yaml", scenario);
  auto host =
      std::make_unique<Child>(std::vector<std::string>{bin("catsim-host"), "--isolated", (d / "s.yaml").string(),
                                                       "--rtf", "1", "--duration", duration},
                              tempDir(d.filename().string() + "_host"));
  REQUIRE(eventually([&] { return joinable(host->pid()); }, std::chrono::seconds(60)));
  return host;
}

/// a scenario of n counters (robots r0 ... r<n-1>), each publishing /r<i>/count
fs::path counters(const std::string& tag, int n) {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR, 1);
  auto d = tempDir(tag);
  std::string s = "plugins:\n";
  for (int i = 0; i < n; ++i) s += "  - {plugin: counter, robot: r" + std::to_string(i) + "}\n";
  writeFile(d / "s.yaml", s);
  return d;
}

}  // namespace

TEST_CASE("scale: 520 robots' channels stay in the host and spend none of the broker's 512 publishers",
          "[integration][scale]") {
  auto d = counters("many", 520);
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "0.2", "--stats"});
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("/r519/count") && Catch::Contains("r519.counter"));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("scale: a tool gets the channels it asks for within the broker's room, one line for each beyond it",
          "[integration][scale]") {
  // 70 channels of one chunk class: the pools keep room for 64 of them (and /clock) at once
  auto d = counters("offers", 70);
  Child host({bin("catsim-host"), "--isolated", (d / "s.yaml").string(), "--rtf", "1", "--duration", "30"},
             tempDir("offers_host"));
  REQUIRE(eventually([&] { return joinable(host.pid()); }, std::chrono::seconds(20)));
  Child rec({bin("catsim-bag"), "--host", std::to_string(host.pid()), "record", "-a", "-O", (d / "all.bag").string()},
            tempDir("offers_rec"));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  rec.signal(SIGINT);
  Result rr = rec.wait(std::chrono::seconds(20));
  INFO(rr.err);
  CHECK(rr.code == 0);
  host.signal(SIGINT);
  Result rh = host.wait(std::chrono::seconds(20));
  INFO(rh.err);
  CHECK(rh.code == 0);
  // 71 asked for (70 counters and /clock), 65 given, 6 refused in one line each
  CHECK(countOf(rh.err, "refused: the broker's pools keep room for 65 channels of 256-byte chunks") == 6);
  CHECK(countOf(rh.err, "catsim-bag (pid " + std::to_string(rec.pid() > 0 ? rec.pid() : 0)) <= 6);
  catsim::bag::Reader bag((d / "all.bag").string());
  std::set<std::string> got;
  for (auto& c : bag.info().connections)
    if (bag.info().counts.count(c.id) && bag.info().counts.at(c.id) > 0) got.insert(c.topic);
  CHECK(got.size() == 65);
  for (int i = 0; i < 70; ++i) {
    std::string topic = "/r" + std::to_string(i) + "/count";
    bool refused = rh.err.find("asked for " + topic + ": refused") != std::string::npos;
    CHECK(got.count(topic) == (refused ? 0u : 1u));
  }
}

TEST_CASE("scale: 1000 cars with physics alone: tools read 40 cars, and one drives a car the host hears nowhere else",
          "[integration][scale]") {
  // 1000 /carK/cmd_vel the host subscribes and nothing in it publishes: with its own broker
  // it listens only when a tool asks, so the broker's subscriber ports stay for the tools
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("deaf");
  auto host = joinedHost(d,
                         "step: 0.01\nvehicles:\n  - {repeat: 1000, robot: car$(index), X: $(eval 12 * index)}\n"
                         "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n",
                         "60");
  const std::string pid = std::to_string(host->pid());
  std::vector<std::string> topics;
  for (int i = 0; i < 40; ++i) topics.push_back("/car" + std::to_string(25 * i) + "/vel");
  std::vector<std::string> rec = {bin("catsim-bag"), "--host", pid, "record", "-O", (d / "forty.bag").string()};
  rec.insert(rec.end(), topics.begin(), topics.end());
  Child recorder(rec, tempDir("deaf_rec"));
  Child drive({bin("catsim-topic"), "--host", pid, "pub", "/car999/cmd_vel", "geometry_msgs/Twist", "{linear: {x: 5}}",
               "-r", "20"},
              tempDir("deaf_pub"));
  Result echo;
  bool moving = eventually(
      [&] {
        echo = run({bin("catsim-topic"), "--host", pid, "echo", "/car999/vel", "-n", "1"}, std::chrono::seconds(10));
        auto at = echo.out.find("linear:\n  x: ");
        return echo.code == 0 && at != std::string::npos && std::stod(echo.out.substr(at + 13)) > 1.0;
      },
      std::chrono::seconds(30));
  INFO(echo.out << echo.err);
  CHECK(moving);
  drive.signal(SIGINT);
  CHECK(drive.wait(std::chrono::seconds(20)).code == 0);
  recorder.signal(SIGINT);
  Result rr = recorder.wait(std::chrono::seconds(20));
  INFO(rr.err);
  CHECK(rr.code == 0);
  host->signal(SIGINT);
  Result r = host->wait(std::chrono::seconds(20));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(r.err.find("refused") == std::string::npos);
  catsim::bag::Reader bag((d / "forty.bag").string());
  std::set<std::string> got;
  for (auto& c : bag.info().connections)
    if (bag.info().counts.count(c.id) && bag.info().counts.at(c.id) > 0) got.insert(c.topic);
  CHECK(got == std::set<std::string>(topics.begin(), topics.end()));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("scale: 1000 cars on the ring, every topic recorded, a tool on /car999/odom, the same bag without it",
          "[integration][scale]") {
  auto d = tempDir("ring1000");
  auto ring = [&](const std::string& tag, bool with_tool) {
    auto out = d / tag;
    fs::create_directories(out);
    Child host({bin("catsim-host"), "--isolated", config("ring_road.yaml"), "n_vehicles:=1000", "circumference:=11818",
                "duration:=3", "warmup:=1", "out:=" + out.string(), "record_topics:=all", "--quiet"},
               tempDir("ring_host"));
    if (with_tool) {
      // the tool joins while the run goes on (start-up of 1000 cars takes a few seconds)
      Result echo;
      bool ok = eventually(
          [&] {
            echo = run({bin("catsim-topic"), "--host", std::to_string(host.pid()), "echo", "/car999/odom", "-n", "1"},
                       std::chrono::seconds(20));
            return echo.code == 0;
          },
          std::chrono::seconds(60));
      INFO(echo.err);
      CHECK(ok);
      CHECK_THAT(echo.out, Catch::Contains("pose:") && Catch::Contains("twist:"));
    }
    Result r = host.wait(std::chrono::seconds(240));
    INFO(r.err);
    REQUIRE(r.code == 0);
    return out / "ring_road.bag";
  };
  auto with = ring("with", true);
  auto without = ring("without", false);
  CHECK(readFile(with) == readFile(without));
  catsim::bag::Reader bag(with.string());
  std::set<std::string> topics;
  for (auto& c : bag.info().connections)
    if (bag.info().counts.count(c.id) && bag.info().counts.at(c.id) > 0) topics.insert(c.topic);
  for (int i = 0; i < 1000; ++i)
    for (const char* t : {"odom", "vel", "cmd_vel", "steering", "lead_dist", "rel_vel"}) {
      std::string name = "/car" + std::to_string(i) + "/" + t;
      if (!topics.count(name)) FAIL(name << " is not in the bag (" << topics.size() << " topics are)");
    }
  CHECK(topics.count("/world/state") == 1);
  INFO(topics.size() << " topics recorded");
  CHECK(topics.size() > 6000);
}

TEST_CASE("scale: --no-broker runs without a broker (a sweep's runs): tools are told in one line",
          "[integration][scale]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR, 1);
  auto d = tempDir("nobroker");
  writeFile(d / "s.yaml", "plugins:\n  - {plugin: counter, robot: a}\n");
  Child host(
      {bin("catsim-host"), "--isolated", "--no-broker", (d / "s.yaml").string(), "--rtf", "1", "--duration", "3"},
      tempDir("nobroker_host"));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  Result t = run({bin("catsim-topic"), "--host", std::to_string(host.pid()), "list"});
  CHECK(t.code != 0);
  CHECK(t.code < 128);
  CHECK(t.errLines().size() == 1);
  CHECK_THAT(t.err, Catch::Contains("no catsim-host is running"));
  Result r = host.wait(std::chrono::seconds(20));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("scale: a 1000-car host of either vehicle model, every vehicle topic on, answers a tool's echo /clock -n 1",
          "[integration][scale]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  for (std::string model : {"kinematic", "bullet"}) {
    DYNAMIC_SECTION(model) {
      auto host = joinedHost(tempDir("answer_" + model),
                             "step: 0.01\nvehicles:\n  - {repeat: 1000, robot: car$(index), X: $(eval 12 * index)}\n"
                             "plugins:\n  - {plugin: physics_" +
                                 model + ", params: {world: empty}}\n",
                             "120");
      // the host is running at real time with 1000 cars' vel, odom and steering: the newest
      // /clock comes back (the bound only tells an answer from none on a loaded machine)
      auto t0 = std::chrono::steady_clock::now();
      Result echo = run({bin("catsim-topic"), "--host", std::to_string(host->pid()), "echo", "/clock", "-n", "1"},
                        std::chrono::seconds(20));
      double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      INFO(echo.out << echo.err << " in " << took << " s");
      CHECK(echo.code == 0);
      CHECK_THAT(echo.out, Catch::Contains("clock:\n  secs: "));
      CHECK(took < 10);
      host->signal(SIGINT);
      Result r = host->wait(std::chrono::seconds(20));
      INFO(r.err);
      CHECK(r.code == 0);
      CHECK(noSharedMemoryLeft());
    }
  }
}

TEST_CASE("scale: a message made only for a reader (a car's ~/steering) reaches a tool that attaches late",
          "[integration][scale]") {
  // the physics asks every tick whether anyone reads ~/steering; the answer is held until the
  // channels' readers change, and a tool's echo is such a change
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto host = joinedHost(tempDir("late_reader"),
                         "step: 0.1\nvehicles:\n  - {robot: ego, cmd_speed: 3, cmd_steer: 0.2}\n"
                         "plugins:\n  - {plugin: physics_kinematic, params: {world: empty}}\n",
                         "60");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // ticks pass with nobody reading
  Result echo = run({bin("catsim-topic"), "--host", std::to_string(host->pid()), "echo", "/ego/steering", "-n", "1"},
                    std::chrono::seconds(20));
  INFO(echo.out << echo.err);
  CHECK(echo.code == 0);
  CHECK_THAT(echo.out, Catch::Contains("torque:") && Catch::Contains("z: 0.2"));
  host->signal(SIGINT);
  Result r = host->wait(std::chrono::seconds(20));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(noSharedMemoryLeft());
}
