// The microkernel: owns the bus and every plugin instance, and runs them on the scheduler's
// simulation time. host.cpp reads as the story of a run; the services it starts have rooms of
// their own: the broker gateway (other processes), world control (/catsim/control), the graph;
// host_api.cpp is what plugins call, report.cpp what --stats prints. The public face that
// embeds a host in a program is core/embed (catsim/host.hpp).
#pragma once

#include "../bus/budget.hpp"
#include "../bus/bus.hpp"
#include "../config/scenario.hpp"
#include "../sched/scheduler.hpp"
#include "broker_gateway.hpp"
#include "instance.hpp"
#include "world_control.hpp"

#include <catsim/abi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace catsim::core {

struct HostOptions {
  std::optional<double> duration;  // s; overrides the scenario's
  std::optional<double> rtf;       // real-time factor to pace at; nullopt: as fast as possible
  std::optional<uint64_t> seed;    // overrides the scenario's
  std::optional<int> threads;      // overrides the scenario's threads: (0: the machine's cores)
  bool always_parallel{false};     // no probe: every wave that can run spread does
  bool stats{false};
  bool quiet{false};
  bool isolated{false};         // a private IPC world (core/host/isolate.hpp), entered once libraries are loaded
  bool progress{false};         // show a progress line (the caller decides: a terminal, a duration)
  bool external_broker{false};  // attach to a running iox-roudi instead of embedding one
  bool no_broker{false};        // no broker at all (no tool can attach; sweeps), unless external topics need it
  bool eager_broker{false};     // the embedded broker starts with the run, not when a tool first asks
  bool watch_tools{true};       // name tools that die or stop answering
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
  /// runs until the duration, `max_ticks`, `until` (checked after each tick), a stop or a
  /// plugin error; returns why
  StopReason run(std::optional<uint64_t> max_ticks = std::nullopt, const std::function<bool()>* until = nullptr);
  /// shuts every instance down (once), releases ports and the broker
  void shutdown();
  /// the run ends after the current tick (any thread)
  void stop() {
    stop_ = 1;
    if (control_) control_->wake().post();
  }

  [[nodiscard]] int64_t simTimeNs() const { return sched_.simTimeNs(); }
  [[nodiscard]] uint64_t iteration() const { return sched_.iteration(); }
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// what a plugin said when it asked to end the run ("" when none did)
  [[nodiscard]] const std::string& stopRequest() const { return stop_request_; }
  [[nodiscard]] const Scenario& scenario() const { return sc_; }
  [[nodiscard]] const HostOptions& options() const { return opt_; }
  [[nodiscard]] bool paused() const { return control_ && control_->paused(); }
  void setPaused(bool p) {
    if (control_) control_->setPaused(p);
  }
  [[nodiscard]] Bus& bus() { return *bus_; }
  [[nodiscard]] const std::vector<std::unique_ptr<Instance>>& instances() const { return instances_; }
  /// the per-plugin and per-topic figures --stats prints
  [[nodiscard]] std::string statsReport() const;
  /// seconds from HostOptions::started to the end of the first tick
  [[nodiscard]] double startToFirstTick() const { return first_tick_s_; }

  /// an unscheduled instance (the embedding face's caller, the test fixture): the host keeps
  /// it and its channel handles; returns the host API table to hand it
  const catsim_host_api_t* addEndpoint(std::unique_ptr<Instance> endpoint);

  /// set from a signal handler: every host of the process stops after its current tick
  static std::atomic<int> stop_signal;

 private:
  friend struct HostApi;
  bool createInstances(std::vector<LoadedPlugin> loaded);  // false: stopped by a signal
  void schedule();
  GatewayChannels gatewayChannels() const;
  void publishClock(int64_t sim_ns);
  std::mutex api_mutex_;  // host services plugins may call from parallel waves (advertise, stop, ...)
  // TickObserver
  void beforePhases(int64_t sim_ns) override;
  bool afterTick(int64_t sim_ns, uint64_t iteration) override;
  /// each instance's lines for the scheduler's prefetch (Task::hot), from its ports as they are now
  void refreshHot();
  bool repace(std::optional<double>& rtf) override;
  bool pace(std::chrono::steady_clock::time_point until) override;
  [[nodiscard]] bool stopped() const { return stop_signal.load() != 0 || stop_.load() != 0; }

  Scenario sc_;
  HostOptions opt_;
  PoolPlan plan_;
  Scheduler sched_;
  std::atomic<int> stop_{0};
  std::unique_ptr<Bus> bus_;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::vector<std::unique_ptr<Instance>> endpoints_;  // callers of the embedding face, the fixture
  std::vector<std::unique_ptr<PubHandle>> pubs_;
  std::vector<std::unique_ptr<SubHandle>> subs_;
  std::map<std::string, SubHandle*> shared_subs_;  // "topic type" -> the one shared subscription
  /// this host's number in the process (1, 2, ...; never reused): a plugin's host_id()
  const uint64_t id_{next_id_.fetch_add(1, std::memory_order_relaxed)};
  static inline std::atomic<uint64_t> next_id_{1};
  std::map<std::string, uint64_t> published_;  // publishes per topic inside the host (stable nodes)
  std::set<std::string> watched_;              // topics a plugin runs on (its trigger reads published_)
  bool scheduled_{false};                      // watched_ is complete
  /// whether a publish on `topic` must count in published_ (before the schedule: maybe)
  [[nodiscard]] bool watched(const std::string& topic) const { return !scheduled_ || watched_.count(topic) > 0; }
  /// per topic the instances publish: the largest history, and whether any is external (a
  /// subscription's late-joiner history); rebuilt when an instance advertises a channel of its own
  struct Publishers {
    uint32_t history{0};
    bool external{false};
  };
  std::unordered_map<std::string, Publishers> publishers_;
  bool publishers_current_{false};
  const Publishers* publishersOf(const std::string& topic);
  std::unique_ptr<Bus::Pub> clock_pub_, graph_pub_;
  std::unique_ptr<WorldControl> control_;   // /catsim/control: pause, resume, step, rtf
  std::unique_ptr<BrokerGateway> gateway_;  // other processes (none with no_broker)
  bool broker_warned_{false};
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

/// what the broker must hold for a scenario: every channel use (for planBudget)
BudgetDemand budgetDemand(const Scenario& sc);

}  // namespace catsim::core
