// Bad input: one clear line naming file:line or the field, a non-zero exit,
// no iceoryx abort, and no shared memory left behind.
#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

Result hostWith(const std::string& scenario, std::vector<std::string> extra = {}) {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("bad");
  writeFile(d / "bad.yaml", scenario);
  std::vector<std::string> argv{bin("catsim-host"), (d / "bad.yaml").string(), "--duration", "0.2"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv);
}

// the contract every bad input must meet
void refused(const Result& r, const std::string& must_contain) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);  // not 134 (abort) or 139 (crash)
  auto errs = r.errLines();
  REQUIRE(errs.size() == 1);
  CHECK_THAT(errs[0], Catch::StartsWith("catsim-host: error: ") && Catch::Contains(must_contain));
  CHECK(noSharedMemoryLeft());
}

}  // namespace

TEST_CASE("bad input: unknown plugin", "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: warp_drive\n"),
          "bad.yaml:2:13: plugins[0].plugin: unknown plugin 'warp_drive'");
}

TEST_CASE("bad input: missing library", "[integration][bad]") {
  auto d = tempDir("nolib");
  writeFile(d / "ghost" / "manifest.yaml", "name: ghost\nkind: controller\nlibrary: catsim_ghost\nphase: pre_step\n");
  refused(hostWith("plugins:\n  - plugin: " + (d / "ghost").string() + "\n"),
          "manifest.yaml: library: plugin ghost: library " + (d / "ghost" / "libcatsim_ghost.so").string() +
              " does not exist");
}

TEST_CASE("bad input: corrupt library", "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: corrupt\n"), "plugin corrupt: cannot load");
}

TEST_CASE("bad input: library without the entry symbol", "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: no_symbol\n"), "does not export catsim_plugin_entry");
}

TEST_CASE("bad input: api_version mismatch names both versions", "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: bad_api\n"), "built for catsim plugin API 99.0 but this host speaks 1.1");
}

TEST_CASE("bad input: manifest phase the class does not implement", "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: wrong_phase\n"), "lacks postStep");
}

TEST_CASE("bad input: unknown, mistyped, out-of-range and missing parameters", "[integration][bad]") {
  refused(hostWith("plugins:\n  - {plugin: counter, params: {rat: 3}}\n"), "bad.yaml:2:");
  refused(hostWith("plugins:\n  - {plugin: counter, params: {rat: 3}}\n"), "no parameter 'rat'");
  refused(hostWith("plugins:\n  - plugin: counter\n    params:\n      start: many\n"),
          "bad.yaml:4:14: plugins[0].params.start: expected int, got 'many'");
  refused(hostWith("plugins:\n  - plugin: counter\n    params:\n      rate: 0\n"),
          "bad.yaml:4:13: plugins[0].params.rate: value 0 is out of range [0.001, 1000000.0] Hz");
  refused(hostWith("plugins:\n  - {plugin: probe, robot: r}\n"),
          "bad.yaml:2:5: plugins[0]: plugin probe requires parameter 'file'");
}

TEST_CASE("bad input: YAML syntax error", "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: counter\n   params: {\n"), "bad.yaml:3:");
  refused(hostWith("plugins:\n  - plugin: counter\n   params: {\n"), "YAML syntax error");
}

TEST_CASE("bad input: topic names iceoryx cannot take or hold", "[integration][bad]") {
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, remap: {~/count: \"/a,b\"}}\n"), "has the character ','");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, remap: {~/count: /" + std::string(101, 'n') + "}}\n"),
          "channels hold at most 100");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: \"my car\"}\n"), "robot name 'my car'");
}

TEST_CASE("bad input: duplicate robot name", "[integration][bad]") {
  refused(hostWith("vehicles:\n  - {robot: ego, X: 0}\n  - {robot: ego, X: 10}\n"),
          "bad.yaml:3:13: vehicles[1].robot: duplicate robot name 'ego' (first used at ");
}

TEST_CASE("bad input: two publishers of one topic with different types", "[integration][bad]") {
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, remap: {~/count: /x}}\n"
                   "  - {plugin: stepvel, robot: a, remap: {~/cmd_vel: /x}}\n"),
          "topic /x is geometry_msgs/Twist for a.stepvel but std_msgs/UInt32 for a.counter");
}

TEST_CASE("bad input: a second host while one runs", "[integration][bad]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR, 1);
  auto d = tempDir("second");
  writeFile(d / "s.yaml", "plugins:\n  - {plugin: counter, robot: a}\n");
  Child first({bin("catsim-host"), (d / "s.yaml").string(), "--rtf", "1"}, d);
  REQUIRE(eventually([] { return fs::exists("/dev/shm/iceoryx_mgmt"); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1"});
  INFO(r.err);
  CHECK(r.code == 1);
  REQUIRE(r.errLines().size() == 1);
  CHECK_THAT(r.err, Catch::Contains("another catsim-host (or iox-roudi) is already running"));
  CHECK(fs::exists("/dev/shm/iceoryx_mgmt"));  // the first host's memory was not touched
  first.signal(SIGINT);
  CHECK(first.wait(std::chrono::seconds(20)).code == 0);
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("bad input: more publishers than the broker can hold, refused at validation", "[integration][bad]") {
  std::string s = "plugins:\n";
  for (int i = 0; i < 520; ++i) s += "  - {plugin: counter, robot: r" + std::to_string(i) + "}\n";
  refused(hostWith(s), "declares 522 publishers; the iceoryx broker allows 512");
}

TEST_CASE("bad input: more shared memory than /dev/shm has, refused at validation", "[integration][bad]") {
  auto d = tempDir("huge");
  writeFile(d / "huge" / "manifest.yaml",
            "name: huge\nkind: sensor\nlibrary: catsim_huge\nphase: post_step\n"
            "publishes:\n  - {topic: /big, type: sensor_msgs/Image, max_size: 1073741824, history: 16}\n");
  std::string s = "plugins:\n";
  for (int i = 0; i < 8; ++i) s += "  - {plugin: " + (d / "huge").string() + ", name: h" + std::to_string(i) + "}\n";
  refused(hostWith(s), "MiB of shared memory but /dev/shm has");
}

TEST_CASE("bad input: a plugin whose hook throws stops the host cleanly", "[integration][bad]") {
  auto d = tempDir("throw");
  Result r = hostWith(
      "plugins:\n  - {plugin: counter, robot: a, params: {throw_at: 5}}\n"
      "  - {plugin: probe, robot: p, remap: {~/in: /a/count}, params: {file: \"" +
      (d / "log.txt").string() + "\"}}\n");
  refused(r, "plugin a.counter (counter, ");
  CHECK_THAT(r.err, Catch::Contains("failed in preStep at t=0.050 s: counter reached throw_at"));
  // outputs flushed: the probe's shutdown still wrote its log
  std::string log = readFile(d / "log.txt");
  CHECK_THAT(log, Catch::Contains("value=4") && Catch::Contains("p.probe end"));
}

TEST_CASE("bad input: command-line errors", "[integration][bad]") {
  Result r = run({bin("catsim-host"), "--rtf", "fast"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--rtf needs 'max' or a factor from 0.001 to 1e6"));
  Result missing = run({bin("catsim-host"), "/nonexistent/scenario.yaml"});
  CHECK(missing.code == 1);
  CHECK_THAT(missing.err, Catch::Contains("/nonexistent/scenario.yaml: cannot open scenario (No such file"));
  auto d = tempDir("argbad");
  writeFile(d / "s.yaml", "args: {speed: 1}\n");
  Result arg = run({bin("catsim-host"), (d / "s.yaml").string(), "sped:=3"});
  CHECK(arg.code == 1);
  CHECK_THAT(arg.err, Catch::Contains("arg 'sped', which the scenario does not declare (declared: speed)"));
}

TEST_CASE("bad input: a value set by a name:=value override names the override", "[integration][bad]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  // speed flows from the command line through default.yaml's include into stepvel's constVel
  Result r = run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/default.yaml", "speed:=fast"});
  INFO(r.err);
  CHECK(r.code == 1);
  REQUIRE(r.errLines().size() == 1);
  CHECK_THAT(r.err, Catch::Contains("neighborhood.yaml:22:24: plugins[1].params.constVel") &&
                        Catch::Contains("expected double, got 'fast'") &&
                        Catch::Contains("(the value comes from speed:=fast on the command line)"));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("bad input: a plugin that fails to configure is named with file:line:col and its override",
          "[integration][bad]") {
  refused(hostWith("plugins:\n  - plugin: physics_bullet\n    params: {world: atlantis}\n"),
          "bad.yaml:2:5: plugin physics_bullet failed to configure: unknown world 'atlantis'");
  Result r = hostWith("args: {world: empty}\nplugins:\n  - plugin: physics_bullet\n    params: {world: $(arg world)}\n",
                      {"world:=atlantis"});
  refused(r, "bad.yaml:3:5: plugin physics_bullet failed to configure: unknown world 'atlantis'");
  CHECK_THAT(r.err, Catch::Contains("(parameter world comes from world:=atlantis on the command line)"));
}

TEST_CASE("catsim-host --describe shows every field a manifest declares", "[integration][describe]") {
  auto d = tempDir("describe");
  writeFile(d / "full" / "manifest.yaml",
            "name: full\nkind: bridge\nlibrary: catsim_full\nphase: post_step\npriority: late\nrate_param: hz\n"
            "scenario_key: fullkey\nsubscribes_all: 7\npublishes_any: {topics: 3, max_size: 4096}\n"
            "params:\n  hz: {type: double, default: 5, unit: Hz, range: [0.5, 50], doc: \"how often\"}\n"
            "  mode: {type: string, choices: [a, b]}\n"
            "vehicle_params:\n  lidar: {type: bool, default: false, doc: \"a switch\"}\n"
            "  height: {type: double, default: 1, unit: m, range: [0, 3]}\n"
            "publishes:\n  - {topic: ~/out, type: nav_msgs/Path, max_size: 9000, max_size_per_vehicle: 64, history: 2,"
            " per_vehicle: true, switch: on, doc: \"per car\"}\n"
            "subscribes:\n  - {topic: /in, type: std_msgs/Float64, queue: 5}\n");
  // a bool parameter for the switch
  std::string m = readFile(d / "full" / "manifest.yaml");
  m.insert(m.find("vehicle_params:"), "  on: {type: bool, default: true}\n");
  writeFile(d / "full" / "manifest.yaml", m);
  Result r = run({bin("catsim-host"), "--describe", (d / "full").string()});
  INFO(r.err << r.out);
  REQUIRE(r.code == 0);
  for (const char* want :
       {"full (bridge plugin, phase post_step, priority late)", "rate:     parameter hz (Hz)", "scenario key: fullkey",
        "hz (double) default 5 [Hz] range [0.5, 50.0]", "how often", "mode (string) REQUIRED one of {a, b}",
        "lidar (bool) default false", "a switch", "height (double) default 1 [m] range [0.0, 3.0]",
        "~/out [nav_msgs/Path] max_size 9000 B + 64 B per vehicle, history 2, one per vehicle (switch: on)", "per car",
        "/in [std_msgs/Float64] max_size 8 B, queue 5", "up to 3 topics chosen at run time, max_size 4096 B",
        "every channel of the scenario, queue 7"})
    CHECK_THAT(r.out, Catch::Contains(want));
}
