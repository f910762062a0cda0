// How soon a running host answers a tool: from a tool's subscribe to its first message, for
// channels the host keeps local until asked (cold: the request served, the channel offered,
// the broker's ports joined), on the 22-car ring, the 1000-car ring, and 1000 cars with
// physics only; the baseline in the same run is a second subscriber of the same channels,
// already at the broker (warm: iceoryx alone). Their difference is what asking costs.
// Targets: < 5 ms on the 22-car ring, < 50 ms on the 1000-car ring.
//   build/bin/bench_latency [--quick] [--host-bin DIR]   (DIR: another build's bin/, to compare)
#include <catsim/client/client.hpp>
#include <catsim/client/process.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace catsim;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Figures {
  double cold_ms, warm_ms, worst_ms;
  size_t samples;
};

/// the tool's side, in a process of its own (iceoryx allows one runtime a process): `n`
/// subscriptions to distinct /carK/vel channels of the running host, each until its first
/// message, cold (the host offers the channel when asked) then warm (a second subscriber of
/// a channel already at the broker: iceoryx alone); each begins at a spread-out moment of
/// the publishing period, so the wait for the next message is the same in both; prints the
/// medians and the worst cold one
int measureAsTool(int n, int cars, double period_ms) {
  std::unique_ptr<client::Session> s;
  for (auto until = Clock::now() + std::chrono::seconds(120); !s && Clock::now() < until;) {
    try {
      s = std::make_unique<client::Session>("catsim_bench_latency");
      if (s->topics(std::chrono::milliseconds(3000)).empty()) s.reset();
    } catch (const Error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  if (!s) return 1;
  const auto& twist = msg::Traits<msg::geometry_msgs::Twist>::info();
  // the first waits for the car's first message: the run is past its start
  if (!s->subscribe("/car0/vel", twist).waitFor(std::chrono::seconds(60))) return 2;
  auto first = [&](const std::string& topic, int i) {
    // a moment spread over the period (a golden-ratio sequence), then subscribe and wait
    double phase = std::fmod(0.618034 * i, 1.0);
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int64_t>(phase * period_ms * 1000)));
    auto t0 = Clock::now();
    auto sub = s->subscribe(topic, twist);
    auto m = sub.waitFor(std::chrono::seconds(10));
    double ms = m ? std::chrono::duration<double, std::milli>(Clock::now() - t0).count() : 10000.0;
    return std::make_pair(ms, std::move(sub));
  };
  std::vector<double> cold, warm;
  std::vector<client::Subscriber> held;  // the cold ones stay: their channels stay offered
  for (int i = 0; i < n; ++i) {
    auto [ms, sub] = first("/car" + std::to_string(1 + i % (cars - 1)) + "/vel", i);
    cold.push_back(ms);
    held.push_back(std::move(sub));
  }
  for (int i = 0; i < n; ++i) warm.push_back(first("/car" + std::to_string(1 + i % (cars - 1)) + "/vel", i).first);
  std::printf("%f %f %f\n", median(cold), median(warm), *std::max_element(cold.begin(), cold.end()));
  std::fflush(stdout);
  client::exit(0);
}

/// a host of `args`, and the tool's side against it
Figures measure(const std::vector<std::string>& args, int n, int cars, double period_ms) {
  client::SpawnOptions so;
  so.stdout_path = so.stderr_path = "/dev/null";
  auto host = client::Process::spawn(args, so);
  auto r = client::runCaptured(
      {client::selfProgram(), "--tool", std::to_string(n), std::to_string(cars), std::to_string(period_ms)},
      std::chrono::seconds(300));
  host.signal(SIGTERM);
  host.wait();
  Figures f{-1, -1, -1, static_cast<size_t>(n)};
  if (r.code != 0 || std::sscanf(r.out.c_str(), "%lf %lf %lf", &f.cold_ms, &f.warm_ms, &f.worst_ms) != 3)
    throw Error("the tool's side failed (exit " + std::to_string(r.code) + "): " + r.err);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[1]) == "--tool")
    return measureAsTool(std::stoi(argv[2]), std::stoi(argv[3]), std::stod(argv[4]));
  bool quick = false;
  std::string bin = CATSIM_BIN_DIR, src = CATSIM_SOURCE_DIR;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a == "--host-bin" && i + 1 < argc) bin = argv[++i];  // another build's catsim-host, to compare
  }
  fs::path d = fs::temp_directory_path() / ("bench_latency_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "physics.yaml") << "step: 0.01\nvehicles:\n  - {repeat: 1000, robot: car$(index), X: "
                                       "$(eval 12 * index)}\nplugins:\n  - {plugin: physics_bullet, params: "
                                       "{world: empty}}\n";
  std::string ring = src + "/configs/ring_road.yaml";
  int n = quick ? 8 : 40;
  struct Case {
    const char* label;
    std::vector<std::string> args;
    int cars;
    double period_ms;  // of a car's vel (20 Hz of sim time), in wall time
  };
  std::vector<Case> cases = {
      {"22-car ring, rtf 10",
       {bin + "/catsim-host", ring, "--rtf", "10", "duration:=100000", "out:=" + (d / "a").string()},
       22,
       5},
      {"1000-car ring, rtf 1",
       {bin + "/catsim-host", ring, "n_vehicles:=1000", "circumference:=11818", "--rtf", "1", "duration:=100000",
        "out:=" + (d / "b").string()},
       1000,
       50},
      {"1000 cars, physics only, rtf 1", {bin + "/catsim-host", (d / "physics.yaml").string(), "--rtf", "1"}, 1000, 50},
  };
  std::printf(
      "a tool's subscribe to a running host, until its first message (median of %d channels kept local until "
      "asked; warm: the same channels already at the broker, iceoryx alone)\n",
      n);
  std::printf("%-32s %10s %10s %12s %10s %10s\n", "host", "cold ms", "warm ms", "request ms", "ratio", "worst ms");
  for (auto& c : cases) {
    Figures f{};
    try {
      f = measure(c.args, n, c.cars, c.period_ms);
    } catch (const Error& e) {
      std::fprintf(stderr, "bench_latency: %s: %s\n", c.label, e.what());
      return 1;
    }
    std::printf("%-32s %10.2f %10.2f %12.2f %10.2f %10.2f\n", c.label, f.cold_ms, f.warm_ms, f.cold_ms - f.warm_ms,
                f.warm_ms > 0 ? f.cold_ms / f.warm_ms : 0.0, f.worst_ms);
  }
  std::printf(
      "(request ms: cold - warm, what asking the host costs; targets: < 5 ms on the 22-car ring, < 50 ms on "
      "the 1000-car ring)\n");
  fs::remove_all(d);
  return 0;
}
