// velinjector through the SDK's fixture: real CSV files, the real plugin, its real topic.
#include "../../support/process.hpp"

#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <vector>

namespace gm = catsim::msg::geometry_msgs;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using namespace catsim::test;
using Params = std::map<std::string, std::string>;

namespace {

struct Sent {
  int64_t t_ms;
  double v, steer;
  bool operator==(const Sent&) const = default;
};

std::ostream& operator<<(std::ostream& o, const Sent& s) {
  return o << "{" << s.t_ms << " ms, " << s.v << ", " << s.steer << "}";
}

FixtureOptions injector(Params p) {
  FixtureOptions o;
  o.robot = "leader";
  o.params = std::move(p);
  o.step = 0.01;
  return o;
}

/// runs `seconds` and returns every command the injector sent, at its sim time
std::vector<Sent> sent(PluginFixture& fx, catsim::sdk::Subscriber<gm::Twist>& cmd, double seconds) {
  fx.run(seconds);
  std::vector<Sent> out;
  while (auto m = cmd.take()) out.push_back({m.info().sim_time_ns / 1000000, m->linear.x, m->angular.z});
  return out;
}

/// four rows at 10.0, 10.1, 10.25, 10.5 s (the profile's clock starts at its first row)
std::string profile() {
  auto d = tempDir("velinjector");
  writeFile(d / "p.csv", "Time,speed,note\n10.0,1.0,a\n10.1,2.0,b\n10.25,3.0,c\n10.5,4.0,d\n");
  return (d / "p.csv").string();
}

}  // namespace

TEST_CASE("velinjector: every row at its sim time, the last one too, then held", "[plugins][velinjector]") {
  PluginFixture fx("velinjector", injector({{"csvfile", profile()}, {"str_angle", "0.1"}, {"updateRate", "1"}}));
  auto cmd = fx.output<gm::Twist>("/leader/cmd_vel");
  auto s = sent(fx, cmd, 1.6);
  // the rows, then (updateRate 1 Hz) the held last row again one second after it was sent
  // (the first tick is at 10 ms: row 0, due at 0, goes then)
  std::vector<Sent> expect{{10, 1, 0.1}, {100, 2, 0.1}, {250, 3, 0.1}, {500, 4, 0.1}, {1500, 4, 0.1}};
  CHECK(s == expect);
}

TEST_CASE("velinjector: at_end stop sends 0 m/s after the last row", "[plugins][velinjector]") {
  PluginFixture fx("velinjector", injector({{"csvfile", profile()}, {"at_end", "stop"}, {"updateRate", "1"}}));
  auto cmd = fx.output<gm::Twist>("/leader/cmd_vel");
  auto s = sent(fx, cmd, 2.6);
  std::vector<Sent> expect{{10, 1, 0}, {100, 2, 0}, {250, 3, 0}, {500, 4, 0}, {1500, 0, 0}, {2500, 0, 0}};
  CHECK(s == expect);
}

TEST_CASE("velinjector: at_end loop starts again one row interval after the last row", "[plugins][velinjector]") {
  PluginFixture fx("velinjector", injector({{"csvfile", profile()}, {"at_end", "loop"}, {"updateRate", "1"}}));
  auto cmd = fx.output<gm::Twist>("/leader/cmd_vel");
  auto s = sent(fx, cmd, 1.3);
  // a cycle is 0.5 s + the last interval (0.25 s) = 0.75 s
  std::vector<Sent> expect{{10, 1, 0},  {100, 2, 0}, {250, 3, 0},  {500, 4, 0},
                           {750, 1, 0}, {850, 2, 0}, {1000, 3, 0}, {1250, 4, 0}};
  CHECK(s == expect);
}

TEST_CASE("velinjector: 0 m/s before start_time, the profile's clock starting there", "[plugins][velinjector]") {
  PluginFixture fx("velinjector", injector({{"csvfile", profile()}, {"start_time", "0.3"}, {"updateRate", "5"}}));
  auto cmd = fx.output<gm::Twist>("/leader/cmd_vel");
  auto s = sent(fx, cmd, 0.45);
  std::vector<Sent> expect{{10, 0, 0}, {210, 0, 0}, {300, 1, 0}, {400, 2, 0}};
  CHECK(s == expect);
}

TEST_CASE("velinjector: a sine and a chirp, sampled at updateRate", "[plugins][velinjector]") {
  {
    PluginFixture sine("velinjector", injector({{"profile", "sine"},
                                                {"mean", "5"},
                                                {"amplitude", "2"},
                                                {"frequency", "0.5"},
                                                {"updateRate", "10"},
                                                {"length", "10"}}));
    auto cmd = sine.output<gm::Twist>("/leader/cmd_vel");
    auto s = sent(sine, cmd, 2.0);
    REQUIRE(s.size() == 20);  // at 10 ms, then every 100 ms
    for (auto& x : s) {
      double t = static_cast<double>(x.t_ms) / 1000;
      CHECK(x.v == Approx(5 + 2 * std::sin(2 * M_PI * 0.5 * t)).epsilon(0).margin(1e-9));
    }
  }  // one host per process at a time
  PluginFixture chirp("velinjector", injector({{"profile", "chirp"},
                                               {"mean", "5"},
                                               {"amplitude", "1"},
                                               {"frequency", "0.1"},
                                               {"frequency_end", "1.1"},
                                               {"updateRate", "10"},
                                               {"length", "4"},
                                               {"at_end", "stop"}}));
  auto c = chirp.output<gm::Twist>("/leader/cmd_vel");
  auto cs = sent(chirp, c, 5.0);
  for (auto& x : cs) {
    double t = static_cast<double>(x.t_ms) / 1000;
    double expect = t < 4 ? 5 + std::sin(2 * M_PI * (0.1 * t + (1.1 - 0.1) * t * t / (2 * 4))) : 0.0;
    INFO("t " << t);
    CHECK(x.v == Approx(expect).epsilon(0).margin(1e-9));
  }
}

TEST_CASE("velinjector: a bad CSV is one line naming the file, line and column", "[plugins][velinjector]") {
  auto d = tempDir("badcsv");
  auto error = [&](const std::string& text, Params extra = {}) {
    writeFile(d / "bad.csv", text);
    Params p{{"csvfile", (d / "bad.csv").string()}};
    for (auto& [k, v] : extra) p[k] = v;
    try {
      PluginFixture fx("velinjector", injector(p));
    } catch (const catsim::Error& e) {
      std::string w = e.what();
      CHECK(w.find('\n') == std::string::npos);
      return w;
    }
    FAIL("accepted: " << text);
    return std::string();
  };
  std::string f = (d / "bad.csv").string();
  // every refusal names file:line:column of the first byte at fault
  CHECK_THAT(error("Time,vel\n0,1\n"),
             Catch::Contains(f + ":1:1: no column 'speed' (vel_col)") && Catch::Contains("the header has: Time, vel"));
  CHECK_THAT(error("Time,speed\n0,1\n1,\n"), Catch::Contains(f + ":3:3: speed: the cell is empty"));
  CHECK_THAT(error("Time,speed\n0,1\n1,fast\n"), Catch::Contains(f + ":3:3: speed: 'fast' is not a decimal number"));
  CHECK_THAT(error("Time,speed\n0,1\n2,1\n1.5,2\n"),
             Catch::Contains(f + ":4:1: Time: time 1.5 does not increase (the row before says 2)"));
  CHECK_THAT(error(""), Catch::Contains(f + ":1:1: the file is empty"));
  CHECK_THAT(error("Time,speed\n"), Catch::Contains(f + ":1:1: a header and no rows"));
  // what a strict reader refuses that a lenient one lets through
  CHECK_THAT(error("Time,speed,Time\n0,1,2\n"),
             Catch::Contains(f + ":1:12: the column name 'Time' appears twice (first at column 1)"));
  CHECK_THAT(error("Time,speed\n0,1\n\n1,2\n"), Catch::Contains(f + ":3:1: an empty line"));
  CHECK_THAT(error("Time,speed\n0,1\n1,2,3\n"), Catch::Contains(f + ":3:5: a row of 3 cells; the header has 2"));
  CHECK_THAT(error("Time,speed\n0,1\n1,0x1p-3\n"),
             Catch::Contains(f + ":3:3: speed: '0x1p-3' is not a decimal number"));
  CHECK_THAT(error("Time,speed\n0,1\n1, 2\n"), Catch::Contains(f + ":3:3: speed: ' 2' is not a decimal number"));
  CHECK_THAT(error("Time, speed\n0,1\n"),
             Catch::Contains(f + ":1:6: the column name ' speed' has spaces around it (write 'speed')"));
  CHECK_THAT(error("Time,speed\n-1,1\n0,2\n"), Catch::Contains(f + ":2:1: Time: the first time -1 s is negative"));
  CHECK_THAT(error("Time,speed\n0,1\n2e9,2\n"), Catch::Contains(f + ":3:1: Time: time 2e9 s is beyond the 1e9 s"));
  CHECK_THAT(error("Time,speed\n5,1\n6,2\n", {{"time_base", "absolute"}, {"start_time", "10"}}),
             Catch::Contains("time_base absolute: the first time 5.0 s is below start_time (10.0 s)"));
  CHECK_THAT(error("Time;speed\n0;1\n"),
             Catch::Contains(f + ":1:5: the header is one column holding ';': cells are separated by commas"));
  CHECK_THAT(error(std::string("\xff\xfeT\0i\0m\0e\0", 10)), Catch::Contains(f + ":1:1: the file is UTF-16 text"));
  CHECK_THAT(error("Time,speed\n0,1\n1,caf\xe9\n"), Catch::Contains(f + ":3:6: byte 0xE9 is not UTF-8"));
  CHECK_THAT(error("Time,speed\n0,1\n1,\"2\n2,3\n"), Catch::Contains(f + ":3:3: this quote is never closed"));
  CHECK_THAT(error("Time,speed\n0,1\n1,2\"x\n"), Catch::Contains(f + ":3:4: a quote inside a cell that is not quoted"));
  // a quoted cell that holds a line break is one cell (and the next row's line is right)
  CHECK_THAT(error("Time,speed,note\n0,1,\"a\nb\"\n1,x,c\n"), Catch::Contains(f + ":4:3: speed: 'x'"));
  CHECK_THAT(error("t,v\n0,1\n1,2\n", {{"time_col", "t"}, {"vel_col", "v"}, {"at_end", "drift"}}),
             Catch::Contains("at_end"));
  CHECK_THAT(error("Time,speed\n0,1\n", {{"csvfile", (d / "missing.csv").string()}}), Catch::Contains("missing.csv"));
}
