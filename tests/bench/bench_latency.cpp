// How soon a running host answers a tool: from a tool's subscribe to its subscriber being
// connected to the host's channel (the request served, the broker's ports joined), for
// channels the host keeps local until asked, on an idle 22-car ring, the 1000-car ring, and
// 1000 cars with physics only and every vehicle topic on; the baseline in the same run is
// subscribing to a channel already at the broker (/catsim/graph: iceoryx alone). Targets:
// < 5 ms median on the 22-car ring, < 50 ms on the 1000-car ring.
//   build/bin/bench_latency [--quick] [--host-bin DIR]   (DIR: another build's bin/, to compare)
#include <catsim/client/client.hpp>
#include <catsim/client/process.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

#include <algorithm>
#include <chrono>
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
  double baseline_ms, median_ms, worst_ms, first_ms;
  size_t samples;
};

/// the tool's side, in a process of its own (iceoryx allows one runtime a process): `n`
/// subscriptions to distinct /carK/vel channels of the running host; prints the figures
int measureAsTool(int n, int cars) {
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
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // past start-up
  const auto& twist = msg::Traits<msg::geometry_msgs::Twist>::info();
  const auto& str = msg::Traits<msg::std_msgs::String>::info();
  auto connect = [&](const std::string& topic, const msg::TypeInfo& type) {
    auto t0 = Clock::now();
    auto sub = s->subscribe(topic, type);
    while (!sub.connected() && Clock::now() - t0 < std::chrono::seconds(10)) std::this_thread::yield();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  std::vector<double> base, took, first;
  for (int i = 0; i < std::min(n, 5); ++i) base.push_back(connect("/catsim/graph", str));
  for (int i = 0; i < n; ++i) took.push_back(connect("/car" + std::to_string(i % cars) + "/vel", twist));
  // and until the first message, as catsim-topic echo -n 1 prints it (the car's vel comes at
  // its updateRate, 20 Hz: up to 50 ms of sim time after the subscribe)
  for (int i = 0; i < n; ++i) {
    auto t0 = Clock::now();
    auto sub = s->subscribe("/car" + std::to_string((i + n) % cars) + "/vel", twist);
    auto m = sub.waitFor(std::chrono::seconds(20));
    first.push_back(m ? std::chrono::duration<double, std::milli>(Clock::now() - t0).count() : 20000.0);
  }
  std::printf("%f %f %f %f\n", median(took), *std::max_element(took.begin(), took.end()), median(base),
              median(first));
  std::fflush(stdout);
  client::exit(0);
}

/// a host of `args`, and the tool's side against it
Figures measure(const std::vector<std::string>& args, int n, int cars) {
  client::SpawnOptions so;
  so.stdout_path = so.stderr_path = "/dev/null";
  auto host = client::Process::spawn(args, so);
  auto r = client::runCaptured({client::selfProgram(), "--tool", std::to_string(n), std::to_string(cars)},
                               std::chrono::seconds(300));
  host.signal(SIGTERM);
  host.wait();
  Figures f{-1, -1, -1, -1, static_cast<size_t>(n)};
  if (r.code != 0 ||
      std::sscanf(r.out.c_str(), "%lf %lf %lf %lf", &f.median_ms, &f.worst_ms, &f.baseline_ms, &f.first_ms) != 4)
    throw Error("the tool's side failed (exit " + std::to_string(r.code) + "): " + r.err);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--tool") return measureAsTool(std::stoi(argv[2]), std::stoi(argv[3]));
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
  int n = quick ? 6 : 22;
  struct Case {
    const char* label;
    std::vector<std::string> args;
    int cars;
  };
  std::vector<Case> cases = {
      {"22-car ring, rtf 1", {bin + "/catsim-host", ring, "--rtf", "1", "out:=" + (d / "a").string()}, 22},
      {"1000-car ring, rtf 1",
       {bin + "/catsim-host", ring, "n_vehicles:=1000", "circumference:=11818", "--rtf", "1",
        "out:=" + (d / "b").string()},
       1000},
      {"1000 cars, physics only, rtf 1", {bin + "/catsim-host", (d / "physics.yaml").string(), "--rtf", "1"}, 1000},
  };
  std::printf("a tool's subscribe to a running host, until connected (median of %d channels kept local until asked)\n",
              n);
  std::printf("%-34s %12s %12s %10s %8s %14s\n", "host", "catsim ms", "worst ms", "broker ms", "ratio",
              "1st message ms");
  for (auto& c : cases) {
    Figures f{};
    try {
      f = measure(c.args, n, c.cars);
    } catch (const Error& e) {
      std::fprintf(stderr, "bench_latency: %s: %s\n", c.label, e.what());
      return 1;
    }
    std::printf("%-34s %12.2f %12.2f %10.2f %8.1f %14.1f\n", c.label, f.median_ms, f.worst_ms, f.baseline_ms,
                f.baseline_ms > 0 ? f.median_ms / f.baseline_ms : 0.0, f.first_ms);
  }
  std::printf("(targets: < 5 ms on the 22-car ring, < 50 ms on the 1000-car ring; broker ms: a channel already at the "
              "broker, iceoryx alone)\n");
  fs::remove_all(d);
  return 0;
}
