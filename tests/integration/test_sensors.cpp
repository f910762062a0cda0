// Sensors as a whole: the same bytes on one thread or two, a sensor in a second
// process, sensors re-run on a recorded bag, every sensor at its declared rate.
#include "../support/process.hpp"

#include <catsim/bag/bag.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <map>
#include <regex>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

void plugins() {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
}

/// every message of a topic in a bag, as ROS 1 bytes in time order
std::vector<std::string> messagesOf(const fs::path& bag, const std::string& topic) {
  std::vector<std::string> out;
  catsim::bag::Reader r(bag.string());
  r.forEach([&](const catsim::bag::Message& m) { out.push_back(m.data); }, {topic});
  return out;
}

/// a LaserScan's ranges (after its fixed part: header seq+stamp+frame, 7 floats, then the array)
std::string rangesOf(const std::string& wire) {
  uint32_t frame_len;
  std::memcpy(&frame_len, wire.data() + 12, 4);
  size_t at = 16 + frame_len + 7 * 4;
  return wire.substr(at);
}

const char* kSensors =
    "step: 0.001\nduration: 2\n"
    "vehicles:\n"
    "  - {robot: ego, laser_sensor: true, velodyne_points: true, cmd_speed: 4}\n"
    "  - {robot: lead, X: 25, laser_sensor: true, speed: 3, cmd_speed: 3}\n"
    "  - {robot: side, X: 10, Y: -3.5, laser_sensor: true, cmd_speed: 2}\n"
    "plugins:\n"
    "  - {plugin: physics_bullet, params: {world: neighborhood}}\n"
    "  - {plugin: laser, params: {noise_stddev: 0.02}}\n";

}  // namespace

TEST_CASE("sensors: --threads 1 and --threads 2 give byte-identical bags", "[integration][sensors]") {
  plugins();
  auto d = tempDir("threads");
  writeFile(d / "s.yaml", std::string(kSensors) + "record: {file: $(optenv BAG run.bag)}\n");
  std::string stats;
  for (const char* t : {"1", "2"}) {
    ::setenv("BAG", (d / (std::string("t") + t + ".bag")).string().c_str(), 1);
    // spread with no probe: a loaded machine may find one thread faster, and this compares
    // a run on one thread with a run spread over two
    std::vector<std::string> argv{
        bin("catsim-host"), (d / "s.yaml").string(), "--threads", t, "--stats", "--seed", "7"};
    if (std::string(t) == "2") argv.insert(argv.end(), {"--parallel", "always"});
    Result r = run(argv);
    INFO(r.err);
    REQUIRE(r.code == 0);
    if (std::string(t) == "2") stats = r.out;
  }
  ::unsetenv("BAG");
  std::string a = readFile(d / "t1.bag"), b = readFile(d / "t2.bag");
  CHECK(a.size() > 1000000);  // lasers of three cars, a VLP-16
  CHECK(a == b);
  // two threads really ran waves at once
  std::smatch m;
  REQUIRE(std::regex_search(
      stats, m,
      std::regex(
          R"(threads: 2; [0-9]+ parallel waves in [0-9.]+ s of wall time, busy: 0: ([0-9.]+) s 1: ([0-9.]+) s)")));
  CHECK(std::stod(m[2]) > 0);
}

TEST_CASE("sensors: a laser in a second process publishes the ranges of the one in the host",
          "[integration][sensors]") {
  REQUIRE(fs::exists("/usr/bin/iox-roudi"));
  plugins();
  auto d = tempDir("sensor_process");
  Child roudi({"/usr/bin/iox-roudi"}, d);
  REQUIRE(eventually([] { return hostStarted(); }, std::chrono::seconds(20)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // the world (parked cars) and ego's laser in one host; the same laser in another
  writeFile(d / "world.yaml",
            "step: 0.001\nvehicles:\n  - {robot: ego, laser_sensor: true}\n  - {robot: lead, X: 20}\n"
            "  - {robot: side, X: 12, Y: 4, yaw: 0.5}\nplugins:\n  - {plugin: physics_bullet, params: {world: "
            "neighborhood}}\n");
  writeFile(d / "sensor.yaml",
            "step: 0.001\nvehicles:\n  - {robot: ego, laser_sensor: true}\nplugins:\n"
            "  - {plugin: laser, remap: {~/front_laser_points: /ego/laser_b}}\n"
            "  - {plugin: distance_estimator, remap: {~/front_laser_points: /ego/laser_b, ~/lead_dist: /ego/lead_b, "
            "~/lead_angle: /ego/angle_b, ~/rel_vel: /ego/rel_b}}\n");
  Child world({bin("catsim-host"), (d / "world.yaml").string(), "--roudi", "external", "--rtf", "1", "--quiet"},
              tempDir("sensor_world"));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  Child sensor({bin("catsim-host"), (d / "sensor.yaml").string(), "--roudi", "external", "--rtf", "1", "--quiet"},
               tempDir("sensor_other"));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  // a third process records both lasers
  Child rec({bin("catsim-bag"), "record", "/ego/front_laser_points", "/ego/laser_b", "-O", (d / "both.bag").string()},
            tempDir("sensor_rec"));
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  rec.signal(SIGINT);
  CHECK(rec.wait(std::chrono::seconds(20)).code == 0);
  sensor.signal(SIGINT);
  Result rs = sensor.wait(std::chrono::seconds(20));
  world.signal(SIGINT);
  Result rw = world.wait(std::chrono::seconds(20));
  INFO(rs.err << rw.err);
  CHECK(rs.code == 0);
  CHECK(rw.code == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  roudi.signal(SIGINT);
  roudi.wait(std::chrono::seconds(20));
  REQUIRE(fs::exists(d / "both.bag"));
  auto here = messagesOf(d / "both.bag", "/ego/front_laser_points");
  auto there = messagesOf(d / "both.bag", "/ego/laser_b");
  REQUIRE(here.size() > 30);
  REQUIRE(there.size() > 10);
  // a parked world: every scan of either laser has the same ranges
  for (auto& m : there) CHECK(rangesOf(m) == rangesOf(here.back()));
}

TEST_CASE("sensors: re-run on a recorded bag, they give the live run's messages", "[integration][sensors]") {
  plugins();
  auto d = tempDir("rerun");
  writeFile(d / "live.yaml",
            "step: 0.001\nduration: 2\nvehicles:\n  - {robot: ego, laser_sensor: true, cmd_speed: 5}\n"
            "  - {robot: lead, X: 30, speed: 3, cmd_speed: 3}\nplugins:\n"
            "  - {plugin: physics_bullet, params: {world: neighborhood}}\n"
            "record: {file: live.bag}\n");
  // no physics: the world comes from the bag, the sensors are new
  writeFile(d / "replay.yaml",
            "step: 0.001\nduration: 2\nvehicles:\n  - {robot: ego, laser_sensor: true}\n"
            "play: {file: live.bag, topics: \"/world/description /world/state\"}\n"
            "record: {file: replay.bag, topics: \"/ego/front_laser_points /ego/lead_dist /ego/rel_vel\"}\n");
  Result live = run({bin("catsim-host"), (d / "live.yaml").string()});
  INFO(live.err);
  REQUIRE(live.code == 0);
  Result replay = run({bin("catsim-host"), (d / "replay.yaml").string()});
  INFO(replay.err);
  REQUIRE(replay.code == 0);
  for (const char* topic : {"/ego/front_laser_points", "/ego/lead_dist", "/ego/rel_vel"}) {
    auto a = messagesOf(d / "live.bag", topic), b = messagesOf(d / "replay.bag", topic);
    INFO(topic);
    CHECK(a.size() == 61);
    CHECK(a == b);
  }
  // the whole bag played and recorded: the sensors' topics are made anew, every other topic
  // of the input is kept, message for message (the world and /world/state at every tick too)
  writeFile(d / "all.yaml",
            "step: 0.001\nduration: 2\nvehicles:\n  - {robot: ego, laser_sensor: true}\n"
            "play: {file: live.bag}\nrecord: {file: all.bag}\n");
  Result all = run({bin("catsim-host"), (d / "all.yaml").string()});
  INFO(all.err);
  REQUIRE(all.code == 0);
  CHECK_THAT(all.err, Catch::Contains("not replayed (this run publishes them): /ego/front_laser_points"));
  catsim::bag::Reader in((d / "live.bag").string()), out((d / "all.bag").string());
  std::map<std::string, size_t> in_counts, out_counts;
  for (auto& c : in.info().connections)
    in_counts[c.topic] += in.info().counts.count(c.id) ? in.info().counts.at(c.id) : 0;
  for (auto& c : out.info().connections)
    out_counts[c.topic] += out.info().counts.count(c.id) ? out.info().counts.at(c.id) : 0;
  CHECK(in_counts == out_counts);
  for (const char* topic :
       {"/world/description", "/world/state", "/ego/odom", "/lead/vel", "/ego/front_laser_points"}) {
    INFO(topic);
    CHECK(messagesOf(d / "live.bag", topic) == messagesOf(d / "all.bag", topic));
  }
  // and other settings on the old run: a wider, finer laser
  writeFile(d / "other.yaml",
            "step: 0.001\nduration: 2\nvehicles:\n  - {robot: ego, laser_sensor: true}\n"
            "play: {file: live.bag, topics: \"/world/description /world/state\"}\n"
            "plugins:\n  - {plugin: laser, params: {samples: 720, updateRate: 10}}\n"
            "record: {file: other.bag, topics: /ego/front_laser_points}\n");
  Result other = run({bin("catsim-host"), (d / "other.yaml").string()});
  REQUIRE(other.code == 0);
  auto c = messagesOf(d / "other.bag", "/ego/front_laser_points");
  CHECK(c.size() == 21);
}

TEST_CASE("sensors: an old bag (its world as YAML text) re-runs them as its own run did", "[integration][sensors]") {
  // tests/data/legacy_text_world.bag: recorded before catsim_msgs/WorldDescription (the
  // neighbourhood, ego's laser 30 m behind a car): /world/description is a std_msgs/String
  plugins();
  auto d = tempDir("legacy");
  const fs::path old = fs::path(CATSIM_SOURCE_DIR) / "tests/data/legacy_text_world.bag";
  {
    catsim::bag::Reader r(old.string());
    bool text = false;
    r.forEach([&](const catsim::bag::Message& m) { text = m.conn->type == "std_msgs/String"; }, {"/world/description"});
    REQUIRE(text);
  }
  writeFile(d / "replay.yaml",
            "step: 0.01\nduration: 1\nvehicles:\n  - {robot: ego, laser_sensor: true}\n"
            "play: {file: \"" +
                old.string() +
                "\", topics: \"/world/description /world/state\"}\n"
                "record: {file: replay.bag, topics: /ego/front_laser_points}\n");
  Result replay = run({bin("catsim-host"), (d / "replay.yaml").string()});
  INFO(replay.err);
  REQUIRE(replay.code == 0);
  auto a = messagesOf(old, "/ego/front_laser_points"), b = messagesOf(d / "replay.bag", "/ego/front_laser_points");
  CHECK(a.size() == 31);
  CHECK(a == b);
  // the lead car is seen (a return of the car 30 m ahead, not only walls)
  bool car = false;
  for (auto& m : b) car = car || rangesOf(m) != rangesOf(b.front());
  CHECK(car);
}

TEST_CASE("sensors: the neighbourhood with every sensor, each at its declared rate", "[integration][sensors]") {
  plugins();
  auto d = tempDir("all_sensors");
  Child host({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "laser_sensor:=true",
              "camera_left:=true", "velodyne_points:=true", "--duration", "10", "--rtf", "1", "--quiet"},
             d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  struct Want {
    const char* topic;
    double hz;
  };
  for (Want w : {Want{"/catvehicle/front_laser_points", 30}, Want{"/catvehicle/velodyne_points", 10},
                 Want{"/catvehicle/camera_left/image_raw_left", 30}, Want{"/catvehicle/lead_dist", 30}}) {
    Result hz = run({bin("catsim-topic"), "hz", w.topic, "-n", "2", "-w", "20"}, std::chrono::seconds(20));
    INFO(w.topic << ": " << hz.out << hz.err);
    std::smatch m;
    std::string out = hz.out;
    REQUIRE(std::regex_search(out, m, std::regex(R"(average rate: ([0-9.]+) Hz sim time)")));
    CHECK(std::stod(m[1]) == Approx(w.hz).epsilon(0.05));
  }
  Result r = host.wait(std::chrono::seconds(30));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("sensors: the CAT Vehicle's spawn args on every one-car scenario, for either vehicle model",
          "[integration][sensors]") {
  plugins();
  for (std::string scenario : {"empty.yaml", "neighborhood.yaml"})
    for (std::string model : {"bullet", "kinematic"}) {
      if (scenario == "neighborhood.yaml" && model == "kinematic") continue;  // the neighbourhood's world is Bullet's
      auto d = tempDir("spawn_args");
      std::vector<std::string> argv = {bin("catsim-host"),
                                       std::string(CATSIM_SOURCE_DIR) + "/configs/" + scenario,
                                       "robot:=r2",
                                       "X:=3.0",
                                       "Y:=-1.5",
                                       "Z:=0.0",
                                       "roll:=0.0",
                                       "pitch:=0.0",
                                       "yaw:=0.5",
                                       "updateRate:=50",
                                       "laser_sensor:=true",
                                       "velodyne_points:=true",
                                       "obstaclestopper:=true",
                                       "--duration",
                                       "1",
                                       "--stats",
                                       "--quiet",
                                       "--no-broker"};
      if (scenario == "empty.yaml") argv.push_back("vehicle_model:=" + model);
      Result r = run(argv);
      INFO(scenario << " " << model << ": " << r.err);
      REQUIRE(r.code == 0);
      auto count = [&](const std::string& topic) {
        std::smatch m;
        std::string out = r.out;
        REQUIRE(std::regex_search(out, m, std::regex("\n" + topic + " +([0-9]+)\n")));
        return std::stoi(m[1]);
      };
      // 1 s at updateRate 50 and the laser's 30 Hz, both ends of the second counted
      CHECK(count("/r2/vel") == 51);
      CHECK(count("/r2/front_laser_points") == 31);
      CHECK(count("/r2/velodyne_points") > 0);
      CHECK(count("/r2/cmd_vel_safe") > 0);  // obstaclestopper between stepvel and the car
    }
}

TEST_CASE(
    "sensors: /tf and /tf_static make one tree under world that every frame of the run resolves in, and "
    "/world/markers draws the static world",
    "[integration][sensors]") {
  plugins();
  struct Run {
    std::string scenario;
    std::vector<std::string> args;
  };
  for (const Run& c : {Run{"neighborhood.yaml",
                           {"laser_sensor:=true", "velodyne_points:=true", "camera_left:=true", "camera_right:=true",
                            "triclops:=true"}},
                       Run{"empty.yaml", {"vehicle_model:=kinematic", "laser_sensor:=true"}},
                       Run{"ring_road.yaml", {"vehicle_model:=kinematic", "step:=0.1", "warmup:=0.5"}}}) {
    auto d = tempDir("tf");
    std::vector<std::string> argv = {bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/" + c.scenario,
                                     "--duration",       "1",
                                     "--quiet",          "--no-broker",
                                     "--record",         (d / "all.bag").string()};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    if (c.scenario == "ring_road.yaml") argv.push_back("out:=" + (d / "out").string());
    Result r = run(argv, std::chrono::seconds(120), d);
    INFO(c.scenario << ": " << r.err);
    REQUIRE(r.code == 0);
    Result check = run(
        {"/usr/bin/python3", std::string(CATSIM_SOURCE_DIR) + "/tests/tools/check_tf.py", (d / "all.bag").string()});
    INFO(check.out << check.err);
    CHECK(check.code == 0);
    CHECK_THAT(check.out, Catch::Contains("under world"));
    // the static world for RViz and Foxglove: the ground, then the ring or the objects
    CHECK_THAT(check.out, Catch::Contains("markers: ground:1:0"));
    if (c.scenario == "neighborhood.yaml")
      CHECK_THAT(check.out, Catch::Contains("house_1:1:0") && Catch::Contains("cistern:3:0"));
    if (c.scenario == "ring_road.yaml") CHECK_THAT(check.out, Catch::Contains("ring:11:768"));
  }
}
