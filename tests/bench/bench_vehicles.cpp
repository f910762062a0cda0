// Vehicles on the ring world: catsim-host (physics_bullet plugin, lock step,
// /world/state every tick) vs the same cars stepped by a bare Bullet loop,
// at 1 ms and 10 ms steps, one run. Each car drives at 8 m/s with the
// constant steering angle that keeps it on the circle.
//   build/bin/bench_vehicles [--quick]
#include "host/host.hpp"
#include "sim.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

using namespace catsim;
using Clock = std::chrono::steady_clock;

namespace {

struct Ring {
  double circumference, radius, steer;
};
Ring ringFor(int n) {
  double c = std::max(260.0, 9.0 * n);  // about 9 m of road per car
  double r = c / (2 * M_PI);
  return {c, r, std::atan(2.60 / r)};
}

double bare(int n, double step, double sim_s) {
  Ring ring = ringFor(n);
  physics::WorldDesc w;
  w.name = "ring";
  w.ring_circumference = ring.circumference;
  auto owned = physics::makeBulletSim(w);
  physics::Sim& sim = *owned;
  for (int i = 0; i < n; ++i) {
    double th = 2 * M_PI * i / n;
    int car = sim.addCar("car" + std::to_string(i),
                         {ring.radius * std::cos(th), ring.radius * std::sin(th), 0, 0, 0, th + M_PI / 2}, 8);
    sim.command(car, 8, ring.steer);
  }
  int steps = static_cast<int>(std::llround(sim_s / step));
  auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) sim.step(step);
  return sim_s / std::chrono::duration<double>(Clock::now() - t0).count();
}

double hosted(int n, double step, double sim_s, bool topics) {
  Ring ring = ringFor(n);
  std::string file = "/tmp/bench_vehicles_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(file);
    f << "step: " << step << "\nvehicles:\n";
    for (int i = 0; i < n; ++i) {
      double th = 2 * M_PI * i / n;
      double yaw = std::remainder(th + M_PI / 2, 2 * M_PI);
      f << "  - {robot: car" << i << ", X: " << ring.radius * std::cos(th) << ", Y: " << ring.radius * std::sin(th)
        << ", yaw: " << yaw << ", speed: 8, cmd_speed: 8, cmd_steer: " << ring.steer << "}\n";
    }
    f << "plugins:\n  - {plugin: physics_bullet, params: {world: ring, circumference: " << ring.circumference
      << ", vehicle_topics: " << (topics ? "true" : "false") << "}}\n";
  }
  core::Scenario sc = core::loadScenario(file, {});
  core::HostOptions opt;
  opt.quiet = true;
  core::Host h(std::move(sc), opt);
  h.setup();
  uint64_t ticks = static_cast<uint64_t>(std::llround(sim_s / step));
  auto t0 = Clock::now();
  h.run(ticks);
  double rtf = sim_s / std::chrono::duration<double>(Clock::now() - t0).count();
  h.shutdown();
  std::remove(file.c_str());
  return rtf;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  std::printf("vehicles on the ring, real-time factor (higher is better); ratios from this run\n");
  std::printf("%6s %6s %12s %12s %14s\n", "cars", "step", "catsim-host", "bare Bullet", "catsim/bare");
  struct Case {
    int n;
    double step, sim_s;
  };
  const Case cases[] = {{1, 0.001, 20}, {22, 0.001, 5}, {100, 0.001, 2}, {1000, 0.001, 0.3},
                        {1, 0.01, 100}, {22, 0.01, 50}, {100, 0.01, 10}, {1000, 0.01, 4}};
  for (const Case& c : cases) {
    double sim_s = quick ? c.sim_s / 10 : c.sim_s;
    double b = 0, h = 0;
    for (int rep = 0; rep < (quick ? 1 : 2); ++rep) {  // best of two: the machine is shared
      b = std::max(b, bare(c.n, c.step, sim_s));
      h = std::max(h, hosted(c.n, c.step, sim_s, false));
    }
    std::printf("%6d %4.0fms %11.1fx %11.1fx %14.2f\n", c.n, c.step * 1000, h, b, h / b);
    std::fflush(stdout);
  }
  double topics = hosted(22, 0.001, quick ? 0.5 : 5, true);
  std::printf("22 cars at 1 ms with every per-vehicle topic on: %.1fx real time\n", topics);
  // every car's topics are local channels (no broker port): 1000 cars with all of them on
  // (5000 channels; the broker allows 512 publishers) against the same cars with none
  double on = 0, off = 0;
  for (int rep = 0; rep < (quick ? 1 : 2); ++rep) {
    on = std::max(on, hosted(1000, 0.01, quick ? 0.4 : 4, true));
    off = std::max(off, hosted(1000, 0.01, quick ? 0.4 : 4, false));
  }
  std::printf(
      "1000 cars at 10 ms: every per-vehicle topic on %.2fx real time, none %.2fx: ratio %.2f (target >= 0.8)\n", on,
      off, on / off);
  return 0;
}
