// Scheduler cost per plugin call: 100 no-op plugins in the real host vs a
// bare loop over the same entry points, one run.
//   build/bin/bench_scheduler [ticks]
#include "host/host.hpp"

#include <catsim/abi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

using namespace catsim::core;
using Clock = std::chrono::steady_clock;

static double runTicks(const std::string& file, uint64_t ticks, size_t* calls) {
  Scenario sc = loadScenario(file, {});
  HostOptions opt;
  opt.quiet = true;
  Host h(std::move(sc), opt);
  h.setup();
  h.run(100);  // warm up
  auto t0 = Clock::now();
  h.run(ticks);
  double s = std::chrono::duration<double>(Clock::now() - t0).count();
  *calls = h.scenario().instances.size();
  return s;
}

int main(int argc, char** argv) {
  uint64_t ticks = argc > 1 ? std::stoull(argv[1]) : 20000;
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR, 1);
  std::string dir = "/tmp/bench_sched_" + std::to_string(::getpid());
  std::string with = dir + "_100.yaml", without = dir + "_0.yaml";
  {
    std::ofstream f(with);
    f << "step: 0.001\nplugins:\n";
    for (int i = 0; i < 100; ++i) f << "  - {plugin: noop, name: n" << i << "}\n";
    std::ofstream g(without);
    g << "step: 0.001\n";
  }
  size_t unused;
  double empty = runTicks(without, ticks, &unused);
  double full = runTicks(with, ticks, &unused);
  double per_call = (full - empty) / (static_cast<double>(ticks) * 100) * 1e9;

  // baseline: the same hook through the C ABI table, in a bare loop
  Scenario sc = loadScenario(with, {});
  LoadedPlugin lp = loadPlugin(sc.instances[0].manifest);
  catsim_step_info_t info{0, 1000000, 0, 0};
  char err[64];
  // a real instance: the no-op class never calls back into the host
  void* self = lp.api->create(nullptr, nullptr, err, sizeof err);
  auto t0 = Clock::now();
  for (uint64_t t = 0; t < ticks; ++t) {
    info.sim_time_ns += 1000000;
    for (int i = 0; i < 100; ++i) lp.api->pre_step(self, &info, err, sizeof err);
  }
  double bare = std::chrono::duration<double>(Clock::now() - t0).count() / (static_cast<double>(ticks) * 100) * 1e9;
  lp.api->destroy(self);
  std::printf("scheduler, 100 no-op plugins x %llu ticks\n", static_cast<unsigned long long>(ticks));
  std::printf("  host tick without plugins: %.0f ns (publishes /clock)\n", empty / static_cast<double>(ticks) * 1e9);
  std::printf("  per plugin call in the host: %.1f ns (target < 100)\n", per_call);
  std::printf("  per call, bare loop over the C ABI: %.1f ns\n", bare);
  std::printf("  ratio host/bare: %.2fx\n", per_call / bare);
  std::remove(with.c_str());
  std::remove(without.c_str());
  return 0;
}
