// The broker gateway: the host's door to other processes. It starts (or attaches to) the
// iceoryx broker on a thread of its own while plugins configure; once the host is
// configured it puts the graph, the topics other processes take part in (external: true) and
// the request channel on the broker; then it serves tools' requests (offer a channel to a
// subscriber elsewhere, listen for a publisher elsewhere) as they arrive, asks other hosts for
// what this one needs, and names tools that die or stop answering.
#pragma once

#include "../bus/budget.hpp"
#include "../bus/bus.hpp"
#include "../bus/watch.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace catsim::core {

struct GatewayOptions {
  std::string runtime_name;     ///< this host's iceoryx runtime
  bool external_broker{false};  ///< attach to a running iox-roudi instead of embedding one
  bool watch_tools{true};       ///< name tools that die or stop answering
  /// the embedded broker starts when a tool first rings the doorbell (else at once)
  bool lazy{false};
};

/// what the host puts on the broker once configured
struct GatewayChannels {
  /// (topic, type) of external topics the host publishes (offered) and subscribes (listened)
  std::set<std::pair<std::string, std::string>> external_out, external_in;
  /// (topic, type) the host subscribes that no instance publishes: listened to, and asked for
  /// from other hosts on the broker
  std::set<std::pair<std::string, std::string>> wanted;
};

class BrokerGateway {
 public:
  BrokerGateway(Bus& bus, PoolPlan plan, GatewayOptions options);
  ~BrokerGateway();  // stops the thread
  BrokerGateway(const BrokerGateway&) = delete;
  BrokerGateway& operator=(const BrokerGateway&) = delete;

  /// the host is configured: these channels go to the broker (then requests are served)
  void configured(GatewayChannels channels);
  /// waits until the broker is up with the channels on it; throws catsim::Error with the
  /// broker's failure, or returns false when `stop` was set first
  bool waitUp(const std::atomic<int>& stop);
  /// the broker's failure ("" while none)
  [[nodiscard]] std::string error();
  [[nodiscard]] bool up() const { return up_.load(); }

 private:
  void thread();
  void serve();
  void handle(const std::string& text, std::set<std::string>& refused);

  Bus& bus_;
  PoolPlan plan_;
  GatewayOptions opt_;
  std::mutex m_;
  std::condition_variable cv_;
  bool configured_{false}, stop_{false}, pending_{false};
  GatewayChannels channels_;
  std::string error_;
  std::atomic<bool> up_{false};
  std::unique_ptr<Bus::Sub> requests_;  // tools' requests to offer or listen
  std::unique_ptr<Bus::Pub> asks_;      // this host's requests to other hosts
  std::unique_ptr<ToolWatch> watch_;    // other processes that die or stop answering
  std::thread thread_;
  int doorbell_{-1}, wake_[2]{-1, -1};  // lazy: the doorbell, and a pipe that stops its wait
};

}  // namespace catsim::core
