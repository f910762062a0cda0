// Host start to first tick for the default scenario and for a ring of 1000 cars (the
// broker starts beside configuration and the first tick does not wait for it), vs the
// broker's own start with pools sized from manifests and with iceoryx's default memory
// configuration (the "200 MiB grab"), measured in one run.
//   build/bin/bench_startup [runs]
#include "bus/bus.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace catsim::core;
using Clock = std::chrono::steady_clock;
extern char** environ;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  int runs = argc > 1 ? std::stoi(argv[1]) : 7;
  std::string host = std::string(CATSIM_BIN_DIR) + "/catsim-host";
  std::string scenario = std::string(CATSIM_SOURCE_DIR) + "/configs/default.yaml";
  std::string ring = std::string(CATSIM_SOURCE_DIR) + "/configs/ring_road.yaml";
  std::vector<double> first_tick, whole, sized, deflt, ring_first;
  int ring_runs = std::max(1, runs / 3);
  // the runs' outputs (bags, figures) and stdout go to a folder of this process's, removed at its end
  char tmpl[] = "/tmp/bench_startup_XXXXXX";
  if (!::mkdtemp(tmpl)) {
    std::perror("bench_startup: mkdtemp");
    return 1;
  }
  const std::string dir = tmpl;
  struct Remove {
    std::string d;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  } remove_dir{dir};
  for (int i = 0; i < runs + ring_runs; ++i) {
    // the real host, as a user starts it: process start to the end of tick 1, and to exit;
    // then a ring of 1000 cars
    bool big = i >= runs;
    std::string out = dir + "/stdout.txt";
    std::string outdir = "out:=" + dir + "/out";
    std::vector<std::string> args{host, scenario, outdir, "--duration", "0.01", "--stats", "--quiet"};
    if (big)
      args = {host,   ring,      "n_vehicles:=1000", "circumference:=11818", "warmup:=0", outdir, "--duration",
              "0.01", "--stats", "--quiet"};
    std::vector<char*> a;
    for (auto& s : args) a.push_back(s.data());
    a.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    auto t0 = Clock::now();
    pid_t pid;
    posix_spawn(&pid, host.c_str(), &fa, nullptr, a.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    int st;
    ::waitpid(pid, &st, 0);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
      std::fprintf(stderr, "bench_startup: %s failed (status %d)\n", args[1].c_str(), st);
      return 1;
    }
    whole.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    std::ifstream f(out);
    std::stringstream ss;
    ss << f.rdbuf();
    std::smatch m;
    std::string text = ss.str();
    if (std::regex_search(text, m, std::regex("start to first tick ([0-9.]+) s")))
      (big ? ring_first : first_tick).push_back(std::stod(m[1]));
    std::remove(out.c_str());
    if (big) {
      whole.pop_back();
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));

    // the broker alone: pools sized like the default scenario's, vs iceoryx's defaults
    PoolPlan small = planPools({{48, 0, 8}, {24, 1, 8}, {65536, 1, 0}});
    auto t1 = Clock::now();
    { auto b = Bus::embedded(small, "bench_startup_small"); }
    sized.push_back(std::chrono::duration<double>(Clock::now() - t1).count());
    PoolPlan iox_default;
    iox_default.pools = {{128, 10000},     {1024, 5000},      {1024 * 16, 1000},    {1024 * 128, 200},
                         {1024 * 512, 50}, {1024 * 1024, 30}, {1024 * 1024 * 4, 10}};
    auto t2 = Clock::now();
    { auto b = Bus::embedded(iox_default, "bench_startup_default"); }
    deflt.push_back(std::chrono::duration<double>(Clock::now() - t2).count());
  }
  double ft = first_tick.empty() ? -1 : median(first_tick);
  std::printf("host start, median of the runs (seconds)\n");
  std::printf("  catsim-host configs/default.yaml: start to first tick %.3f s (target < 0.1), whole run %.3f s\n", ft,
              median(whole));
  std::printf("  catsim-host ring_road.yaml, 1000 cars: start to first tick %.3f s\n",
              ring_first.empty() ? -1 : median(ring_first));
  std::printf("  broker start+stop, pools sized from manifests: %.3f s\n", median(sized));
  std::printf("  broker start+stop, iceoryx default pools:      %.3f s\n", median(deflt));
  std::printf("  ratio default/sized broker start: %.1fx\n", median(deflt) / median(sized));
  return 0;
}
