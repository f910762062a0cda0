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
  CHECK_THAT(r.err, Catch::Contains("--rtf needs 'max' or a positive factor"));
  Result missing = run({bin("catsim-host"), "/nonexistent/scenario.yaml"});
  CHECK(missing.code == 1);
  CHECK_THAT(missing.err, Catch::Contains("/nonexistent/scenario.yaml: cannot open file"));
  auto d = tempDir("argbad");
  writeFile(d / "s.yaml", "args: {speed: 1}\n");
  Result arg = run({bin("catsim-host"), (d / "s.yaml").string(), "sped:=3"});
  CHECK(arg.code == 1);
  CHECK_THAT(arg.err, Catch::Contains("arg 'sped', which the scenario does not declare (declared: speed)"));
}
