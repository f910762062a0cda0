// The microkernel: owns the bus and every plugin instance, and runs them on
// the scheduler's simulation time. host.cpp reads as the story of a run;
// host_api.cpp is what plugins call, report.cpp what --stats prints.
#pragma once

#include "../bus/budget.hpp"
#include "../bus/bus.hpp"
#include "../bus/watch.hpp"
#include "../config/scenario.hpp"
#include "../sched/scheduler.hpp"
#include "instance.hpp"

#include <catsim/abi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace catsim::core {

/// the ranges of /catsim/control's fields: those of --rtf, and at most 1e9 ticks a step
inline constexpr double kMinRtf = 1e-3, kMaxRtf = 1e6;
inline constexpr uint32_t kMaxControlSteps = 1000000000;

struct HostOptions {
  std::optional<double> duration;  // s; overrides the scenario's
  std::optional<double> rtf;       // real-time factor to pace at; nullopt: as fast as possible
  std::optional<uint64_t> seed;    // overrides the scenario's
  std::optional<int> threads;      // overrides the scenario's threads: (0: the machine's cores)
  bool stats{false};
  bool quiet{false};
  bool isolated{false};         // a private IPC world (core/host/isolate.hpp), entered once libraries are loaded
  bool progress{false};         // show a progress line (the caller decides: a terminal, a duration)
  bool external_broker{false};  // attach to a running iox-roudi instead of embedding one
  bool no_broker{false};        // no broker at all (no tool can attach; sweeps), unless external topics need it
  uint32_t mirror_queue{0};     // the test fixture's queue depth on every topic (0: no fixture)
  std::string runtime_name;     // iceoryx runtime name; default catsim_host_<pid>
  std::chrono::steady_clock::time_point started{std::chrono::steady_clock::now()};
};

/// seconds each start-up stage took (--stats)
struct StartupTimes {
  double scenario{0}, libraries{0}, broker{0}, configure{0}, connect{0};
};

class Host : private TickObserver {
 public:
  Host(Scenario scenario, HostOptions options);
  ~Host() override;
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  /// checks the broker budget, loads every library, starts the bus, creates and
  /// configures every instance, and waits until every channel between instances is
  /// connected; throws catsim::Error
  void setup();
  /// runs until the duration, `max_ticks`, a signal or a plugin error; returns why
  StopReason run(std::optional<uint64_t> max_ticks = std::nullopt);
  /// shuts every instance down (once), releases ports and the broker
  void shutdown();

  [[nodiscard]] int64_t simTimeNs() const { return sched_.simTimeNs(); }
  [[nodiscard]] uint64_t iteration() const { return sched_.iteration(); }
  [[nodiscard]] const std::string& failure() const { return failure_; }
  [[nodiscard]] const Scenario& scenario() const { return sc_; }
  [[nodiscard]] Bus& bus() { return *bus_; }
  /// the per-plugin and per-topic figures --stats prints
  [[nodiscard]] std::string statsReport() const;
  /// seconds from HostOptions::started to the end of the first tick
  [[nodiscard]] double startToFirstTick() const { return first_tick_s_; }

  /// an unscheduled instance mirroring every instance's topics (it may publish
  /// what they subscribe and subscribe what they publish), for the test fixture;
  /// call after setup(); returns the host API table and the context to pass it
  std::pair<const catsim_host_api_t*, void*> addMirrorInstance();

  /// set from a signal handler: the run stops after the current tick
  static std::atomic<int> stop_signal;

 private:
  friend struct HostApi;
  bool createInstances(std::vector<LoadedPlugin> loaded);  // false: stopped by a signal
  void schedule();
  /// starts the broker, then (once instances are configured) puts the graph, the external
  /// topics and the request channel there, and serves tools' requests until shutdown
  void brokerThread();
  void serveRequests();
  void publishGraph();
  void publishClock(int64_t sim_ns);
  std::mutex api_mutex_;  // host services plugins may call from parallel waves (advertise, stop, ...)
  // TickObserver
  void beforePhases(int64_t sim_ns) override;
  bool afterTick(int64_t sim_ns, uint64_t iteration) override;
  bool repace(std::optional<double>& rtf) override;
  bool idle() override;
  /// what arrived on /catsim/control, counted down a step; while paused, waits here (a
  /// signal ends the wait)
  void control(int64_t sim_ns);
  /// takes what arrived on /catsim/control (out of range: one warning, ignored)
  void applyControl(int64_t sim_ns);
  void waitWhilePaused(int64_t sim_ns);

  Scenario sc_;
  HostOptions opt_;
  PoolPlan plan_;
  Scheduler sched_;
  std::unique_ptr<Bus> bus_;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::vector<std::unique_ptr<Instance>> mirrors_;  // test fixture endpoints
  std::vector<std::unique_ptr<PubHandle>> pubs_;
  std::vector<std::unique_ptr<SubHandle>> subs_;
  std::map<std::string, SubHandle*> shared_subs_;  // "topic type" -> the one shared subscription
  std::map<std::string, uint64_t> published_;      // publishes per topic inside the host (stable nodes)
  std::unique_ptr<Bus::Pub> clock_pub_, graph_pub_;
  std::unique_ptr<Bus::Sub> requests_;  // tools' requests to offer or listen
  std::unique_ptr<Bus::Sub> control_;   // /catsim/control: pause, resume, step, rtf
  bool paused_{false}, repace_{false};
  uint64_t steps_left_{0};  // step N: ticks to run before pausing again
  std::optional<std::optional<double>> new_rtf_;
  std::unique_ptr<Bus::Pub> asks_;                           // this host's requests to other hosts
  std::vector<std::pair<std::string, std::string>> wanted_;  // (topic, type) it subscribes, others publish
  std::thread broker_thread_;
  std::mutex outside_m_;
  std::condition_variable outside_cv_;
  bool configured_{false};
  std::atomic<bool> requests_stop_{false}, broker_up_{false};
  std::string broker_error_;
  bool broker_warned_{false};
  std::unique_ptr<ToolWatch> watch_;  // other processes that die or stop answering (the broker thread's)
  uint64_t* clock_published_{nullptr};
  Rate clock_rate_;
  int64_t clock_k_{0};
  bool shut_down_{false};
  bool set_up_{false};
  std::string failure_;
  std::string stop_request_;
  double first_tick_s_{0};
  StartupTimes startup_;
  std::chrono::steady_clock::time_point run_started_, last_progress_;
};

}  // namespace catsim::core
