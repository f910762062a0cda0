// catsim-host as a user runs it: real process, real broker, real plugins.
#include "../support/process.hpp"

#include <catsim/abi.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

struct Env {
  Env() { ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR, 1); }
};

// counter (pre_step) -> probe (post_step): the probe logs what it sees, and when
std::string chain(const fs::path& log, const std::string& extra = "", double rate = 30) {
  return "step: 0.001\n"
         "plugins:\n"
         "  - {plugin: counter, robot: a, params: {rate: " +
         std::to_string(rate) +
         "}}\n"
         "  - {plugin: probe, robot: p, remap: {~/in: /a/count}, params: {file: \"" +
         log.string() + "\"}}\n" + extra;
}

Result host(const fs::path& scenario, std::vector<std::string> extra = {}) {
  Env e;
  std::vector<std::string> argv{bin("catsim-host"), scenario.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv);
}

std::vector<std::string> lines(const std::string& s, const std::string& filter = "") {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string l;
  while (std::getline(ss, l))
    if (filter.empty() || l.find(filter) != std::string::npos) v.push_back(l);
  return v;
}

}  // namespace

TEST_CASE("catsim-host runs a scenario to its duration and releases shared memory", "[integration][host]") {
  auto d = tempDir("run");
  writeFile(d / "s.yaml", chain(d / "log.txt"));
  Result r = host(d / "s.yaml", {"--duration", "2", "--stats"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("real-time factor") && Catch::Contains("a.counter") &&
                        Catch::Contains("/a/count") && Catch::Contains("start to first tick"));
  CHECK(noSharedMemoryLeft());
  auto seen = lines(readFile(d / "log.txt"), "value=");
  // 30 Hz for 2 s on a 1 ms tick: one at the first tick, then one per period
  CHECK(seen.size() == 61);
}

TEST_CASE("catsim-host allocates with mimalloc, for every library and plugin it loads", "[integration][host]") {
  // mimalloc says so at its start when asked; a host on the C library's allocator says nothing
  auto d = tempDir("alloc");
  writeFile(d / "s.yaml", chain(d / "log.txt"));
  Result r = [&] {
    SetEnv verbose("MIMALLOC_VERBOSE", "1");
    return host(d / "s.yaml", {"--duration", "0.1", "--quiet"});
  }();
  INFO(r.err);
  REQUIRE(r.code == 0);
  if (CATSIM_HOST_MIMALLOC)
    CHECK_THAT(r.err, Catch::Contains("mimalloc: process init"));
  else
    CHECK_THAT(r.err, !Catch::Contains("mimalloc"));  // a sanitizer build: its own allocator
}

namespace {
// the host's memory in transparent huge pages (kB), read from /proc while it runs
// (`large_pages`: MIMALLOC_LARGE_OS_PAGES for it, none when empty)
long hugePagesOf(const std::string& large_pages = "") {
  auto d = tempDir("huge");
  SetEnv path("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR);
  std::optional<SetEnv> pages;
  if (!large_pages.empty()) pages.emplace("MIMALLOC_LARGE_OS_PAGES", large_pages);
  Child c({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/ring_road.yaml", "vehicle_model:=kinematic",
           "step:=0.1", "n_vehicles:=220", "circumference:=2600", "outputs:=false", "--rtf", "1", "--duration", "30",
           "--quiet", "--no-broker"},
          d);
  long kb = -1;
  eventually(
      [&] {
        std::ifstream f("/proc/" + std::to_string(c.pid()) + "/smaps_rollup");
        std::string line;
        while (std::getline(f, line))
          if (line.rfind("AnonHugePages:", 0) == 0) kb = std::stol(line.substr(14));
        return kb > 0;
      },
      std::chrono::seconds(3));
  c.signal(SIGINT);
  c.wait();
  return kb;
}
}  // namespace

TEST_CASE("catsim-host's memory is in huge pages where the kernel grants them, unless the environment says no",
          "[integration][host]") {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode((std::istreambuf_iterator<char>(thp)), std::istreambuf_iterator<char>());
  if (!CATSIM_HOST_MIMALLOC || mode.find("[never]") != std::string::npos || mode.empty()) {
    WARN("no transparent huge pages here (or no mimalloc): nothing to see");
    return;
  }
  CHECK(hugePagesOf() >= 2048);  // at least one 2 MiB page
  if (mode.find("[madvise]") != std::string::npos) CHECK(hugePagesOf("0") == 0);
}

TEST_CASE("Scheduler::run delivers a pre_step message to post_step in the same tick", "[integration][sched]") {
  auto d = tempDir("lockstep");
  writeFile(d / "s.yaml", chain(d / "log.txt"));
  REQUIRE(host(d / "s.yaml", {"--duration", "1"}).code == 0);
  auto seen = lines(readFile(d / "log.txt"), "value=");
  REQUIRE(seen.size() == 31);
  std::regex re(R"(t=(\d+) it=(\d+) dt=(\d+) value=(\d+) stamp=(\d+) seq=(\d+))");
  for (size_t k = 0; k < seen.size(); ++k) {
    std::smatch m;
    REQUIRE(std::regex_search(seen[k], m, re));
    int64_t t = std::stoll(m[1]), stamp = std::stoll(m[5]);
    CHECK(t == stamp);                      // seen in the tick it was published
    CHECK(std::stoll(m[4]) == int64_t(k));  // in order, none lost
    // published at the first 1 ms tick at or after k/30 s
    int64_t due = (int64_t(k) * 1000000000 + 29) / 30;
    int64_t expect = std::max<int64_t>(1000000, (due + 999999) / 1000000 * 1000000);
    CHECK(t == expect);
  }
  // /clock goes out before the phases of a tick: the probe reads this tick's time, the last one too
  CHECK_THAT(readFile(d / "log.txt"), Catch::Contains("end last_clock=1000000000"));
}

TEST_CASE("Scheduler::run orders instances of a phase by priority, then scenario order", "[integration][sched]") {
  auto d = tempDir("priority");
  // p1 forwards to /fwd; p2 reads /fwd. If p1 runs first, p2 sees it in the same tick.
  auto scenario = [&](int p1, int p2) {
    return "plugins:\n"
           "  - {plugin: counter, robot: a, params: {rate: 10}}\n"
           "  - {plugin: probe, name: p2, robot: b, priority: " +
           std::to_string(p2) + ", remap: {~/in: /fwd}, params: {file: \"" + (d / "log2.txt").string() +
           "\"}}\n"
           "  - {plugin: probe, name: p1, robot: c, priority: " +
           std::to_string(p1) + ", remap: {~/in: /a/count, ~/out: /fwd}, params: {forward: true, file: \"" +
           (d / "log1.txt").string() + "\"}}\n";
  };
  writeFile(d / "first.yaml", scenario(-5, 5));
  REQUIRE(host(d / "first.yaml", {"--duration", "0.5"}).code == 0);
  auto same = lines(readFile(d / "log2.txt"), "value=");
  REQUIRE(!same.empty());
  std::regex re(R"(t=(\d+) .* stamp=(\d+))");
  std::smatch m;
  REQUIRE(std::regex_search(same[0], m, re));
  CHECK(m[1] == m[2]);
  fs::remove(d / "log2.txt");
  writeFile(d / "second.yaml", scenario(5, -5));
  REQUIRE(host(d / "second.yaml", {"--duration", "0.5"}).code == 0);
  auto next = lines(readFile(d / "log2.txt"), "value=");
  REQUIRE(!next.empty());
  REQUIRE(std::regex_search(next[0], m, re));
  CHECK(std::stoll(m[1]) == std::stoll(m[2]) + 1000000);  // one tick later
}

TEST_CASE(
    "runs_on: a hook runs in the ticks its messages arrive, and a shared subscription hands each message to one "
    "instance",
    "[integration][sched]") {
  auto d = tempDir("runs_on");
  const auto log = (d / "log.txt").string();
  writeFile(d / "s.yaml",
            "step: 0.001\nthreads: 1\nplugins:\n"
            "  - {plugin: counter, robot: a, params: {rate: 10}}\n"
            "  - {plugin: counter, robot: b, remap: {~/count: /shared}, params: {rate: 50}}\n"
            "  - {plugin: listener, robot: x, remap: {~/in: /a/count}, params: {file: \"" +
                log +
                "\"}}\n"
                "  - {plugin: listener, robot: y, remap: {~/in: /a/count}, params: {file: \"" +
                log + "\"}}\n");
  REQUIRE(host(d / "s.yaml", {"--duration", "1"}).code == 0);
  std::regex call(R"((\S+) call t=(\d+) it=(\d+)(.*))"), in(R"( in=(\d+)@(\d+))"), shared(R"( shared=(\d+))");
  std::map<std::string, int> calls, received;
  std::vector<int> shared_values;
  for (auto& l : lines(readFile(log), " call ")) {
    std::smatch m;
    REQUIRE(std::regex_match(l, m, call));
    std::string who = m[1], rest = m[4];
    ++calls[who];
    int64_t t = std::stoll(m[2]);
    bool got = false;
    for (std::sregex_iterator it(rest.begin(), rest.end(), in), end; it != end; ++it) {
      got = true;
      ++received[who];
      CHECK(std::stoll((*it)[2]) == t);  // run in the very tick the message came
    }
    // a call with nothing new is the every-16th-tick look for other processes' messages
    if (!got) CHECK(std::stoll(m[3]) % 16 == 0);
    for (std::sregex_iterator it(rest.begin(), rest.end(), shared), end; it != end; ++it)
      shared_values.push_back(std::stoi((*it)[1]));
  }
  for (const char* who : {"x.listener", "y.listener"}) {
    CHECK(received[who] == 11);              // 10 Hz for 1 s, none lost
    CHECK(calls[who] < 11 + 1000 / 16 + 2);  // not every tick
  }
  // 51 messages on /shared, each taken once by one of the two (a subscription each would make 102)
  std::sort(shared_values.begin(), shared_values.end());
  REQUIRE(shared_values.size() == 51);
  for (int i = 0; i <= 50; ++i) CHECK(shared_values[static_cast<size_t>(i)] == i);
}

TEST_CASE("catsim-host is deterministic for a scenario and seed, at any --rtf", "[integration][host]") {
  auto d = tempDir("determinism");
  std::string a, b;
  for (int i = 0; i < 2; ++i) {
    writeFile(d / "s.yaml", chain(d / ("log" + std::to_string(i) + ".txt"), "", 47));
    std::vector<std::string> pace =
        i == 0 ? std::vector<std::string>{"--rtf", "max"} : std::vector<std::string>{"--rtf", "5"};
    pace.insert(pace.end(), {"--duration", "0.6", "--seed", "3"});
    REQUIRE(host(d / "s.yaml", pace).code == 0);
    (i == 0 ? a : b) = readFile(d / ("log" + std::to_string(i) + ".txt"));
  }
  CHECK(!a.empty());
  CHECK(a == b);
}

TEST_CASE("catsim-host paces to --rtf against the wall clock", "[integration][host]") {
  auto d = tempDir("rtf");
  writeFile(d / "s.yaml", chain(d / "log.txt"));
  auto t0 = std::chrono::steady_clock::now();
  REQUIRE(host(d / "s.yaml", {"--duration", "1", "--rtf", "2"}).code == 0);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(wall >= 0.5);  // 1 s of sim at 2x cannot take less than 0.5 s
}

TEST_CASE("SIGINT and SIGTERM: every shutdown runs, outputs are flushed, exit 0", "[integration][host]") {
  for (int sig : {SIGINT, SIGTERM}) {
    Env e;
    auto d = tempDir("signal");
    writeFile(d / "s.yaml", chain(d / "log.txt"));
    Child c({bin("catsim-host"), (d / "s.yaml").string(), "--rtf", "1"}, d);
    REQUIRE(eventually([&] { return hostStarted(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // start-up is slower under the sanitizers
    c.signal(sig);
    Result r = c.wait(std::chrono::seconds(20));
    INFO(r.err);
    CHECK(r.code == 0);
    std::string log = readFile(d / "log.txt");
    CHECK_THAT(log, Catch::Contains("p.probe end"));  // written by shutdown()
    CHECK(lines(log, "value=").size() >= 5);
    CHECK(noSharedMemoryLeft());
  }
}

TEST_CASE("catsim-host --version prints the package's version and the plugin API it offers", "[integration][host]") {
  Result r = run({bin("catsim-host"), "--version"});
  REQUIRE(r.code == 0);
  CHECK(r.out == "catsim-host " CATSIM_VERSION " (plugin API " + std::to_string(CATSIM_API_VERSION_MAJOR) + "." +
                     std::to_string(CATSIM_API_VERSION_MINOR) + ")\n");
  CHECK(r.err.empty());
  CHECK_THAT(run({bin("catsim-host"), "--help"}).out, Catch::Contains("--version"));
}

TEST_CASE("catsim-host --describe prints a manifest as a user reads it", "[integration][host]") {
  Env e;
  Result r = run({bin("catsim-host"), "--describe", "counter"});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("counter (controller plugin, phase pre_step") && Catch::Contains("rate (double)") &&
                        Catch::Contains("[Hz]"));
  CHECK_THAT(r.out, Catch::Contains("~/count [std_msgs/UInt32]"));
  Result probe = run({bin("catsim-host"), "--describe", "probe"});
  CHECK_THAT(probe.out, Catch::Contains("file (string) REQUIRED"));
}

TEST_CASE("catsim-host --roudi external attaches to a running iox-roudi", "[integration][host]") {
  REQUIRE(fs::exists("/usr/bin/iox-roudi"));  // Debian's iceoryx package, installed by the set-up
  Env e;
  auto d = tempDir("external");
  Child roudi({"/usr/bin/iox-roudi"}, d);
  REQUIRE(eventually([] { return hostStarted(); }, std::chrono::seconds(20)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  writeFile(d / "s.yaml", chain(d / "log.txt"));
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--roudi", "external", "--duration", "1"});
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(lines(readFile(d / "log.txt"), "value=").size() == 31);
  // the broker outlives the host; stop it after the host's keep-alive has settled
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  roudi.signal(SIGINT);
  CHECK(roudi.wait(std::chrono::seconds(20)).code == 0);
}

TEST_CASE("catsim-host shows a progress line on a terminal, and not with --quiet or a pipe", "[integration][host]") {
  REQUIRE(fs::exists("/usr/bin/script"));  // util-linux: runs the host on a pseudo-terminal
  Env e;
  auto d = tempDir("progress");
  writeFile(d / "s.yaml", chain(d / "log.txt"));
  std::string cmd = bin("catsim-host") + " " + (d / "s.yaml").string() + " --duration 3 --rtf 5";
  Result tty = run({"/usr/bin/script", "-qec", cmd, "/dev/null"});
  CHECK(tty.code == 0);
  CHECK_THAT(tty.out, Catch::Contains("sim ") && Catch::Contains("/ 3.00 s") && Catch::Contains("rtf ") &&
                          Catch::Contains("left "));
  Result quiet = run({"/usr/bin/script", "-qec", cmd + " --quiet", "/dev/null"});
  CHECK(quiet.code == 0);
  CHECK_THAT(quiet.out, !Catch::Contains("left "));
  Result piped = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1"});
  CHECK(piped.code == 0);
  CHECK_THAT(piped.err, !Catch::Contains("left "));
}

TEST_CASE("catsim-host --record FILE works on every shipped scenario, beside the scenario's own recording",
          "[integration][host]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  for (auto& entry : fs::directory_iterator(std::string(CATSIM_SOURCE_DIR) + "/configs")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".yaml") continue;
    if (name.find("_ros") != std::string::npos) continue;  // needs a ROS master: ros1_bridge's test records it
    auto d = tempDir("record_all");
    fs::path bag = d / "all.bag";
    std::vector<std::string> argv = {bin("catsim-host"), entry.path().string(), "--duration", "0.5",
                                     "--quiet",          "--no-broker",         "--record",   bag.string()};
    if (name == "ring_road.yaml") argv.push_back("warmup:=0.2");  // its metrics measure after a warm-up
    auto with_out = argv;
    with_out.push_back("out:=" + (d / "out").string());
    Result r = run(with_out, std::chrono::seconds(120));
    // a scenario without an out arg refuses out:=; it runs in the test's folder then
    if (r.code != 0 && r.err.find("sets arg 'out', which the scenario does not declare") != std::string::npos)
      r = run(argv, std::chrono::seconds(120), d);
    INFO(name << ": " << r.err);
    CHECK(r.code == 0);
    REQUIRE(fs::is_regular_file(bag));
    Result info = run({bin("catsim-bag"), "info", bag.string()});
    CHECK(info.code == 0);
    CHECK_THAT(info.out, Catch::Contains("/clock") || Catch::Contains("/world/state"));
  }
}

TEST_CASE(
    "a plugin's parallelFor runs every index once a tick on the host's threads, nested loops serially, and a throw "
    "stops the run in one line",
    "[integration][host][sched]") {
  auto d = tempDir("spread");
  auto scenario = [&](const std::string& params) {
    return "step: 0.01\nplugins:\n  - {plugin: spread, params: {file: \"" + (d / "out.txt").string() + "\"" + params +
           "}}\n";
  };
  writeFile(d / "s.yaml", scenario(""));
  // two threads, spread from the first tick (no probe: its first ticks are on one thread, and
  // a loaded machine may keep one): every index once a tick, on both threads over the run
  Result two = host(d / "s.yaml", {"--duration", "0.5", "--threads", "2", "--parallel", "always", "--quiet"});
  INFO(two.err);
  REQUIRE(two.code == 0);
  CHECK(readFile(d / "out.txt") == "ticks=50 wrong=0 inner_wrong=0 threads=2 nested_elsewhere=0\n");
  // one thread: the whole range at once, in the host's thread
  Result one = host(d / "s.yaml", {"--duration", "0.5", "--threads", "1", "--quiet"});
  REQUIRE(one.code == 0);
  CHECK(readFile(d / "out.txt") == "ticks=50 wrong=0 inner_wrong=0 threads=1 nested_elsewhere=0\n");
  // a loop inside a spread loop runs at once in the thread that called it
  writeFile(d / "s.yaml", scenario(", nested: true, n: 512"));
  Result nested = host(d / "s.yaml", {"--duration", "0.5", "--threads", "2", "--quiet"});
  REQUIRE(nested.code == 0);
  CHECK_THAT(readFile(d / "out.txt"),
             Catch::StartsWith("ticks=50 wrong=0 inner_wrong=0 ") && Catch::EndsWith("nested_elsewhere=0\n"));
  // a throw from one index: the run stops with that line, exit non-zero, nothing left behind
  writeFile(d / "s.yaml", scenario(", throw_at: 3000"));
  Result bad = host(d / "s.yaml", {"--duration", "0.5", "--threads", "2", "--quiet"});
  CHECK(bad.code != 0);
  CHECK_THAT(bad.err, Catch::Contains("spread: index 3000 failed at t=30000000"));
  CHECK(lines(bad.err).size() == 1);
  CHECK(noSharedMemoryLeft());
}
