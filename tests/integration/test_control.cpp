// /catsim/control: pause, resume, single steps and the real-time factor of a running host,
// driven from another process with catsim-topic pub (what the viewer's buttons send).
#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <thread>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

/// an isolated host of one counter at 10 ms, running at real time, once its /clock is seen
struct Isolated {
  Child host;
  std::string pid;
  explicit Isolated(const std::string& tag)
      : host(
            [&] {
              ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR, 1);
              auto d = tempDir(tag);
              writeFile(d / "s.yaml", "step: 0.01\nplugins:\n  - {plugin: counter, robot: a}\n");
              return std::vector<std::string>{bin("catsim-host"), "--isolated", (d / "s.yaml").string(), "--rtf", "1",
                                              "--duration",       "120"};
            }(),
            tempDir(tag + "_host")),
        pid(std::to_string(host.pid())) {}
  bool started() {
    return eventually([&] { return simTime() > 0; }, std::chrono::seconds(20));
  }
  Result topic(std::vector<std::string> args) {
    std::vector<std::string> argv{bin("catsim-topic"), "--host", pid};
    argv.insert(argv.end(), args.begin(), args.end());
    return run(argv, std::chrono::seconds(20));
  }
  /// the host's sim time now, from /clock
  double simTime() {
    Result r = topic({"echo", "/clock", "-n", "1", "--csv"});
    std::stringstream ss(r.out);
    std::string header, row;
    std::getline(ss, header);
    std::getline(ss, row);
    return row.empty() ? -1 : std::stod(row);
  }
  Result send(const std::string& yaml) { return topic({"pub", "/catsim/control", "catsim_msgs/Control", yaml}); }
};

}  // namespace

TEST_CASE("control: /catsim/control pauses, resumes, single-steps and changes the rtf of a running host",
          "[integration][control]") {
  Isolated h("control");
  REQUIRE(h.started());

  // pause: sim time stops
  REQUIRE(h.send("{command: 1}").code == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  double paused = h.simTime();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  CHECK(h.simTime() == Approx(paused));

  // step 5: exactly five ticks of 10 ms, then paused again
  REQUIRE(h.send("{command: 3, steps: 5}").code == 0);
  REQUIRE(eventually([&] { return h.simTime() > paused + 0.001; }, std::chrono::seconds(10)));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(h.simTime() == Approx(paused + 0.05).epsilon(0).margin(1e-6));

  // resume at 5x real time: sim time advances about five times faster than the wall clock
  REQUIRE(h.send("{command: 4, rtf: 5}").code == 0);
  REQUIRE(h.send("{command: 2}").code == 0);
  double a = h.simTime();
  auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  double b = h.simTime();
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO("sim " << a << " -> " << b << " in " << wall << " s of wall time");
  CHECK((b - a) / wall > 3.0);
  CHECK((b - a) / wall < 6.0);

  h.host.signal(SIGINT);
  Result r = h.host.wait(std::chrono::seconds(20));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("[info] paused at ") && Catch::Contains("(/catsim/control)") &&
                        Catch::Contains("[info] resumed at ") && Catch::Contains("[info] real-time factor 5"));
}

TEST_CASE("control: a paused host still stops at once on a signal", "[integration][control]") {
  Isolated h("control_stop");
  REQUIRE(h.started());
  REQUIRE(h.send("{command: 1}").code == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto t0 = std::chrono::steady_clock::now();
  h.host.signal(SIGTERM);
  Result r = h.host.wait(std::chrono::seconds(20));
  CHECK(r.code == 0);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3));
}

TEST_CASE(
    "control: fields out of their command-line range are one warning each and ignored, and at the slowest rtf "
    "the host still takes commands and stops within 1 s",
    "[integration][control]") {
  Isolated h("control_range");
  REQUIRE(h.started());
  // rtf 1e-6 and 1e-9 (the freeze), steps 0 and beyond 1e9, a command that does not exist
  for (const char* bad :
       {"{command: 4, rtf: 1e-6}", "{command: 4, rtf: 1e-9}", "{command: 4, rtf: 2e6}", "{command: 4, rtf: -1}",
        "{command: 3, steps: 0}", "{command: 3, steps: 4000000000}", "{command: 9}"})
    REQUIRE(h.send(bad).code == 0);
  // the host goes on at real time: later commands work
  double a = h.simTime();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(h.simTime() > a + 0.2);
  // the slowest rtf a command may ask (one 10 ms tick every 10 s): still a pause, a resume
  // at another rtf, and a signal are taken at once
  REQUIRE(h.send("{command: 4, rtf: 0.001}").code == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE(h.send("{command: 1}").code == 0);
  REQUIRE(h.send("{command: 4, rtf: 1}").code == 0);
  REQUIRE(h.send("{command: 2}").code == 0);
  double b = h.simTime();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  CHECK(h.simTime() > b + 0.3);  // back at real time
  REQUIRE(h.send("{command: 4, rtf: 0.001}").code == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto t0 = std::chrono::steady_clock::now();
  h.host.signal(SIGTERM);
  Result r = h.host.wait(std::chrono::seconds(20));
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(took < 1.0);
  std::vector<std::string> warnings;
  for (auto& l : r.errLines())
    if (l.find("warning: /catsim/control:") != std::string::npos) warnings.push_back(l);
  REQUIRE(warnings.size() == 7);
  CHECK_THAT(warnings[0],
             Catch::Contains("rtf needs 0 (as fast as possible) or a factor from 0.001 to 1e6, got 1e-06") &&
                 Catch::EndsWith("; ignored"));
  CHECK_THAT(warnings[4], Catch::Contains("step needs steps from 1 to 1000000000, got 0"));
  CHECK_THAT(warnings[6], Catch::Contains("unknown command 9"));
}
