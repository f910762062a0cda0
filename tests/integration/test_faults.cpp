// Faults from other processes, signals at any moment, a killed recording and a
// full disk: real processes, real iceoryx, real files.
#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <sys/mount.h>
#include <sys/stat.h>

#include <cstdlib>
#include <regex>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

std::string neighborhood() {
  return std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml";
}

void plugins() {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
}

/// every line is one of `prog`'s own (no iceoryx line, no assertion)
void onlyOurLines(const Result& r, const std::string& prog) {
  INFO(prog << " stderr: " << r.err);
  for (auto& line : r.errLines()) CHECK_THAT(line, Catch::StartsWith(prog + ": "));
}

/// how many /clock messages a bag holds, by catsim-bag info
long clockMessages(const fs::path& bag) {
  Result info = run({bin("catsim-bag"), "info", bag.string()});
  std::smatch m;
  std::regex re(R"(/clock\s+(\d+) msgs)");
  if (!std::regex_search(info.out, m, re)) return -1;
  return std::stol(m[1]);
}

}  // namespace

TEST_CASE("faults: killed, suspended and slow subscribers never stop the host, which names them",
          "[integration][faults]") {
  plugins();
  auto d = tempDir("faults_subs");
  Child host({bin("catsim-host"), neighborhood(), "--rtf", "1", "--duration", "7", "--quiet"}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  // more stuck subscribers of one channel than the pools keep room for, one killed, one slow
  std::vector<std::unique_ptr<Child>> tools;
  for (int i = 0; i < 7; ++i) {
    auto td = tempDir("faults_tool");
    tools.push_back(std::make_unique<Child>(std::vector<std::string>{bin("catsim-topic"), "echo", "/world/state"}, td));
  }
  auto kd = tempDir("faults_kill");
  Child killed({bin("catsim-topic"), "echo", "/clock"}, kd);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  for (auto& t : tools) t->signal(SIGSTOP);
  killed.signal(SIGKILL);
  Result h = host.wait(std::chrono::seconds(40));
  for (auto& t : tools) t->signal(SIGCONT);
  INFO("host stderr: " << h.err);
  CHECK(h.code == 0);  // the run went on to its end
  onlyOurLines(h, "catsim-host");
  CHECK_THAT(h.err, Catch::Contains("catsim-topic (pid ") && Catch::Contains("(the run goes on)"));
  CHECK_THAT(h.err, !Catch::Contains("Mempool") && !Catch::Contains("[ Error ]") && !Catch::Contains("no free chunk"));
  for (auto& t : tools) CHECK(t->wait(std::chrono::seconds(20)).code < 128);
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("faults: every tool leaves with one line of its own when the host ends", "[integration][faults]") {
  plugins();
  for (int round = 0; round < 2; ++round) {
    auto d = tempDir("faults_tools");
    Child host({bin("catsim-host"), neighborhood(), "--rtf", "1", "--quiet"}, d);
    REQUIRE(eventually([] { return hostStarted(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    struct Tool {
      std::string prog;
      std::vector<std::string> argv;
    };
    std::vector<Tool> spec{
        {"catsim-topic",
         {bin("catsim-topic"), "pub", "/catvehicle/cmd_vel", "geometry_msgs/Twist", "{linear: {x: 1}}", "-r", "10"}},
        {"catsim-topic", {bin("catsim-topic"), "echo", "/nobody/publishes"}},
        {"catsim-topic", {bin("catsim-topic"), "hz", "/catvehicle/odom"}},
        {"catsim-bag", {bin("catsim-bag"), "record", "-a", "-O", (d / "live.bag").string()}},
        {"catsim-plot", {bin("catsim-plot"), "--live", "30", "/catvehicle/vel:linear.x", "-o", (d / "v.png").string()}},
    };
    std::vector<std::unique_ptr<Child>> tools;
    for (auto& t : spec) tools.push_back(std::make_unique<Child>(t.argv, tempDir("faults_tool")));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    host.signal(SIGTERM);
    REQUIRE(host.wait(std::chrono::seconds(20)).code == 0);
    for (size_t i = 0; i < tools.size(); ++i) {
      Result r = tools[i]->wait(std::chrono::seconds(20));
      INFO("round " << round << ": " << spec[i].argv[1] << " exit " << r.code);
      CHECK(r.code < 128);
      onlyOurLines(r, spec[i].prog);
    }
    CHECK(noSharedMemoryLeft());
  }
}

TEST_CASE("faults: a signal while plugins configure stops the host cleanly, and a second leaves nothing behind",
          "[integration][faults]") {
  plugins();
  auto d = tempDir("faults_start");
  fs::path mark = d / "mark.txt";
  writeFile(d / "s.yaml", "plugins:\n  - {plugin: slow, name: quick, params: {mark: \"" + mark.string() +
                              "\"}}\n  - {plugin: slow, name: sleepy, params: {configure_s: 1.5, mark: \"" +
                              mark.string() + "\"}}\n  - {plugin: slow, name: never, params: {mark: \"" +
                              mark.string() + "\"}}\n");
  {
    Child host({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "30"}, d);
    REQUIRE(eventually([&] { return readFile(mark).find("sleepy configuring") != std::string::npos; }));
    host.signal(SIGTERM);
    auto t0 = std::chrono::steady_clock::now();
    Result r = host.wait(std::chrono::seconds(20));
    INFO(r.err);
    CHECK(r.code == 0);
    // not the 30 s run (the bound leaves room for a loaded machine: the 1.5 s configure
    // ends, then the shutdown)
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
    // what configured was shut down; what never configured was not
    std::string marks = readFile(mark);
    CHECK_THAT(marks, Catch::Contains("quick shut down") && Catch::Contains("sleepy shut down"));
    CHECK_THAT(marks, !Catch::Contains("never"));
    CHECK(noSharedMemoryLeft());
  }
  {
    fs::path hung = d / "hung.txt";
    writeFile(d / "hang.yaml",
              "plugins:\n  - {plugin: slow, params: {configure_s: 60, mark: \"" + hung.string() + "\"}}\n");
    Child host({bin("catsim-host"), (d / "hang.yaml").string()}, d);
    REQUIRE(eventually([&] { return readFile(hung).find("configuring") != std::string::npos; }));
    host.signal(SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    host.signal(SIGTERM);  // the user insists: the plugin hangs in configure
    Result r = host.wait(std::chrono::seconds(10));
    CHECK(r.code == 128 + SIGTERM);
    CHECK(noSharedMemoryLeft());
    CHECK(!fs::exists("/dev/shm/root"));
  }
}

TEST_CASE("faults: a plugin's long configure that watches for a stop ends at once, and the host shuts it down",
          "[integration][faults]") {
  plugins();
  for (int check : {1, 2}) {  // it returns early, or throws
    auto d = tempDir("faults_giveup");
    fs::path mark = d / "mark.txt";
    writeFile(d / "s.yaml", "plugins:\n  - {plugin: slow, name: big_map, params: {configure_s: 60, stop_check: " +
                                std::to_string(check) + ", mark: \"" + mark.string() + "\"}}\n");
    Child host({bin("catsim-host"), (d / "s.yaml").string()}, d);
    REQUIRE(eventually([&] { return readFile(mark).find("configuring") != std::string::npos; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    host.signal(SIGTERM);
    auto t0 = std::chrono::steady_clock::now();
    Result r = host.wait(std::chrono::seconds(20));
    INFO(r.err);
    CHECK(r.code == 0);  // a stop, not a plugin that failed
    CHECK(r.err.find("failed to configure") == std::string::npos);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
    CHECK_THAT(readFile(mark), Catch::Contains("big_map gave up\nbig_map shut down"));
    CHECK(noSharedMemoryLeft());
  }
}

TEST_CASE("faults: a SIGKILLed recording keeps all but its last second", "[integration][faults]") {
  plugins();
  auto d = tempDir("faults_reckill");
  fs::path bag = d / "run.bag";
  Child host({bin("catsim-host"), neighborhood(), "--rtf", "1", "--quiet", "--record", bag.string()}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  auto started = std::chrono::steady_clock::now();
  // 768 KiB chunks held about 3 s of this run: killed at 2.5 s of sim time, nothing was left
  std::this_thread::sleep_for(std::chrono::milliseconds(2900));
  host.signal(SIGKILL);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  host.wait();
  REQUIRE(fs::exists(fs::path(bag.string() + ".active")));
  Result r = run({bin("catsim-bag"), "reindex", bag.string() + ".active"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  long clocks = clockMessages(bag);
  // at real time the run reached `wall` s of sim time less its start-up (< 0.5 s): every
  // finished one-second chunk is back, so at most the last second (and a tick) is lost
  INFO("recovered " << clocks << " ticks of a run killed after " << wall << " s");
  CHECK(clocks >= static_cast<long>((wall - 0.7 - 1.1) * 1000));
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the killed broker's files are purged by the next one
}

TEST_CASE("faults: a full disk stops the recording with one line, and reindex recovers what is whole or says so",
          "[integration][faults]") {
  plugins();
  REQUIRE(::geteuid() == 0);  // the test mounts a small tmpfs
  auto d = tempDir("faults_full");
  fs::path full = d / "full";
  fs::create_directories(full);
  REQUIRE(::mount("tmpfs", full.c_str(), "tmpfs", 0, "size=3m") == 0);
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{full};
  Result rec =
      run({bin("catsim-host"), neighborhood(), "--duration", "30", "--quiet", "--record", (full / "run.bag").string()});
  INFO(rec.err);
  CHECK(rec.code == 1);
  CHECK_THAT(rec.err, Catch::Contains("run.bag.active") && Catch::Contains("No space left on device"));
  CHECK(noSharedMemoryLeft());
  // into the full disk: refused, nothing half-written
  Result into =
      run({bin("catsim-bag"), "reindex", (full / "run.bag.active").string(), "-O", (full / "again.bag").string()});
  CHECK(into.code == 1);
  REQUIRE(into.errLines().size() == 1);
  CHECK(!fs::exists(full / "again.bag"));
  CHECK(!fs::exists(full / "again.bag.active"));
  // elsewhere: every complete chunk, in a bag rosbag reads
  fs::path out = d / "recovered.bag";
  Result ok = run({bin("catsim-bag"), "reindex", (full / "run.bag.active").string(), "-O", out.string()});
  INFO(ok.out << ok.err);
  CHECK(ok.code == 0);
  CHECK(clockMessages(out) > 0);
  Result ros = run({"/usr/bin/rosbag", "info", out.string()});
  CHECK(ros.code == 0);
  // a file with no complete chunk: it says it recovered nothing, and writes nothing
  std::string head = readFile(full / "run.bag.active").substr(0, 5000);
  writeFile(d / "stub.bag.active", head);
  Result none = run({bin("catsim-bag"), "reindex", (d / "stub.bag.active").string()});
  CHECK(none.code == 1);
  CHECK_THAT(none.err, Catch::Contains("recovered nothing"));
  CHECK(!fs::exists(d / "stub.bag"));
}

TEST_CASE("faults: runtime files a killed tool leaves are removed by the next tool", "[integration][faults]") {
  plugins();
  auto d = tempDir("faults_stale");
  Child host({bin("catsim-host"), neighborhood(), "--rtf", "1", "--quiet"}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  Child victim({bin("catsim-topic"), "echo", "/clock"}, tempDir("faults_victim"));
  std::string socket = "/tmp/catsim_topic_" + std::to_string(victim.pid());
  REQUIRE(eventually([&] { return fs::exists(socket); }));
  victim.signal(SIGKILL);
  victim.wait();
  REQUIRE(fs::exists(socket));  // what SIGKILL leaves
  Result list = run({bin("catsim-topic"), "list"});
  CHECK(list.code == 0);
  CHECK(!fs::exists(socket));
  CHECK(!fs::exists(socket + ".lock"));
  host.signal(SIGINT);
  CHECK(host.wait(std::chrono::seconds(20)).code == 0);
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("faults: a signal is honoured within 1 s whatever the host is doing as a big scenario loads and starts",
          "[integration][faults]") {
  plugins();
  std::string ring = std::string(CATSIM_SOURCE_DIR) + "/configs/ring_road.yaml";
  // 2000 cars: some seconds of loading, checking, creating and configuring before the first
  // tick, then the run (what is measured is how soon it stops: its outputs are few and small),
  // its broker starting beside (eager: as though a tool had attached at once)
  for (int ms : {300, 1000, 2500, 4000}) {
    auto d = tempDir("faults_big");
    writeFile(d / "big.yaml", "include: [{file: " + ring +
                                  ", args: {n_vehicles: 2000, circumference: 24000, warmup: 10, record_topics: /clock, "
                                  "out: " +
                                  (d / "out").string() + "}}]\nmetrics: {figure: \"\"}\n");
    Child host({bin("catsim-host"), (d / "big.yaml").string(), "--quiet", "--roudi", "eager"}, d);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    auto t0 = std::chrono::steady_clock::now();
    host.signal(SIGTERM);
    Result r = host.wait(std::chrono::seconds(20));
    double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO("signal after " << ms << " ms: exit " << r.code << " in " << took << " s: " << r.err);
    CHECK(r.code == 0);
    CHECK(took < 1.0);
    CHECK(noSharedMemoryLeft());
  }
}

TEST_CASE("faults: what would load without end is bounded, and says which bound it hit", "[integration][faults]") {
  plugins();
  auto d = tempDir("faults_bounds");
  auto quick = [&](const fs::path& scenario) {
    auto t0 = std::chrono::steady_clock::now();
    Result r = run({bin("catsim-host"), scenario.string(), "--duration", "1"}, std::chrono::seconds(20));
    INFO(r.err);
    CHECK(r.code == 1);
    CHECK(r.errLines().size() == 1);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    CHECK(noSharedMemoryLeft());
    return r.err;
  };
  // an include fan-out of a million: each level includes the next ten times
  for (int level = 0; level < 6; ++level) {
    std::string text = "include:\n";
    for (int k = 0; k < 10; ++k) text += "  - {file: l" + std::to_string(level + 1) + ".yaml}\n";
    writeFile(d / ("l" + std::to_string(level) + ".yaml"), text);
  }
  writeFile(d / "l6.yaml", "step: 0.01\n");
  CHECK_THAT(quick(d / "l0.yaml"), Catch::Contains("the scenario reads more than 1000 scenario files"));
  // 50 000 vehicles by repeat, and a file of 10 000
  writeFile(d / "rep.yaml", "vehicles:\n  - {repeat: 50000, robot: c$(index)}\nplugins:\n  - plugin: physics_bullet\n");
  CHECK_THAT(quick(d / "rep.yaml"), Catch::Contains("repeat: expected a count from 0 to 2048"));
  std::string many = "vehicles:\n";
  for (int i = 0; i < 10000; ++i)
    many += "  - {robot: c" + std::to_string(i) + ", X: " + std::to_string(10 * i) + "}\n";
  writeFile(d / "many.yaml", many + "plugins:\n  - plugin: physics_bullet\n");
  CHECK_THAT(quick(d / "many.yaml"), Catch::Contains("more than 2048 vehicles; a scenario may have at most 2048"));
  // a plugin whose library is a FIFO (dlopen would wait for a writer for ever)
  fs::create_directories(d / "fifo_plugin");
  writeFile(d / "fifo_plugin" / "manifest.yaml",
            "name: fifo_plugin\nkind: controller\nlibrary: catsim_fifo_plugin\n"
            "phase: pre_step\n");
  ::mkfifo((d / "fifo_plugin" / "libcatsim_fifo_plugin.so").c_str(), 0644);
  writeFile(d / "fifo.yaml", "plugins:\n  - plugin: " + (d / "fifo_plugin").string() + "\n");
  CHECK_THAT(quick(d / "fifo.yaml"),
             Catch::Contains("is not a regular file (a device, pipe or socket), not a shared library"));
}

TEST_CASE("faults: a killed tool is named by a paused host, and so is one that only publishes",
          "[integration][faults]") {
  plugins();
  auto d = tempDir("faults_named");
  writeFile(d / "s.yaml", "step: 0.01\nplugins:\n  - {plugin: counter, robot: a}\n");
  Child host({bin("catsim-host"), "--isolated", (d / "s.yaml").string(), "--rtf", "1", "--duration", "120"}, d);
  std::string pid = std::to_string(host.pid());
  REQUIRE(eventually(
      [&] {
        return run({bin("catsim-topic"), "--host", pid, "echo", "/clock", "-n", "1"}).code == 0;
      },
      std::chrono::seconds(20)));
  REQUIRE(
      run({bin("catsim-topic"), "--host", pid, "pub", "/catsim/control", "catsim_msgs/Control", "{command: 1}"}).code ==
      0);
  auto de = tempDir("faults_named_echo"), dp = tempDir("faults_named_pub");
  Child echo({bin("catsim-topic"), "--host", pid, "echo", "/a/count"}, de);
  Child pub(
      {bin("catsim-topic"), "--host", pid, "pub", "/catsim/control", "catsim_msgs/Control", "{command: 1}", "-r", "5"},
      dp);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  std::string echo_pid = std::to_string(echo.pid()), pub_pid = std::to_string(pub.pid());
  echo.signal(SIGKILL);
  pub.signal(SIGKILL);
  echo.wait();
  pub.wait();
  // within a few seconds (the broker takes ~1.5 s to let a dead process go), while paused
  CHECK(eventually(
      [&] {
        std::string err = readFile(d / "stderr");
        return err.find("catsim-topic (pid " + echo_pid + ") died without detaching") != std::string::npos &&
               err.find("catsim-topic (pid " + pub_pid + ") died without detaching") != std::string::npos;
      },
      std::chrono::seconds(8)));
  host.signal(SIGTERM);
  Result r = host.wait(std::chrono::seconds(20));
  INFO(r.err);
  CHECK(r.code == 0);
}
