// Bad input: one clear line naming file:line or the field, a non-zero exit,
// no iceoryx abort, and no shared memory left behind.
#include "../support/process.hpp"

#include <catsim/abi.h>
#include <catch2/catch.hpp>

#include <algorithm>

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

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
  refused(hostWith("plugins:\n  - plugin: bad_api\n"), "built for catsim plugin API 99.0 but this host speaks " +
                                                           std::to_string(CATSIM_API_VERSION_MAJOR) + "." +
                                                           std::to_string(CATSIM_API_VERSION_MINOR));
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
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1"});
  INFO(r.err);
  CHECK(r.code == 1);
  REQUIRE(r.errLines().size() == 1);
  CHECK_THAT(r.err, Catch::Contains("another catsim-host (or iox-roudi) is already running"));
  CHECK(hostStarted());  // the first host's files were not touched
  first.signal(SIGINT);
  CHECK(first.wait(std::chrono::seconds(20)).code == 0);
  CHECK(noSharedMemoryLeft());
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
  Result par = run({bin("catsim-host"), "--parallel", "sometimes"});
  CHECK(par.code == 2);
  CHECK_THAT(par.err, Catch::Contains("--parallel needs auto or always, got 'sometimes'"));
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
  // r flows from the command line through default.yaml's include into velocity_control's r
  Result r = run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/default.yaml", "r:=fast"});
  INFO(r.err);
  CHECK(r.code == 1);
  REQUIRE(r.errLines().size() == 1);
  // the line of velocity_control's params in the file
  std::string cfg = readFile(std::string(CATSIM_SOURCE_DIR) + "/configs/paper_velocity_control.yaml");
  int line = 1 + static_cast<int>(
                     std::count(cfg.begin(), cfg.begin() + static_cast<long>(cfg.find("params: {r: $(arg r)}")), '\n'));
  CHECK_THAT(r.err,
             Catch::Contains("paper_velocity_control.yaml:" + std::to_string(line) + ":17: plugins[2].params.r") &&
                 Catch::Contains("expected double, got 'fast'") &&
                 Catch::Contains("(the value comes from r:=fast on the command line)"));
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

namespace {
/// the error line of a host run that must be refused quickly
Result quickly(const std::vector<std::string>& argv) {
  auto t0 = std::chrono::steady_clock::now();
  Result r = run(argv, std::chrono::seconds(20));
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(8));
  return r;
}

bool validUtf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    auto c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    i += n;
  }
  return true;
}
}  // namespace

TEST_CASE("bad input: devices, pipes and huge files are refused at once wherever a file is named",
          "[integration][bad]") {
  auto d = tempDir("devfiles");
  ::mkfifo((d / "pipe.yaml").c_str(), 0644);
  {
    // a sparse 100 MB file: its size alone refuses it
    std::ofstream big(d / "big.yaml");
    big.seekp(100 << 20);
    big << "x";
  }
  for (const std::string& f : std::vector<std::string>{"/dev/zero", "/dev/urandom", (d / "pipe.yaml").string()}) {
    INFO(f);
    refused(hostWith("include:\n  - {file: " + f + "}\n"), "not a regular file");
    refused(hostWith("plugins:\n  - {plugin: physics_bullet, params: {world: " + f + "}}\n"), "not a regular file");
    Result desc = quickly({bin("catsim-host"), "--describe", f});
    CHECK(desc.code != 0);
    CHECK_THAT(desc.err, Catch::Contains("not a regular file"));
    Result top = quickly({bin("catsim-host"), f});
    CHECK(top.code == 1);
    CHECK_THAT(top.err, Catch::Contains("not a regular file"));
  }
  refused(hostWith("include:\n  - {file: " + (d / "big.yaml").string() + "}\n"), "may hold at most 16 MiB");
  Result bag = quickly({bin("catsim-bag"), "info", "/dev/zero"});
  CHECK(bag.code == 1);
  CHECK_THAT(bag.err, Catch::Contains("not a regular file"));
}

TEST_CASE("bad input: YAML alias bombs and oversized documents are refused in a moment", "[integration][bad]") {
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c)
    bomb += std::string(1, c) + ": &" + c + " [*" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
            ", *" + char(c - 1) + ", *" + char(c - 1) + "]\n";
  // 10^10 values once expanded, under each key that takes a value
  std::string indented;
  std::stringstream in(bomb);
  for (std::string l; std::getline(in, l);) indented += "    " + l + "\n";
  for (std::string key : {"doc", "args", "vehicles"}) {
    INFO(key);
    refused(hostWith(key + ":\n  defs:\n" + indented), "expands to more than");
  }
  std::string deep(300, '[');
  refused(hostWith("doc: " + deep + "\n"), "nested more than 256 levels deep");
}

TEST_CASE("bad input: documents that are not maps, keys that are not names, keys given twice", "[integration][bad]") {
  refused(hostWith("just a string\n"), "bad.yaml:1:1: a scenario is a map of keys");
  refused(hostWith("- plugin: counter\n"),
          "bad.yaml:1:1: a scenario is a map of keys (doc, args, vehicles, plugins, ...), "
          "not a list");
  refused(hostWith("? {a: 1}\n: 2\n"), "bad.yaml:1:3: a key must be a plain name, not a map");
  refused(hostWith("step: 0.001\nduration: 1\nstep: 0.01\n"),
          "bad.yaml:3:1: key 'step' appears twice (first at line 1)");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a}\nplugins:\n  - {plugin: counter, robot: b}\n"),
          "bad.yaml:3:1: key 'plugins' appears twice (first at line 1)");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, params: {rate: 5, rate: 6}}\n"),
          "key 'rate' appears twice");
}

TEST_CASE("bad input: every number is checked against its range before it becomes nanoseconds", "[integration][bad]") {
  refused(hostWith("clock_rate: 1.0e13\n"),
          "bad.yaml:1:13: clock_rate: must be 0 (every tick) or a rate from 0.1 to 1e9 Hz");
  refused(hostWith("duration: 1.0e12\n"), "bad.yaml:1:11: duration: must be between 0 and 1e9 seconds");
  refused(hostWith("duration: 1e308\n"), "duration: must be between 0 and 1e9 seconds");
  refused(hostWith("duration: 0.0000001\n"), "is shorter than one step");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, priority: 99999999999}\n"),
          "priority: expected an integer from -1000000 to 1000000");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, params: {rate: 1.0e12}}\n"),
          "rate: value 1.0e12 is out of range");
  Result inf =
      quickly({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/default.yaml", "--duration", "inf"});
  CHECK(inf.code == 2);
  CHECK_THAT(inf.err, Catch::Contains("--duration needs seconds between 0 and 1e9"));
  Result rtf =
      quickly({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/default.yaml", "--rtf", "1e-300"});
  CHECK(rtf.code == 2);
  CHECK_THAT(rtf.err, Catch::Contains("--rtf needs 'max' or a factor from 0.001 to 1e6"));
  refused(hostWith("vehicles:\n  - {robot: ego}\nplugins:\n  - {plugin: physics_bullet, params: {world: ring, "
                   "circumference: 1.0e-300}}\n"),
          "circumference: 1e-300 m is too short for a ring road");
  auto d = tempDir("friction");
  writeFile(d / "slick.yaml", "name: slick\nground: {friction: 0}\n");
  refused(hostWith("plugins:\n  - {plugin: physics_bullet, params: {world: " + (d / "slick.yaml").string() + "}}\n"),
          "slick.yaml:2:20: ground.friction: value 0 is out of range [0.05, 5.0]");
}

TEST_CASE("bad input: instance and robot names follow the name rule, and error lines stay valid UTF-8",
          "[integration][bad]") {
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, name: \"a,b\"}\n"),
          "instance name 'a,b' has the character ','");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, name: \"[x]\"}\n"), "has the character '['");
  Result nl = hostWith("plugins:\n  - {plugin: counter, robot: a, name: \"two\\nlines\"}\n");
  refused(nl, "has the character '\\x0a'");
  Result utf = hostWith("vehicles:\n  - {robot: \"f\xc3\xbcr\"}\nplugins:\n  - plugin: physics_bullet\n");
  refused(utf, "robot name");
  CHECK(validUtf8(utf.err));
  Result raw = hostWith("vehicles:\n  - {robot: \"\xff\xfe\"}\nplugins:\n  - plugin: physics_bullet\n");
  refused(raw, "");
  CHECK(validUtf8(raw.err));
}

TEST_CASE("bad input: --record takes any file name, never replaces a non-regular file, and checks before the run",
          "[integration][bad]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("recordname");
  std::string scenario = std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml";
  // quotes and would-be YAML are just a name
  for (std::string name : {"a\"b.bag", "x.bag\", compression: bz2, y: \"z.bag"}) {
    Result r = run({bin("catsim-host"), scenario, "--duration", "0.2", "--quiet", "--record", (d / name).string()});
    INFO(r.err);
    CHECK(r.code == 0);
    CHECK(fs::is_regular_file(d / name));
    Result info = run({bin("catsim-bag"), "info", (d / name).string()});
    CHECK_THAT(info.out, Catch::Contains("compression: none"));
  }
  struct stat before {};
  REQUIRE(::stat("/dev/full", &before) == 0);
  for (std::string target : {std::string("/dev/full"), d.string()}) {
    Result r = quickly({bin("catsim-host"), scenario, "--duration", "30", "--record", target});
    INFO(r.err);
    CHECK(r.code == 1);
    REQUIRE(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(target + ": "));
    CHECK_THAT(r.err, Catch::Contains("not a regular file") || Catch::Contains("is a directory") ||
                          Catch::Contains("is under /dev"));
    CHECK(noSharedMemoryLeft());
  }
  struct stat after {};
  REQUIRE(::stat("/dev/full", &after) == 0);
  CHECK(S_ISCHR(after.st_mode));
  CHECK(after.st_rdev == before.st_rdev);
  fs::create_symlink("/dev/null", d / "link.bag");
  Result link = quickly({bin("catsim-host"), scenario, "--duration", "1", "--record", (d / "link.bag").string()});
  CHECK(link.code == 1);
  CHECK_THAT(link.err, Catch::Contains("link.bag: exists and is not a regular file"));
}

TEST_CASE("bad input: every path of a scenario is relative to the file that names it", "[integration][bad]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("paths");
  writeFile(d / "scen" / "worlds" / "tiny.yaml", "name: tiny\nground: {size: 200}\n");
  std::string body =
      "duration: 0.2\nvehicles:\n  - {robot: ego}\nplugins:\n"
      "  - {plugin: physics_bullet, params: {world: worlds/tiny.yaml}}\n";
  writeFile(d / "scen" / "run.yaml", "args: {bag: out/run.bag}\n" + body + "record: {file: $(arg bag)}\n");
  writeFile(d / "scen" / "plain.yaml", body);
  fs::create_directories(d / "scen" / "out");
  fs::create_directories(d / "cwd");
  // run from another folder: the world and the bag are the scenario's
  auto in_cwd = [&](std::vector<std::string> argv) { return run(argv, std::chrono::seconds(60), d / "cwd").code; };
  CHECK(in_cwd({bin("catsim-host"), "../scen/run.yaml", "--quiet"}) == 0);
  CHECK(fs::exists(d / "scen" / "out" / "run.bag"));
  // what the command line names is relative to the working directory
  CHECK(in_cwd({bin("catsim-host"), "../scen/run.yaml", "--quiet", "bag:=mine.bag"}) == 0);
  CHECK(fs::exists(d / "cwd" / "mine.bag"));
  CHECK(in_cwd({bin("catsim-host"), "../scen/plain.yaml", "--quiet", "--record", "flag.bag"}) == 0);
  CHECK(fs::exists(d / "cwd" / "flag.bag"));
}

TEST_CASE("bad input: YAML that is not plain data (tags, a second document, hex floats, NUL escapes)",
          "[integration][bad]") {
  refused(hostWith("doc: !!binary aGVsbG8=\n"), "bad.yaml:1:6: the tag tag:yaml.org,2002:binary is not plain data");
  refused(hostWith("plugins:\n  - !custom {plugin: counter, robot: a}\n"),
          "bad.yaml:2:5: the tag !custom is not plain data");
  refused(hostWith("doc: !!python/object:os.system echo\n"), "is not plain data");
  refused(hostWith("step: 0.01\n---\nstep: 0.1\n"), "bad.yaml:3:1: a second document (after ---)");
  refused(hostWith("step: 0x1p-7\n"), "bad.yaml:1:7: step: expected a number, got '0x1p-7'");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, params: {rate: 0x10}}\n"), "expected double, got '0x10'");
  refused(hostWith("plugins:\n  - {plugin: counter, robot: a, name: \"a\\0b\"}\n"), "a value holds a NUL byte");
  refused(hostWith("vehicles:\n  - {robot: \"ego\\0\"}\nplugins:\n  - plugin: physics_bullet\n"),
          "a value holds a NUL byte");
  // a world file is read the same way
  auto d = tempDir("worldtags");
  writeFile(d / "w.yaml", "name: !!str w\n");
  refused(hostWith("plugins:\n  - {plugin: physics_bullet, params: {world: " + (d / "w.yaml").string() + "}}\n"),
          "w.yaml:1:7: the tag tag:yaml.org,2002:str is not plain data");
}

TEST_CASE("bad input: values that parse but make no sense", "[integration][bad]") {
  refused(hostWith("clock_rate: 1e-7\n"), "clock_rate: must be 0 (every tick) or a rate from 0.1 to 1e9 Hz, got 1e-7");
  Result tiny =
      quickly({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/empty.yaml", "--duration", "1e-30"});
  CHECK(tiny.code == 1);
  CHECK_THAT(tiny.err, Catch::Contains("duration: 1e-30 s is shorter than one step (0.01 s)"));
  auto d = tempDir("worlds");
  auto world = [&](const std::string& name, const std::string& text) {
    writeFile(d / name, text);
    return hostWith("vehicles:\n  - {robot: ego}\nplugins:\n  - {plugin: physics_bullet, params: {world: " +
                    (d / name).string() + "}}\n");
  };
  refused(world("far.yaml", "name: far\nobjects:\n  - {name: b, box: [1, 1, 1], at: [1e300, 0, 0]}\n"),
          "far.yaml:3:35: objects[0].at: places the object more than 1e6 m from the world's origin");
  refused(world("flat.yaml",
                "name: flat\nobjects:\n  - name: m\n    mesh:\n      vertices: [[0, 0, 0], [1, 1, 1], [2, 2, 2]]\n"
                "      triangles: [[0, 1, 2]]\n"),
          "flat.yaml:6:19: objects[0].mesh.triangles[0]: the triangle has no area");
  refused(world("same.yaml",
                "name: same\nobjects:\n  - name: m\n    mesh:\n      vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
                "      triangles: [[0, 1, 1]]\n"),
          "the triangle has no area");
  refused(world("null.yaml", "name: null\n"), "null.yaml:1:7: name: expected a name (text)");
  refused(world("tilde.yaml", "name: ~\n"), "name: expected a name (text)");
  // repeat: 0 of the cars, and a plugin still drives one of them
  refused(hostWith("vehicles:\n  - {repeat: 0, robot: car$(index)}\nplugins:\n  - plugin: physics_bullet\n"
                   "  - {plugin: stepvel, robot: car0}\n"),
          "bad.yaml:5:5: plugins: car0.stepvel names robot car0, which no vehicle has (the scenario has no vehicles)");
}

TEST_CASE("bad input: a scenario whose wiring contradicts itself", "[integration][bad]") {
  const std::string cars =
      "vehicles:\n  - {robot: ego}\n  - {robot: other, X: 20}\nplugins:\n  - plugin: physics_bullet\n";
  refused(hostWith(cars + "  - {plugin: physics_bullet, name: second}\n"),
          "plugins: second is a second physics plugin (the first is physics_bullet at ");
  // two interposers onto one output
  refused(hostWith(cars + "  - {plugin: obstaclestopper, robot: ego}\n"
                          "  - {plugin: path_follower, robot: ego, remap: {~/cmd_vel_steered: /ego/cmd_vel_safe}}\n"),
          "both interpose onto /ego/cmd_vel_safe");
  // an interposer cycle: a -> b, b -> a
  refused(hostWith(cars +
                   "  - {plugin: obstaclestopper, robot: ego, remap: {~/cmd_vel: /ego/a, ~/cmd_vel_safe: /ego/b}}\n"
                   "  - {plugin: path_follower, robot: ego, remap: {~/cmd_vel: /ego/b, ~/cmd_vel_steered: /ego/a}}\n"),
          "interposers make a cycle");
  // remaps: two types onto one name, an output onto its own input, onto "/", onto another robot's command
  refused(hostWith(cars + "  - {plugin: stepvel, robot: ego, remap: {~/cmd_vel: /ego/odom}}\n"),
          "topic /ego/odom is geometry_msgs/Twist for ego.stepvel but nav_msgs/Odometry for");
  refused(hostWith(cars + "  - {plugin: obstaclestopper, robot: ego, remap: {~/cmd_vel_safe: /ego/cmd_vel}}\n"),
          "remap: ego.obstaclestopper would read its own output: ~/cmd_vel_safe and ~/cmd_vel are both /ego/cmd_vel");
  refused(hostWith(cars + "  - {plugin: idm, robot: ego, remap: {~/cmd_vel: /ego/vel}}\n"),
          "remap: ego.idm would read its own output");
  refused(hostWith(cars + "  - {plugin: stepvel, robot: ego, remap: {~/cmd_vel: /}}\n"), "topic '/' names no topic");
  refused(hostWith(cars + "  - {plugin: stepvel, robot: ego, remap: {~/cmd_vel: /other/cmd_vel}}\n"),
          "remap: ego.stepvel (robot ego) would publish ~/cmd_vel on /other/cmd_vel, a channel of robot other");
  // two outputs of one plugin onto one channel
  refused(hostWith(cars + "  - {plugin: distance_estimator, robot: ego, remap: {~/rel_vel: /ego/lead_dist}}\n"),
          "would publish ~/lead_dist and ~/rel_vel on one channel");
  // more instances than a scenario may have
  refused(hostWith("plugins:\n  - {repeat: 4097, plugin: counter, robot: c$(index)}\n"),
          "repeat: expected a count from 0 to 4096 (the most plugins a scenario may have), got '4097'");
  refused(hostWith("vehicles:\n  - {repeat: 50000, robot: c$(index)}\n"),
          "repeat: expected a count from 0 to 2048 (the most vehicles a scenario may have)");
  // play and record of one bag, a recording onto the scenario's own files, two recorders onto one file
  auto d = tempDir("clash");
  Result rec = run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/empty.yaml", "--duration", "0.1",
                    "--record", (d / "in.bag").string(), "--quiet"});
  REQUIRE(rec.code == 0);
  refused(hostWith("play: {file: " + (d / "in.bag").string() + "}\nrecord: {file: " + (d / "in.bag").string() + "}\n"),
          "in.bag would overwrite play's file");
  writeFile(d / "inc.yaml", "step: 0.01\n");
  writeFile(d / "profile.csv", "Time,speed\n0,1\n");
  writeFile(d / "main.yaml",
            "include: [{file: inc.yaml}]\nvehicles:\n  - {robot: ego}\nplugins:\n"
            "  - plugin: physics_bullet\n"
            "  - {plugin: velinjector, robot: ego, params: {csvfile: profile.csv}}\n"
            "record: {file: $(arg bag)}\nargs: {bag: x.bag}\n");
  for (std::string target : {"inc.yaml", "profile.csv", "main.yaml"}) {
    Result r = quickly({bin("catsim-host"), (d / "main.yaml").string(), "bag:=" + (d / target).string()});
    INFO(r.err);
    CHECK(r.code == 1);
    CHECK(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(target + " would overwrite ") && Catch::Contains("which the scenario reads"));
  }
  refused(
      hostWith("record:\n  - {file: " + (d / "two.bag").string() + "}\n  - {file: " + (d / "two.bag").string() + "}\n"),
      "two outputs of a run cannot share a file");
}

TEST_CASE("bad input: args with a fixed set of values or a range, and a warm-up longer than the run",
          "[integration][bad]") {
  std::string ring = std::string(CATSIM_SOURCE_DIR) + "/configs/ring_road.yaml";
  for (auto& [arg, says] : std::vector<std::pair<std::string, std::string>>{
           {"av_controller:=folower_stopper",
            "args.av_controller: 'folower_stopper' is not one of: none, follower_stopper, pi_saturation, python, "
            "external (from "
            "av_controller:=folower_stopper on the command line)"},
           {"n_vehicles:=1", "args.n_vehicles: value 1 is out of range [2.0, 2000.0]"},
           {"n_vehicles:=0", "value 0 is out of range"},
           {"human_model:=gipps", "'gipps' is not one of: idm, ovm"},
           {"warmup:=700", "warmup: 700.0 s is not shorter than the run (600.0 s): nothing would be measured"}}) {
    Result r = quickly({bin("catsim-host"), ring, arg});
    INFO(arg << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(says));
  }
  // --describe shows them
  Result desc = quickly({bin("catsim-host"), "--describe", ring});
  CHECK(desc.code == 0);
  CHECK_THAT(
      desc.out,
      Catch::Contains("av_controller default none  one of {none, follower_stopper, pi_saturation, python, external}") &&
          Catch::Contains("n_vehicles default 22  range [2.0, 2000.0]"));
  // an include that sets an arg outside its choices names the include
  auto d = tempDir("choices");
  writeFile(d / "inner.yaml", "args:\n  mode: {default: a, choices: [a, b]}\n");
  writeFile(d / "outer.yaml", "include: [{file: inner.yaml, args: {mode: c}}]\n");
  Result inc = quickly({bin("catsim-host"), (d / "outer.yaml").string()});
  CHECK_THAT(inc.err,
             Catch::Contains("inner.yaml:2:9: args.mode: 'c' is not one of: a, b (from the include that sets it)"));
}

TEST_CASE("bad input: outputs are checked before the run, never after it", "[integration][bad]") {
  auto d = tempDir("outputs");
  fs::create_directories(d / "adir");
  writeFile(d / "afile", "x");
  std::string ring = std::string(CATSIM_SOURCE_DIR) + "/configs/ring_road.yaml";
  auto metrics = [&](const std::string& file, const std::string& figure) {
    writeFile(d / "m.yaml", "include: [{file: " + ring + ", args: {out: " + (d / "run").string() +
                                "}}]\nmetrics: {file: \"" + file + "\", figure: \"" + figure + "\"}\n");
    return quickly({bin("catsim-host"), (d / "m.yaml").string(), "--duration", "300"});
  };
  for (auto& [file, figure, says] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {(d / "adir").string(), "", "is a directory; give the metrics file a file name"},
           {"/proc/catsim_summary.json", "", "is under /proc"},
           {"/dev/full", "", "is under /dev"},
           {(d / "afile" / "s.json").string(), "", "afile is a file, not a folder"},
           {(d / "run" / "ring_road.bag").string(), "", "two outputs of a run cannot share a file"},
           {(d / "same.json").string(), (d / "same.json").string(), "does not end in .png, .svg, .pdf"},
           {(d / "s.json").string(), (d / "s.json.png").string() + "x", "does not end in .png, .svg, .pdf"},
           {(d / "s.json").string(), (d / "f.png").string(), ""}}) {
    if (says.empty()) continue;
    Result r = metrics(file, figure);
    INFO(file << " " << figure << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(says));
    CHECK_FALSE(fs::exists(d / "run" / "ring_road.bag"));  // nothing ran, nothing was written
  }
  // the same path as each other
  writeFile(d / "m2.yaml", "include: [{file: " + ring + ", args: {out: " + (d / "run").string() + "}}]\n" +
                               "metrics: {file: " + (d / "x.png").string() + ", figure: " + (d / "x.png").string() +
                               "}\n");
  Result same = quickly({bin("catsim-host"), (d / "m2.yaml").string()});
  CHECK_THAT(same.err, Catch::Contains("two outputs of a run cannot share a file"));
  // the recorder's csv folder, and csv_topics without it
  auto rec = [&](const std::string& extra) {
    writeFile(d / "r.yaml", "include: [{file: " + std::string(CATSIM_SOURCE_DIR) +
                                "/configs/empty.yaml}]\nrecord: {file: " + (d / "r.bag").string() + extra + "}\n");
    return quickly({bin("catsim-host"), (d / "r.yaml").string(), "--duration", "0.1"});
  };
  CHECK_THAT(rec(", csv: " + (d / "afile").string()).err, Catch::Contains("exists and is not a folder"));
  CHECK_THAT(rec(", csv: /proc/x").err, Catch::Contains("is under /proc"));
  CHECK_THAT(rec(", csv: " + (d / "afile" / "csv").string()).err, Catch::Contains("is a file, not a folder"));
  CHECK_THAT(rec(", csv_topics: /catvehicle/vel").err,
             Catch::Contains("csv_topics: given without csv: (the folder the CSVs go to)"));
  CHECK_FALSE(fs::exists(d / "r.bag"));
}

TEST_CASE("bad input: error lines stay short, and an expression cannot take long", "[integration][bad]") {
  std::string huge(2 << 20, '1');
  for (size_t i = 1; i < huge.size(); i += 2) huge[i] = '+';
  huge.back() = '1';
  Result r = hostWith("plugins:\n  - {plugin: counter, robot: a, params: {start: \"$(eval " + huge + " +)\"}}\n");
  INFO(r.err.substr(0, 300));
  CHECK(r.code == 1);
  CHECK(r.errLines().size() == 1);
  CHECK(r.err.size() < 1000);
  CHECK_THAT(r.err, Catch::Contains("an expression may have at most 4096"));
  // a long value quoted in any error is cut: every line within 4 KiB
  std::string name(100000, 'x');
  Result v = hostWith("plugins:\n  - {plugin: counter, robot: a, params: {rate: " + name + "}}\n");
  CHECK(v.code == 1);
  CHECK(v.err.size() <= 4200);
  CHECK_THAT(v.err, Catch::Contains("expected double, got 'xxxx") && Catch::Contains("(100000 bytes)"));
}
