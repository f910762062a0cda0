// The experiments of configs/ as a researcher runs them, against bare Bullet stepping the
// same cars in the same run (the floor: what physics alone costs):
//   - the paper's experiment (configs/paper_velocity_control.yaml, 302.8 s of profile) at a
//     10 ms step as the one command runs it (recording every tick, CSVs and figure after),
//     at 10 ms without recording, and at 1 ms; targets 1000x and 150x real time;
//   - the ring road (configs/ring_road.yaml), 22 cars each on its front laser, at 1 ms;
//   - the README's one command (catsim-host configs/default.yaml) whole against whole: with
//     the bag, CSVs and figure (outputs:=all) against the run with its bag alone
//     (outputs:=bag) and with nothing written (outputs:=none); target: all <= 1.5x bag.
//   build/bin/bench_paper [--quick]
#include "../support/process.hpp"
#include "host/host.hpp"
#include "sim.hpp"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

using namespace catsim;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Timed {
  double sim_s, run_s, after_s;  // sim time; wall time of the run; of the shutdown (files)
};

Timed hosted(const std::string& config, std::map<std::string, std::string> args, bool record,
             std::optional<double> sim_limit) {
  core::ScenarioOptions so;
  so.overrides = std::move(args);
  core::Scenario sc = core::loadScenario(std::string(CATSIM_SOURCE_DIR) + "/configs/" + config, so);
  if (!record)
    std::erase_if(sc.instances, [](const core::InstanceSpec& in) {
      return in.manifest->name == "bag_recorder" || in.manifest->name == "plotter" ||
             in.manifest->name == "traffic_metrics";
    });
  double step = static_cast<double>(sc.step_ns) * 1e-9;
  core::HostOptions opt;
  opt.quiet = true;
  core::Host h(std::move(sc), opt);
  h.setup();
  std::optional<uint64_t> ticks;
  if (sim_limit) ticks = static_cast<uint64_t>(std::llround(*sim_limit / step));
  auto t0 = Clock::now();
  h.run(ticks);
  double run_s = seconds(t0);
  double sim_s = static_cast<double>(h.simTimeNs()) * 1e-9;
  auto t1 = Clock::now();
  h.shutdown();
  return {sim_s, run_s, seconds(t1)};
}

/// the same cars stepped by Bullet alone, driving at `speed`
double bare(int cars, bool ring, double step, double sim_s) {
  physics::WorldDesc w;
  w.name = ring ? "ring" : "empty";
  if (ring) w.ring_circumference = 260;
  auto owned = physics::makeBulletSim(w);
  physics::Sim& sim = *owned;
  double r = 260 / (2 * M_PI);
  for (int i = 0; i < cars; ++i) {
    double th = 2 * M_PI * i / cars;
    int c = ring
                ? sim.addCar("car" + std::to_string(i), {r * std::cos(th), r * std::sin(th), 0, 0, 0, th + M_PI / 2}, 3)
                : sim.addCar("car" + std::to_string(i), {30.0 * i, 0, 0, 0, 0, 0}, 3);
    sim.command(c, 3, ring ? std::atan(2.6 / r) : 0.0);
  }
  auto steps = static_cast<uint64_t>(std::llround(sim_s / step));
  auto t0 = Clock::now();
  for (uint64_t k = 0; k < steps; ++k) sim.step(step);
  return sim_s / seconds(t0);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  fs::path out = fs::temp_directory_path() / ("bench_paper_" + std::to_string(::getpid()));
  std::map<std::string, std::string> base{{"out", out.string()}};
  std::optional<double> paper_limit;  // the whole profile; --quick: its first 30 s
  if (quick) paper_limit = 30.0;

  std::printf("the paper's experiment, real-time factor (higher is better); ratios from this run\n");
  std::printf("%-34s %9s %9s %10s %8s %12s %10s\n", "", "sim s", "wall s", "catsim", "target", "bare Bullet",
              "catsim/bare");
  struct Case {
    const char* label;
    const char* step;
    bool record;
    double target;
  };
  const Case cases[] = {{"10 ms, recorded, CSVs, figure", "0.01", true, 1000},
                        {"10 ms, no recording", "0.01", false, 1000},
                        {"1 ms, no recording", "0.001", false, 150}};
  for (auto& c : cases) {
    std::map<std::string, std::string> a = base;
    a["step"] = c.step;
    Timed t = hosted("paper_velocity_control.yaml", a, c.record, paper_limit);
    double rtf = t.sim_s / t.run_s;
    double b = bare(2, false, std::stod(c.step), std::min(t.sim_s, 60.0));
    std::printf("%-34s %9.1f %9.3f %9.0fx %7.0fx %11.0fx %10.2f\n", c.label, t.sim_s, t.run_s, rtf, c.target, b,
                rtf / b);
    if (c.record) std::printf("%-34s %9s %9.3f   (the bag's CSVs and the figure, after the run)\n", "", "", t.after_s);
  }

  double ring_s = quick ? 2.0 : 20.0;
  std::map<std::string, std::string> ring = base;
  ring["sensing"] = "laser";
  ring["step"] = "0.001";
  Timed t = hosted("ring_road.yaml", ring, false, ring_s);
  double rtf = t.sim_s / t.run_s, b = bare(22, true, 0.001, ring_s);
  std::printf("\nring road, 22 cars each on its front laser (30 Hz) and distance estimator, IDM, 1 ms step:\n");
  std::printf("  %.1f s of sim time in %.2f s: %.1fx real time; bare Bullet %.1fx; catsim/bare %.2f\n", t.sim_s,
              t.run_s, rtf, b, rtf / b);
  ring["sensing"] = "ground_truth";
  Timed g = hosted("ring_road.yaml", ring, false, ring_s);
  std::printf("  the same with gaps from /world/state (gap_truth): %.1fx real time\n", g.sim_s / g.run_s);

  // the one command, whole against whole (a process each, as a user runs it; best of 3)
  std::printf("\nthe README's command, catsim-host configs/default.yaml --no-broker, whole command (best of %d):\n",
              quick ? 1 : 3);
  std::map<std::string, double> whole;
  double loop_s = 1e9;  // the run itself in the outputs:=all command: its --stats wall time
  for (const char* o : {"all", "bag", "none"}) {
    double best = 1e9;
    for (int k = 0; k < (quick ? 1 : 3); ++k) {
      std::vector<std::string> argv{test::bin("catsim-host"),
                                    std::string(CATSIM_SOURCE_DIR) + "/configs/default.yaml",
                                    "--no-broker",
                                    "--quiet",
                                    "--stats",
                                    "out:=" + (out / "cmd").string(),
                                    std::string("outputs:=") + o};
      if (quick) argv.insert(argv.end(), {"--duration", "30"});
      auto t0 = Clock::now();
      test::Result r = test::run(argv, std::chrono::seconds(120));
      double s = seconds(t0);
      if (r.code != 0) {
        std::printf("  outputs:=%s failed: %s\n", o, r.err.c_str());
        return 1;
      }
      best = std::min(best, s);
      std::smatch m;
      std::string text = r.out + r.err;
      if (std::string(o) == "all" && std::regex_search(text, m, std::regex(R"(in ([0-9.]+) s wall)")))
        loop_s = std::min(loop_s, std::stod(m[1]));
    }
    whole[o] = best;
  }
  std::printf("  outputs:=all (bag, 9 CSVs, figure) %.3f s; outputs:=bag %.3f s; outputs:=none %.3f s\n", whole["all"],
              whole["bag"], whole["none"]);
  std::printf("  all / bag %.2f (target <= 1.5); all / none %.2f; all / its own run loop (%.3f s, --stats) %.2f\n",
              whole["all"] / whole["bag"], whole["all"] / whole["none"], loop_s, whole["all"] / loop_s);
  fs::remove_all(out);
  return 0;
}
