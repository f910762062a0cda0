// The experiments of configs/ as a user runs them: the real host, real Bullet, real lasers,
// real bags, a second process where the experiment involves one. The figures each test
// measures go to its output (ctest -V, or the test binary run by hand).
#include "../support/process.hpp"

#include <catsim/bag/bag.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

void plugins() {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
}
std::string config(const std::string& name) {
  return std::string(CATSIM_SOURCE_DIR) + "/configs/" + name;
}

struct Sample {
  double t, x;  // sim time (s), the message's first double (Twist linear.x, Float64 data)
};

/// every message of a topic: its time and first double (or, with `offset`, the double there)
std::vector<Sample> series(const fs::path& bag, const std::string& topic, size_t offset = 0) {
  std::vector<Sample> out;
  catsim::bag::Reader r(bag.string());
  r.forEach(
      [&](const catsim::bag::Message& m) {
        double x = 0;
        if (m.data.size() >= offset + 8) std::memcpy(&x, m.data.data() + offset, 8);
        out.push_back({static_cast<double>(m.time_ns) * 1e-9, x});
      },
      {topic});
  return out;
}

/// the value of a zero-order-held series at time t
double at(const std::vector<Sample>& s, double t) {
  auto it = std::upper_bound(s.begin(), s.end(), t, [](double v, const Sample& x) { return v < x.t; });
  return it == s.begin() ? 0.0 : std::prev(it)->x;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

/// a number from summary.json (a flat object of numbers)
double summaryValue(const fs::path& file, const std::string& key) {
  std::string text = readFile(file);
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return NAN;
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("paper experiment: the ego follows the leader's profile to its end, without collision, at the law's headway",
          "[integration][experiments]") {
  plugins();
  auto d = tempDir("paper");
  Result r = run({bin("catsim-host"), config("paper_velocity_control.yaml"), "out:=" + (d / "out").string()},
                 std::chrono::seconds(240));
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  fs::path bag = d / "out" / "paper.bag";
  // it says where its results are
  CHECK_THAT(r.err + r.out, Catch::Contains("bag: " + bag.string()) &&
                                Catch::Contains("CSVs: " + (d / "out" / "csv").string()) &&
                                Catch::Contains("figure: " + (d / "out" / "paper.png").string()));
  REQUIRE(fs::exists(bag));
  CHECK(fs::file_size(d / "out" / "paper.png") > 10000);
  CHECK(fs::exists(d / "out" / "csv" / "ego-vel.csv"));
  CHECK(fs::exists(d / "out" / "csv" / "ego-lead_dist.csv"));

  auto leader = series(bag, "/leader/vel"), ego = series(bag, "/ego/vel"), h = series(bag, "/ego/lead_dist");
  auto hits = series(bag, "/ego/collisions");
  REQUIRE(!leader.empty());
  REQUIRE(!h.empty());
  // the run ends when the profile does (data/leader_speed.csv: its last row at 302.8 s)
  double end = leader.back().t;
  CHECK(end == Approx(302.8).margin(0.5));
  // no collision, ever: nothing on the ego's contact topic, and the gap never closes below
  // the obstacle stopper's 5 m (less the laser's resolution)
  CHECK(hits.empty());
  double h_min = 1e9;
  for (auto& s : h) h_min = std::min(h_min, s.x);
  CHECK(h_min > 4.5);
  // plausible for the law: v_cmd = r + 0.5 v_lead above 30 m, r - 0.5 v_lead below, so the
  // headway hovers near 30 m while the leader moves: its median over the moving time within
  // 30 m +- 5 m; the ego's speed follows the leader's (their mean speeds within 10 % when the
  // whole profile is driven) and never exceeds the law's top, r + 0.5 max(v_lead) (+ 0.3 m/s
  // for the drive's overshoot)
  std::vector<double> moving;
  double v_lead_max = 0, v_ego_max = 0, sum_l = 0, sum_e = 0;
  for (auto& s : h)
    if (at(leader, s.t) > 1.0 && s.t > 20) moving.push_back(s.x);
  for (auto& s : leader) v_lead_max = std::max(v_lead_max, s.x), sum_l += s.x;
  for (auto& s : ego) v_ego_max = std::max(v_ego_max, s.x), sum_e += s.x;
  double mean_l = sum_l / static_cast<double>(leader.size()), mean_e = sum_e / static_cast<double>(ego.size());
  double h_med = median(moving);
  std::printf(
      "paper: %.1f s; headway median %.1f m while the leader moves, minimum %.2f m; mean speeds: leader "
      "%.2f, ego %.2f m/s; top speeds %.2f, %.2f m/s\n",
      end, h_med, h_min, mean_l, mean_e, v_lead_max, v_ego_max);
  CHECK(h_med == Approx(30).margin(5));
  CHECK(mean_e == Approx(mean_l).epsilon(0.10));
  CHECK(v_ego_max < 2.5 + 0.5 * v_lead_max + 0.3);

  // Debian's rosbag opens it and reads the same messages
  auto py = d / "read.py";
  writeFile(py,
            "import rosbag, sys\n"
            "b = rosbag.Bag(sys.argv[1])\n"
            "n = sum(1 for _ in b.read_messages(topics=['/ego/vel']))\n"
            "last = [m.linear.x for _, m, _ in b.read_messages(topics=['/leader/cmd_vel'])][-1]\n"
            "print(n, last)\n");
  Result py_r = run({"/usr/bin/python3", py.string(), bag.string()});
  INFO(py_r.err);
  REQUIRE(py_r.code == 0);
  CHECK(py_r.out == std::to_string(ego.size()) + " 0.0\n");  // at_end: stop
}

TEST_CASE("paper experiment: a bad speed profile is one line before the run, and nothing is written",
          "[integration][experiments]") {
  plugins();
  auto d = tempDir("paperbad");
  writeFile(d / "bad.csv", "Time,speed\n0,1\n0.1,2\n0.2,x\n");
  Result r = run({bin("catsim-host"), config("paper_velocity_control.yaml"), "profile:=" + (d / "bad.csv").string(),
                  "out:=" + (d / "out").string()});
  CHECK(r.code != 0);
  REQUIRE(r.errLines().size() == 1);
  CHECK_THAT(r.err, Catch::Contains((d / "bad.csv").string() + ":4:5: speed: 'x' is not a decimal number"));
  CHECK_FALSE(fs::exists(d / "out" / "paper.bag"));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("paper and ring road: out:=DIR is the working directory's, and outputs:= chooses what is written",
          "[integration][experiments]") {
  // their record: and plot: entries are switched by if: (outputs); a relative out:= given on the
  // command line stays relative to where the command runs, as it does without a switch
  plugins();
  auto d = tempDir("outputs");
  auto in = [&](const std::vector<std::string>& argv) {
    Result r = run(argv, std::chrono::seconds(120), d);
    INFO(r.err);
    CHECK(r.code == 0);
    return r;
  };
  in({bin("catsim-host"), config("paper_velocity_control.yaml"), "out:=runs/all", "--duration", "3", "--no-broker"});
  CHECK(fs::exists(d / "runs" / "all" / "paper.bag"));
  CHECK(fs::exists(d / "runs" / "all" / "paper.png"));
  CHECK(fs::exists(d / "runs" / "all" / "csv" / "ego-vel.csv"));
  in({bin("catsim-host"), config("paper_velocity_control.yaml"), "out:=runs/bag", "outputs:=bag", "--duration", "3",
      "--no-broker"});
  CHECK(fs::exists(d / "runs" / "bag" / "paper.bag"));
  CHECK_FALSE(fs::exists(d / "runs" / "bag" / "paper.png"));
  CHECK_FALSE(fs::exists(d / "runs" / "bag" / "csv"));
  in({bin("catsim-host"), config("default.yaml"), "out:=runs/none", "outputs:=none", "--duration", "3", "--no-broker"});
  CHECK_FALSE(fs::exists(d / "runs" / "none"));
  in({bin("catsim-host"), config("ring_road.yaml"), "out:=runs/ring", "warmup:=0", "--duration", "2", "--no-broker"});
  CHECK(fs::exists(d / "runs" / "ring" / "ring_road.bag"));
  CHECK(fs::exists(d / "runs" / "ring" / "summary.json"));
  // nothing went beside the scenario files
  for (auto& e : fs::directory_iterator(std::string(CATSIM_SOURCE_DIR) + "/configs"))
    CHECK(e.path().extension() == ".yaml");
}

TEST_CASE("velinjector: /execute from a second process starts the profile", "[integration][experiments]") {
  plugins();
  auto d = tempDir("execute");
  writeFile(d / "p.csv", "Time,speed\n0,2\n0.5,3\n1.0,4\n");
  writeFile(d / "s.yaml",
            "step: 0.01\nduration: 120\n"
            "vehicles:\n  - {robot: leader}\n"
            "plugins:\n"
            "  - {plugin: physics_bullet, params: {world: empty}}\n"
            "  - plugin: velinjector\n    robot: leader\n"
            "    params: {csvfile: " +
                (d / "p.csv").string() +
                ", wait_for_execute: true, finish_run: true}\n"
                "record: {file: " +
                (d / "run.bag").string() + ", topics: /leader/cmd_vel}\n");
  Child host({bin("catsim-host"), (d / "s.yaml").string(), "--rtf", "1"}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  // the leader waits at 0 m/s: seen from a second process too
  Result waiting = run({bin("catsim-topic"), "echo", "/leader/cmd_vel", "-n", "3"}, std::chrono::seconds(30));
  REQUIRE(waiting.code == 0);
  CHECK_THAT(waiting.out, Catch::Contains("x: 0.0"));
  Result pub = run({bin("catsim-topic"), "pub", "/execute", "std_msgs/Bool", "{data: true}"});
  CHECK(pub.code == 0);
  Result r = host.wait(std::chrono::seconds(30));  // the profile lasts 1 s once it plays
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err + r.out, Catch::Contains("the speed profile ended"));
  auto cmd = series(d / "run.bag", "/leader/cmd_vel");
  // when it started: the first command that is not 0 m/s (the profile's first row is 2 m/s)
  auto first = std::find_if(cmd.begin(), cmd.end(), [](const Sample& s) { return s.x != 0.0; });
  REQUIRE(first != cmd.end());
  double t_go = first->t;
  CHECK(t_go >= 0.1);  // it waited (three commands at 20 Hz at least)
  bool zero_before = true;
  std::vector<double> after;
  for (auto& s : cmd) {
    if (s.t < t_go) zero_before &= s.x == 0.0;
    if (s.t >= t_go) after.push_back(s.x);
  }
  CHECK(zero_before);
  REQUIRE(after.size() >= 3);
  CHECK(after.front() == 2.0);  // the first row when it started
  CHECK(after.back() == 4.0);   // ... and the last
  CHECK(cmd.back().t - t_go == Approx(1.0).margin(0.1));
}

TEST_CASE("obstaclestopper: 10 m/s toward a parked car stops 5 m short, and on a clear road it drives on",
          "[integration][experiments]") {
  plugins();
  auto d = tempDir("stopper");
  // the parked car drives off at 20 s; the ego's source commands 10 m/s throughout
  writeFile(d / "s.yaml",
            "step: 0.01\nduration: 40\n"
            "vehicles:\n"
            "  - {robot: ego, laser_sensor: true, obstaclestopper: true}\n"
            "  - {robot: parked, X: 80}\n"
            "plugins:\n"
            "  - {plugin: physics_bullet, params: {world: empty}}\n"
            "  - {plugin: stepvel, robot: ego, params: {constVel: 10}}\n"
            "  - {plugin: stepvel, robot: parked, params: {constVel: 12, startTime: 20}}\n"
            "record: {file: " +
                (d / "run.bag").string() + ", topics: /ego/vel /ego/odom /parked/odom /ego/collisions}\n");
  Result r = run({bin("catsim-host"), (d / "s.yaml").string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  // nav_msgs/Odometry: header (seq 4, stamp 8, frame id 4 + n), child id (4 + n), then pose.position.x
  auto x = [&](const std::string& topic) {
    std::vector<Sample> out;
    catsim::bag::Reader rd((d / "run.bag").string());
    rd.forEach(
        [&](const catsim::bag::Message& m) {
          uint32_t n1, n2;
          std::memcpy(&n1, m.data.data() + 12, 4);
          std::memcpy(&n2, m.data.data() + 16 + n1, 4);
          double px;
          std::memcpy(&px, m.data.data() + 20 + n1 + n2, 8);
          out.push_back({static_cast<double>(m.time_ns) * 1e-9, px});
        },
        {topic});
    return out;
  };
  auto ego = x("/ego/odom"), parked = x("/parked/odom"), vel = series(d / "run.bag", "/ego/vel");
  CHECK(series(d / "run.bag", "/ego/collisions").empty());
  // stopped before the parked car drives off: bumper to bumper (4.6 m between base_links
  // less the car's length, ~4.6 m) at least 5 m
  const double kCarLength = 4.6;
  double gap = at(parked, 19.5) - at(ego, 19.5) - kCarLength;
  std::printf("obstaclestopper: stopped %.2f m behind the parked car at %.2f m/s; %.2f m/s at the end\n", gap,
              at(vel, 19.5), vel.back().x);
  CHECK(at(vel, 19.5) < 0.05);
  CHECK(gap >= 5.0);
  CHECK(gap < 8.0);
  // then the road clears: it drives forward again, back at its 10 m/s
  CHECK(vel.back().x > 9.0);
  CHECK(ego.back().x > at(ego, 19.5) + 50);
}

TEST_CASE("ring road: 22 IDM cars make a backward-moving wave, and FollowerStopper and PI each damp it",
          "[integration][experiments]") {
  plugins();
  auto d = tempDir("ring");
  struct Run {
    std::string av;
    double sd, mean, jam, min_gap, collisions, hard;
  };
  std::vector<Run> runs;
  for (std::string av : {"none", "follower_stopper", "pi_saturation"}) {
    fs::path out = d / av;
    Result r = run({bin("catsim-host"), config("ring_road.yaml"), "av_controller:=" + av, "out:=" + out.string()},
                   std::chrono::seconds(280));
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("traffic summary (after a 200 s warm-up, 22 cars)"));
    CHECK(fs::file_size(out / "space_time.png") > 10000);
    fs::path s = out / "summary.json";
    runs.push_back({av, summaryValue(s, "speed_std_mps"), summaryValue(s, "speed_mean_mps"),
                    summaryValue(s, "jam_speed_mps"), summaryValue(s, "min_gap_m"), summaryValue(s, "collisions"),
                    summaryValue(s, "hard_braking_events")});
    auto& x = runs.back();
    std::printf(
        "ring road, %s: speed sd %.2f m/s, mean %.2f m/s, jam moving at %.2f m/s, minimum gap %.2f m, "
        "%g hard-braking events, %g collisions\n",
        av.c_str(), x.sd, x.mean, x.jam, x.min_gap, x.hard, x.collisions);
  }
  // humans only: stop-and-go (a spread of speeds beyond 2 m/s around a mean near 3.5 m/s),
  // the jam travelling backwards (Sugiyama et al. measured about -5.5 m/s)
  CHECK(runs[0].sd > 2.0);
  CHECK(runs[0].jam < -2.0);
  CHECK(runs[0].jam > -10.0);
  for (size_t i = 1; i < runs.size(); ++i) {
    INFO(runs[i].av);
    CHECK(runs[i].sd <= runs[0].sd / 2);  // the spread falls by at least half
    CHECK(runs[i].collisions == 0);
    CHECK(runs[i].min_gap > 1.0);
    CHECK(runs[i].hard < runs[0].hard / 2);
  }
}

TEST_CASE(
    "ring road: the kinematic car at 0.1 s makes the Bullet ring's wave (spread and mean within 15 %), no collision",
    "[integration][experiments]") {
  plugins();
  auto d = tempDir("ring_kinematic");
  std::map<std::string, std::map<std::string, double>> by;
  for (std::string model : {"bullet", "kinematic"}) {
    fs::path out = d / model;
    std::vector<std::string> argv{bin("catsim-host"), config("ring_road.yaml"), "vehicle_model:=" + model,
                                  "out:=" + out.string()};
    if (model == "kinematic") argv.push_back("step:=0.1");
    Result r = run(argv, std::chrono::seconds(280));
    INFO(r.err);
    REQUIRE(r.code == 0);
    for (const char* k : {"speed_std_mps", "speed_mean_mps", "jam_speed_mps", "collisions", "wall_time_s"})
      by[model][k] = summaryValue(out / "summary.json", k);
    std::printf("ring road, %s: speed sd %.2f m/s, mean %.2f m/s, jam %.2f m/s, %g collisions, %.2f s of wall time\n",
                model.c_str(), by[model]["speed_std_mps"], by[model]["speed_mean_mps"], by[model]["jam_speed_mps"],
                by[model]["collisions"], by[model]["wall_time_s"]);
  }
  auto& b = by["bullet"];
  auto& k = by["kinematic"];
  CHECK(k["speed_std_mps"] == Approx(b["speed_std_mps"]).epsilon(0.15));
  CHECK(k["speed_mean_mps"] == Approx(b["speed_mean_mps"]).epsilon(0.15));
  CHECK(k["speed_std_mps"] > 2.0);  // a wave forms
  CHECK(k["jam_speed_mps"] < -2.0);
  CHECK(k["collisions"] == 0);
}

TEST_CASE("ring road: the kinematic ring without sensors loads neither Bullet nor a ray caster",
          "[integration][experiments]") {
  // the loader names every library it maps (LD_DEBUG=libs): the kinematic car's plugin and the
  // road's plugins (gap_truth, path_follower, traffic_metrics) need neither
  plugins();
  auto loading = [](const std::vector<std::string>& argv) {
    SetEnv libs("LD_DEBUG", "libs");
    return run(argv);
  };
  Result r = loading({bin("catsim-host"), config("ring_road.yaml"), "vehicle_model:=kinematic", "step:=0.1",
                      "outputs:=false", "duration:=1", "--quiet"});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("libcatsim_physics_kinematic.so") && Catch::Contains("libcatsim_gap_truth.so"));
  CHECK_THAT(r.err, !Catch::Contains("libBullet") && !Catch::Contains("libembree") && !Catch::Contains("libtbb"));
  // the Bullet ring does load Bullet (the check above can see a library)
  Result b = loading({bin("catsim-host"), config("ring_road.yaml"), "vehicle_model:=bullet", "outputs:=false",
                      "duration:=0.1", "--quiet"});
  REQUIRE(b.code == 0);
  CHECK_THAT(b.err, Catch::Contains("libBulletDynamics"));
}

TEST_CASE("paper experiment: with the kinematic car the ego closes to the same headway, without contact",
          "[integration][experiments]") {
  plugins();
  auto d = tempDir("paper_kinematic");
  std::map<std::string, double> med;
  for (std::string model : {"bullet", "kinematic"}) {
    fs::path out = d / model;
    Result r = run(
        {bin("catsim-host"), config("paper_velocity_control.yaml"), "vehicle_model:=" + model, "out:=" + out.string()},
        std::chrono::seconds(240));
    INFO(r.err);
    REQUIRE(r.code == 0);
    fs::path bag = out / "paper.bag";
    auto leader = series(bag, "/leader/vel"), h = series(bag, "/ego/lead_dist");
    CHECK(series(bag, "/ego/collisions").empty());
    std::vector<double> moving;
    double h_min = 1e9;
    for (auto& s : h) {
      h_min = std::min(h_min, s.x);
      if (at(leader, s.t) > 1.0 && s.t > 20) moving.push_back(s.x);
    }
    med[model] = median(moving);
    std::printf("paper, %s: headway median %.2f m while the leader moves, minimum %.2f m\n", model.c_str(), med[model],
                h_min);
    CHECK(h_min > 4.5);
  }
  CHECK(med["kinematic"] == Approx(30).margin(5));
  CHECK(med["kinematic"] == Approx(med["bullet"]).margin(1.5));
}

TEST_CASE("external controller: the tutorial's law in a process of its own, in lock step, gives the plugin's bag",
          "[integration][experiments][external]") {
  plugins();
  auto d = tempDir("external");
  Result plugin =
      run({bin("catsim-host"), config("paper_velocity_control.yaml"), "out:=" + (d / "plugin").string(), "--quiet"},
          std::chrono::seconds(240));
  REQUIRE(plugin.code == 0);
  // the host first, waiting at its first period; the controller some time later
  Child host({bin("catsim-host"), config("paper_velocity_control.yaml"), "out:=" + (d / "external").string(),
              "controller:=external", "--quiet"},
             tempDir("external_host"));
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Child controller({bin("external_velocity"), "ego", "2.5"}, tempDir("external_controller"));
  Result h = host.wait(std::chrono::seconds(240));
  Result c = controller.wait(std::chrono::seconds(30));
  INFO(h.err << c.err);
  REQUIRE(h.code == 0);
  CHECK(c.code == 0);  // it leaves when the host ends
  CHECK(readFile(d / "external" / "paper.bag") == readFile(d / "plugin" / "paper.bag"));
}

TEST_CASE("external controller: one that dies or stops answering is named, and the run stops or goes on as configured",
          "[integration][experiments][external]") {
  plugins();
  auto d = tempDir("external_faults");
  auto scenario = [&](const std::string& on_timeout, const std::string& attach = "5") {
    fs::path f = d / (on_timeout + ".yaml");
    writeFile(f,
              "step: 0.01\nduration: 3\n"
              "vehicles:\n  - {robot: ego, laser_sensor: true}\n  - {robot: lead, X: 30, speed: 3, cmd_speed: 3}\n"
              "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n"
              "  - {plugin: external_sync, robot: ego, params: {timeout: 0.5, attach_timeout: " +
                  attach + ", on_timeout: " + on_timeout + "}}\n" +
                  "record: {file: " + (d / (on_timeout + ".bag")).string() + "}\n");
    return f.string();
  };
  SECTION("killed, on_timeout: stop") {
    Child host({bin("catsim-host"), scenario("stop"), "--rtf", "1"}, tempDir("xh"));
    REQUIRE(eventually([] { return hostStarted(); }));
    Child controller({bin("external_velocity"), "ego"}, tempDir("xc"));
    // time to start and attach (under a loaded suite more than 1 s); the run waits for it, so
    // it stops before its 3 s whatever this takes
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    controller.signal(SIGKILL);
    Result h = host.wait(std::chrono::seconds(30));
    INFO(h.err);
    CHECK(h.code == 1);
    REQUIRE(h.errLines().size() >= 1);
    CHECK_THAT(h.errLines().back(), Catch::Contains("plugin ego.external_sync") &&
                                        Catch::Contains("no controller answered on /ego/external/done within 0.5 s"));
    // the recording up to where it stopped is whole
    std::smatch at_t;
    std::string last = h.errLines().back();
    REQUIRE(std::regex_search(last, at_t, std::regex("at t=([0-9.]+) s")));
    double stopped = std::stod(at_t[1]);
    catsim::bag::Reader r((d / "stop.bag").string());
    CHECK(stopped < 2.9);  // before the run's end
    CHECK(static_cast<double>(r.info().end_ns) * 1e-9 == Approx(stopped).margin(0.02));
    // what SIGKILL left of the controller's runtime, removed by the next catsim process that
    // starts (a tool, here with no host to attach to)
    std::string socket = "/tmp/catsimx_external_velocity_" + std::to_string(controller.pid());
    controller.wait();  // reaped: no longer a process
    CHECK(fs::exists(socket));
    Result tool = run({bin("catsim-topic"), "list"});
    CHECK(tool.code != 0);
    CHECK(!fs::exists(socket));
    CHECK(!fs::exists(socket + ".lock"));
  }
  SECTION("suspended, on_timeout: continue") {
    Child host({bin("catsim-host"), scenario("continue"), "--rtf", "1"}, tempDir("xh"));
    REQUIRE(eventually([] { return hostStarted(); }));
    Child controller({bin("external_velocity"), "ego"}, tempDir("xc"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    controller.signal(SIGSTOP);
    Result h = host.wait(std::chrono::seconds(30));
    controller.signal(SIGCONT);
    INFO(h.err);
    CHECK(h.code == 0);  // the run went on to its 3 s
    CHECK_THAT(h.err, Catch::Contains("no controller answered on /ego/external/done") &&
                          Catch::Contains("going on without it"));
    catsim::bag::Reader r((d / "continue.bag").string());
    CHECK(r.info().end_ns >= 2900000000);
  }
  SECTION("stopped and continued while the host runs on: it leaves with one line, the host goes on") {
    fs::path f = scenario("continue");
    std::string long_run = readFile(f);
    long_run.replace(long_run.find("duration: 3"), 11, "duration: 8");
    writeFile(f, long_run);
    Child host({bin("catsim-host"), f.string(), "--rtf", "1"}, tempDir("xh"));
    REQUIRE(eventually([] { return hostStarted(); }));
    Child controller({bin("external_velocity"), "ego"}, tempDir("xc"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    controller.signal(SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(3000));  // the broker lets it go
    controller.signal(SIGCONT);
    Result c = controller.wait(std::chrono::seconds(10));
    Result h = host.wait(std::chrono::seconds(30));
    INFO(h.err << c.err);
    CHECK(c.code == 1);  // not 70 (a shared-memory error), not a crash
    REQUIRE(c.errLines().size() == 1);
    CHECK_THAT(c.err, Catch::Contains("external_velocity (pid ") && Catch::Contains("was stopped for ") &&
                          Catch::Contains("the broker has let it go"));
    CHECK(h.code == 0);  // the run went on to its end, its shared memory whole
    catsim::bag::Reader r((d / "continue.bag").string());
    CHECK(r.info().end_ns >= 7900000000);
    CHECK(noSharedMemoryLeft());
  }
  SECTION("stopped for a moment: it carries on with the host") {
    Child host({bin("catsim-host"), scenario("stop"), "--rtf", "1"}, tempDir("xh"));
    REQUIRE(eventually([] { return hostStarted(); }));
    Child controller({bin("external_velocity"), "ego"}, tempDir("xc"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    controller.signal(SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    controller.signal(SIGCONT);
    Result h = host.wait(std::chrono::seconds(30));
    Result c = controller.wait(std::chrono::seconds(10));
    INFO(h.err << c.err);
    CHECK(h.code == 0);
    CHECK(c.code == 0);
  }
  SECTION("never started") {
    Result h = run({bin("catsim-host"), scenario("stop", "0.5"), "-q"}, std::chrono::seconds(60));
    CHECK(h.code == 1);
    CHECK(h.errLines().size() == 1);
    CHECK_THAT(h.err, Catch::Contains("within 0.5 s") && Catch::Contains("is it running?"));
    CHECK(noSharedMemoryLeft());
  }
}

TEST_CASE("ring road: 200 kinematic cars give a byte-identical bag on one thread and spread over two",
          "[integration][experiments]") {
  // the physics and gap_truth spread their per-car loops (Context::parallelFor) and the
  // controllers' waves split into per-thread blocks: none of it may change a byte
  plugins();
  auto d = tempDir("ring_threads");
  std::vector<std::string> bags;
  for (std::string threads : {"1", "2"}) {
    fs::path out = d / ("t" + threads);
    // two threads with no probe: spread, however loaded the machine
    Result r =
        run({bin("catsim-host"), config("ring_road.yaml"), "vehicle_model:=kinematic", "step:=0.1", "n_vehicles:=200",
             "circumference:=2363.6", "duration:=20", "warmup:=5", "av_controller:=follower_stopper",
             "out:=" + out.string(), "--threads", threads, "--parallel", threads == "2" ? "always" : "auto", "--quiet"},
            std::chrono::seconds(120));
    INFO(r.err);
    REQUIRE(r.code == 0);
    bags.push_back(readFile(out / "ring_road.bag"));
  }
  REQUIRE(bags[0].size() > 100000);
  CHECK(bags[0] == bags[1]);
}
