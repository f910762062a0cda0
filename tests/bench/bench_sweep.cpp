// Many runs: the fixed cost of one run (catsim-host start, one tick, stop) plain and
// --isolated, and runs per minute of a short scenario through catsim-sweep with --jobs 1
// and --jobs 2, in one run of this program.
//   build/bin/bench_sweep [--quick]
#include "../support/process.hpp"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double timed(const std::vector<std::string>& argv) {
  auto t0 = Clock::now();
  auto r = catsim::test::run(argv, std::chrono::minutes(30));
  if (r.code != 0) {
    std::fprintf(stderr, "bench_sweep: failed: %s: %s\n", argv[0].c_str(), r.err.c_str());
    std::exit(1);
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  fs::path d = fs::temp_directory_path() / ("bench_sweep_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::string bin = CATSIM_BIN_DIR;
  {
    std::ofstream f(d / "tick.yaml");
    f << "step: 0.01\nduration: 0.01\nvehicles:\n  - {robot: car}\n"
         "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n"
         "  - {plugin: stepvel, robot: car, params: {constVel: 2}}\n";
    std::ofstream g(d / "short.yaml");
    g << "args:\n  speed: 2.0\nstep: 0.001\nduration: 20\nvehicles:\n  - {robot: a, laser_sensor: true}\n"
         "  - {robot: b, X: 30}\nplugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n"
         "  - {plugin: stepvel, robot: a, params: {constVel: $(arg speed)}}\n";
  }
  int n = quick ? 2 : 10;
  std::vector<std::string> tick{bin + "/catsim-host", (d / "tick.yaml").string(), "--quiet"};
  double plain = 0, isolated = 0, sweep_run = 0;
  for (int i = 0; i < n; ++i) {
    plain += timed(tick);
    isolated += timed(tick + std::vector<std::string>{"--isolated"});
    sweep_run += timed(tick + std::vector<std::string>{"--isolated", "--no-broker"});
  }
  std::printf("one run of one tick, start to exit (mean of %d):\n", n);
  std::printf("  plain catsim-host     %.3f s\n  catsim-host --isolated %.3f s  (%.2f of plain; target < 0.5 s)\n",
              plain / n, isolated / n, isolated / plain);
  std::printf("  catsim-host --isolated --no-broker (a sweep's run) %.3f s  (%.2f of plain)\n", sweep_run / n,
              sweep_run / plain);

  std::string grid = quick ? "speed=[1,2]" : "speed=[1,2,3]";
  std::string seeds = quick ? "1..2" : "1..4";
  int runs = quick ? 4 : 12;
  auto sweep = [&](int jobs) {
    fs::path out = d / ("jobs" + std::to_string(jobs));
    return timed({bin + "/catsim-sweep", (d / "short.yaml").string(), "--grid", grid, "--seeds", seeds, "--jobs",
                  std::to_string(jobs), "--out", out.string()});
  };
  double one = sweep(1), two = sweep(2);
  std::printf("catsim-sweep, %d runs of 20 s (1 ms step, a laser):\n", runs);
  std::printf("  --jobs 1  %.2f s  %.1f runs/min\n  --jobs 2  %.2f s  %.1f runs/min  (%.2fx; target >= 1.8x)\n", one,
              60 * runs / one, two, 60 * runs / two, one / two);
  fs::remove_all(d);
  return 0;
}
