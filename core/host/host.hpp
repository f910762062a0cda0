// The microkernel: owns simulation time, the bus and every plugin instance.
#pragma once

#include "../bus/bus.hpp"
#include "../config/scenario.hpp"
#include "../plugin/loader.hpp"

#include <catsim/abi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace catsim::core {

struct HostOptions {
  std::optional<double> duration;  // s; overrides the scenario's
  std::optional<double> rtf;       // real-time factor to pace at; nullopt: as fast as possible
  std::optional<uint64_t> seed;    // overrides the scenario's
  bool stats{false};
  bool quiet{false};
  bool progress{false};         // show a progress line (the caller decides: a terminal, a duration)
  bool external_broker{false};  // attach to a running iox-roudi instead of embedding one
  uint32_t mirror_queue{0};     // the test fixture's queue depth on every topic (0: no fixture)
  std::string runtime_name;     // iceoryx runtime name; default catsim_host_<pid>
  std::chrono::steady_clock::time_point started{std::chrono::steady_clock::now()};
};

/// why a run ended
enum class StopReason { kDuration, kTicks, kSignal, kRequested, kPluginError };

class Host {
 public:
  Host(Scenario scenario, HostOptions options);
  ~Host();
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  /// checks broker limits, starts the bus, loads and configures every instance,
  /// and waits until every channel between instances is connected; throws UserError
  void setup();
  /// runs until the duration, `max_ticks`, a signal or a plugin error; returns why
  StopReason run(std::optional<uint64_t> max_ticks = std::nullopt);
  /// shuts every instance down (once), releases ports and the broker
  void shutdown();

  [[nodiscard]] int64_t simTimeNs() const { return sim_ns_; }
  [[nodiscard]] uint64_t iteration() const { return iteration_; }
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

  struct Instance;
  struct PubHandle;
  struct SubHandle;

 private:
  void checkLimits();
  void startBus();
  void waitForConnections();
  void publishClock();
  void publishGraph();
  bool runPhase(int phase);
  void printProgress(bool final_line);

  Scenario sc_;
  HostOptions opt_;
  PoolPlan plan_;
  std::unique_ptr<Bus> bus_;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::vector<std::unique_ptr<Instance>> mirrors_;  // test fixture endpoints
  struct Slot;
  std::vector<Slot> phases_[3];
  std::vector<std::unique_ptr<PubHandle>> pubs_;
  std::map<std::string, uint64_t> published_;  // publishes per topic inside the host (stable nodes)
  uint64_t* clock_published_{nullptr};
  std::vector<std::unique_ptr<SubHandle>> subs_;
  std::unique_ptr<Bus::Pub> clock_pub_, graph_pub_;
  Rate clock_rate_;
  int64_t clock_k_{0};
  int64_t sim_ns_{0};
  uint64_t iteration_{0};
  bool shut_down_{false};
  bool connections_pending_{false};
  bool set_up_{false};
  std::string failure_;
  std::string stop_request_;
  double first_tick_s_{0};
  struct {
    double scenario{0}, libraries{0}, broker{0}, configure{0}, connect{0};
  } startup_;
  std::chrono::steady_clock::time_point run_started_;
  std::chrono::steady_clock::time_point last_progress_;
  double run_wall_s_{0};
  int64_t run_sim_ns_{0};

  friend struct HostApi;
};

}  // namespace catsim::core
