#include "config/scenario.hpp"

#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace catsim::core;
using catsim::test::tempDir;
using catsim::test::writeFile;

namespace {
struct PluginPath {
  PluginPath() { ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1); }
};

Scenario load(const std::string& text, std::map<std::string, std::string> over = {}) {
  PluginPath p;
  auto d = tempDir("scenario");
  writeFile(d / "s.yaml", text);
  ScenarioOptions o;
  o.overrides = std::move(over);
  return loadScenario((d / "s.yaml").string(), o);
}

std::string errorOf(const std::string& text, std::map<std::string, std::string> over = {}) {
  try {
    load(text, over);
  } catch (const catsim::Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("Scenario args: defaults, $(arg), command-line overrides", "[core][config]") {
  const char* text =
      "args: {robot: {default: ego}, n: 5}\n"
      "plugins:\n"
      "  - plugin: counter\n"
      "    robot: $(arg robot)\n"
      "    params: {start: $(arg n), rate: 10}\n";
  Scenario a = load(text);
  REQUIRE(a.instances.size() == 1);
  CHECK(a.instances[0].robot == "ego");
  CHECK(a.instances[0].params.at("start").i == 5);
  CHECK(a.instances[0].publishes.at(0).name == "/ego/count");
  CHECK(a.instances[0].rate.num == 10000000);
  Scenario b = load(text, {{"robot", "leader"}, {"n", "7"}});
  CHECK(b.instances[0].publishes.at(0).name == "/leader/count");
  CHECK(b.instances[0].params.at("start").i == 7);
  CHECK_THAT(errorOf(text, {{"nosuch", "1"}}), Catch::Contains("does not declare") && Catch::Contains("nosuch"));
}

TEST_CASE("Scenario include passes args and honours if/unless", "[core][config]") {
  PluginPath p;
  auto d = tempDir("include");
  writeFile(d / "car.yaml",
            "args: {robot: car, start: 0}\n"
            "plugins:\n  - {plugin: counter, robot: $(arg robot), params: {start: $(arg start)}}\n");
  writeFile(d / "main.yaml",
            "args: {second: false}\n"
            "include:\n"
            "  - {file: car.yaml, args: {robot: a, start: 1}}\n"
            "  - {file: car.yaml, args: {robot: b}, if: $(arg second)}\n"
            "  - {file: car.yaml, args: {robot: c}, unless: $(arg second)}\n");
  Scenario s = loadScenario((d / "main.yaml").string(), {});
  REQUIRE(s.instances.size() == 2);
  CHECK(s.instances[0].robot == "a");
  CHECK(s.instances[0].params.at("start").i == 1);
  CHECK(s.instances[1].robot == "c");
  ScenarioOptions second;
  second.overrides = {{"second", "true"}};
  Scenario t = loadScenario((d / "main.yaml").string(), second);
  REQUIRE(t.instances.size() == 2);
  CHECK(t.instances[1].robot == "b");
}

TEST_CASE("Scenario errors name file, line and field", "[core][config]") {
  CHECK_THAT(errorOf("plugins:\n  - plugin: counter\n    params: {rate: fast}\n"),
             Catch::Contains("s.yaml:3:") && Catch::Contains("params.rate") && Catch::Contains("expected double"));
  CHECK_THAT(errorOf("plugins:\n  - plugin: counter\n    params: {rate: -3}\n"),
             Catch::Contains("s.yaml:3") && Catch::Contains("out of range"));
  CHECK_THAT(errorOf("plugins:\n  - plugin: counter\n    params: {sped: 1}\n"),
             Catch::Contains("no parameter 'sped'") && Catch::Contains("rate"));
  CHECK_THAT(errorOf("plugins:\n  - plugin: probe\n    robot: r\n"),
             Catch::Contains("s.yaml:2") && Catch::Contains("requires parameter 'file'"));
  CHECK_THAT(errorOf("plugins:\n  - plugin: nosuchplugin\n"),
             Catch::Contains("s.yaml:2:") && Catch::Contains("unknown plugin 'nosuchplugin'"));
  CHECK_THAT(errorOf("plugins: [\n"), Catch::Contains("s.yaml:") && Catch::Contains("YAML syntax error"));
  CHECK_THAT(errorOf("stepp: 0.001\n"), Catch::Contains("s.yaml:1:1") && Catch::Contains("unknown key 'stepp'"));
  CHECK_THAT(errorOf("plugins:\n  - plugin: counter\n    robot: r\n    remap: {~/count: \"/bad,name\"}\n"),
             Catch::Contains("s.yaml:4") && Catch::Contains("','"));
  CHECK_THAT(
      errorOf("plugins:\n  - plugin: counter\n    robot: r\n    remap: {~/count: /" + std::string(120, 'x') + "}\n"),
      Catch::Contains("at most 100"));
  CHECK_THAT(errorOf("vehicles:\n  - {robot: ego}\n  - {robot: ego}\n"),
             Catch::Contains("s.yaml:3") && Catch::Contains("duplicate robot name 'ego'"));
  CHECK_THAT(
      errorOf("plugins:\n  - {plugin: counter, robot: a, remap: {~/count: /x}}\n"
              "  - {plugin: stepvel, robot: a, remap: {~/cmd_vel: /x}}\n"),
      Catch::Contains("topic /x") && Catch::Contains("std_msgs/UInt32") && Catch::Contains("geometry_msgs/Twist"));
  CHECK_THAT(errorOf("plugins:\n  - {plugin: counter, robot: a}\n  - {plugin: counter, robot: a}\n"),
             Catch::Contains("two plugin instances are named 'a.counter'"));
  CHECK_THAT(errorOf("plugins:\n  - {plugin: counter, params: {rate: $(arg x)}}\n"),
             Catch::Contains("$(arg x)") && Catch::Contains("no such arg"));
}

TEST_CASE("Manifest errors name the manifest file and field", "[core][config]") {
  auto d = tempDir("manifest");
  writeFile(d / "m" / "manifest.yaml",
            "name: m\nkind: controller\nlibrary: catsim_m\nphase: pre_step\n"
            "params:\n  r: {type: float}\n");
  try {
    findPlugin((d / "m").string(), "");
    FAIL("no error");
  } catch (const catsim::Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("manifest.yaml:6") && Catch::Contains("params.r.type") &&
                             Catch::Contains("unknown parameter type 'float'"));
  }
}

TEST_CASE("Manifest: runs_on names a subscription, and shared is for subscriptions only", "[core][config]") {
  auto d = tempDir("manifest_runs_on");
  auto errorOf = [&](const std::string& body) -> std::string {
    static int n = 0;
    std::filesystem::path dir = d / ("m" + std::to_string(++n));
    writeFile(dir / "manifest.yaml", "name: m\nkind: sensor\nlibrary: catsim_m\nphase: post_step\n" + body);
    try {
      findPlugin(dir.string(), "");
    } catch (const catsim::Error& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(errorOf("runs_on: ~/scan\nsubscribes:\n  - {topic: ~/other, type: std_msgs/UInt32}\n"),
             Catch::Contains("manifest.yaml:5") && Catch::Contains("runs_on") &&
                 Catch::Contains("'~/scan', which is not a topic under subscribes"));
  CHECK_THAT(errorOf("publishes:\n  - {topic: ~/out, type: std_msgs/UInt32, shared: true}\n"),
             Catch::Contains("publishes[0]") && Catch::Contains("shared"));
  CHECK(errorOf("runs_on: ~/in\nsubscribes:\n  - {topic: ~/in, type: std_msgs/UInt32, shared: true}\n").empty());
  Manifest m = loadManifest(d / "m3" / "manifest.yaml");
  CHECK(m.runs_on == "~/in");
  CHECK(m.subscribes.at(0).shared);
  CHECK_THAT(describeManifest(m), Catch::Contains("runs on:  ~/in") && Catch::Contains("shared by the host"));
}

TEST_CASE("$(eval): arithmetic, comparisons, strings and args, as roslaunch's eval", "[core][config]") {
  const char* text =
      "args: {n: 22, model: idm, on: true, circ: 260}\n"
      "plugins:\n"
      "  - plugin: counter\n"
      "    robot: a\n"
      "    params:\n"
      "      start: $(eval n - 1)\n"
      "      rate: \"$(eval circ / (2 * pi) > 41 ? 7 : 3)\"\n"
      "      label: '$(eval model == \"idm\" && on) $(eval floor(7 / 2)) $(eval mod(-1, 22)) $(eval $(arg n) * 2)'\n";
  Scenario s = load(text);
  CHECK(s.instances[0].params.at("start").i == 21);
  CHECK(s.instances[0].rate.num == 7000000);
  CHECK(s.instances[0].params.at("label").s == "true 3 21 44");
  Scenario o = load(text, {{"model", "ovm"}, {"n", "5"}});
  CHECK(o.instances[0].params.at("start").i == 4);
  CHECK(o.instances[0].params.at("label").s == "false 3 21 10");
  // an expression's parser is kept by its text and the values of the args it names: another
  // value of one it names is another result, another value of one it does not name is not
  Scenario c = load(text, {{"circ", "100"}});
  CHECK(c.instances[0].rate.num == 3000000);
  CHECK(c.instances[0].params.at("start").i == 21);
  CHECK(load(text, {{"circ", "300"}}).instances[0].rate.num == 7000000);
  // a bad expression names its line and column and muparserx's reason
  CHECK_THAT(errorOf("plugins:\n  - {plugin: counter, robot: a, params: {start: $(eval nope + 1)}}\n"),
             Catch::Contains("s.yaml:2:49") && Catch::Contains("$(eval nope + 1)") &&
                 Catch::Contains("Undefined token \"nope\""));
  CHECK_THAT(errorOf("plugins:\n  - {plugin: counter, robot: a, params: {label: $(eval (1 + 2}}\n"),
             Catch::Contains("unclosed '$('"));
}

TEST_CASE("repeat: N copies of a vehicle or plugin entry, $(index) in each, errors at the original's line",
          "[core][config]") {
  const char* text =
      "args: {n: 4}\n"
      "vehicles:\n"
      "  - {robot: lead, X: 0}\n"
      "  - repeat: $(eval n - 1)\n"
      "    robot: car$(index)\n"
      "    X: $(eval -10 * (index + 1))\n"
      "plugins:\n"
      "  - plugin: physics_bullet\n"
      "    params: {world: empty}\n"
      "  - repeat: 2\n"
      "    plugin: counter\n"
      "    robot: c$(index)\n"
      "    params: {start: $(eval 100 * index)}\n";
  Scenario s = load(text);
  REQUIRE(s.vehicles.size() == 4);
  CHECK(s.vehicles[0].robot == "lead");
  CHECK(s.vehicles[3].robot == "car2");
  CHECK(s.vehicles[3].params.at("X").d == -30);
  std::vector<std::string> counters;
  for (auto& in : s.instances)
    if (in.manifest->name == "counter") counters.push_back(in.robot + "=" + std::to_string(in.params.at("start").i));
  CHECK(counters == std::vector<std::string>{"c0=0", "c1=100"});
  CHECK(load(text, {{"n", "1"}}).vehicles.size() == 1);  // repeat: 0 makes none
  // a field of a copy that is wrong names the line it has in the file
  CHECK_THAT(errorOf("vehicles:\n  - repeat: 2\n    robot: car$(index)\n    X: '$(eval index == 1 ? \"far\" : 0)'\n"
                     "plugins:\n  - {plugin: physics_bullet}\n"),
             Catch::Contains("s.yaml:4:") && Catch::Contains("far"));
  CHECK_THAT(errorOf("vehicles:\n  - repeat: 2\n    robot: car\n"
                     "plugins:\n  - {plugin: physics_bullet}\n"),
             Catch::Contains("s.yaml:3:") && Catch::Contains("duplicate robot name 'car'"));
  // an entry between others, in flow style, and in a flow list (each copy keeps its place)
  CHECK_THAT(errorOf("vehicles:\n  - repeat: 2\n    robot: a$(index)\n    X: $(eval 10 * index)\n"
                     "  - {repeat: 2, robot: b$(index), X: '$(eval index == 1 ? \"far\" : 30)'}\n"
                     "  - {robot: c, X: 50}\nplugins:\n  - {plugin: physics_bullet}\n"),
             Catch::Contains("s.yaml:5:38:") && Catch::Contains("far"));
  Scenario mixed = load(
      "vehicles: [{repeat: 2, robot: 'a$(index)', X: '$(eval 10 * index)'}, {robot: c, X: 50}]\n"
      "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n");
  REQUIRE(mixed.vehicles.size() == 3);
  CHECK(mixed.vehicles[1].robot == "a1");
  CHECK(mixed.vehicles[1].params.at("X").d == 10);
  CHECK(mixed.vehicles[2].robot == "c");
  CHECK_THAT(errorOf("vehicles:\n  - repeat: lots\n    robot: car$(index)\nplugins:\n  - {plugin: physics_bullet}\n"),
             Catch::Contains("s.yaml:2:") && Catch::Contains("repeat: expected a count"));
  CHECK_THAT(errorOf("vehicles:\n  - {robot: car$(index)}\nplugins:\n  - {plugin: physics_bullet}\n"),
             Catch::Contains("$(index) is only known inside a repeat: entry"));
}

TEST_CASE("Scenario keys: an includer's entry changes the included one in place, --record adds one of its own",
          "[core][config]") {
  PluginPath p;
  auto d = tempDir("keyed");
  writeFile(d / "inner.yaml",
            "vehicles:\n  - {robot: car}\nplugins:\n  - plugin: physics_bullet\n  - {plugin: counter, robot: c}\n"
            "metrics: {file: inner.json, warmup: 5}\nrecord: {file: inner.bag}\n");
  writeFile(d / "outer.yaml", "include: [{file: inner.yaml}]\nmetrics: {figure: outer.png}\n");
  ScenarioOptions o;
  o.entries["record"] = {{"file", (d / "all.bag").string()}};
  Scenario s = loadScenario((d / "outer.yaml").string(), o);
  std::vector<std::string> names;
  for (auto& in : s.instances) names.push_back(in.name);
  // the included order (keyed entries come before plugins:), the command line's recorder last
  CHECK(names == std::vector<std::string>{"metrics", "record", "physics_bullet", "c.counter", "cli.record"});
  auto& m = s.instances[0];
  CHECK(m.params.at("warmup").d == 5);  // the included value stays
  CHECK(m.params.at("file").s == (d / "inner.json").string());
  CHECK(m.params.at("figure").s == (d / "outer.png").string());  // the includer's, relative to its file
  CHECK(m.origin.find("outer.yaml") != std::string::npos);
  CHECK(s.instances[1].params.at("file").s == (d / "inner.bag").string());
  CHECK(s.instances[4].params.at("file").s == (d / "all.bag").string());
}
