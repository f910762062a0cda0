// The shared-memory bus: iceoryx behind a small interface. Nothing outside
// core/bus includes an iceoryx header.
#pragma once

#include "budget.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace catsim::core {

/// the user header every catsim chunk carries
struct ChunkMeta {
  int64_t sim_time_ns{0};
  uint64_t seq{0};
  uint32_t used{0};
  uint32_t magic{0};
  static constexpr uint32_t kMagic = 0x63617473;  // "cats"
};

/// the service triple a channel maps to: (topic, type, "catsim"); refuses what iceoryx cannot take
struct ServiceName {
  std::string service, instance, event;
};
/// "" when fine, else the reason
std::string toServiceName(const std::string& topic, const std::string& type, ServiceName& out);

/// true while some process holds the broker's lock (a catsim-host or iox-roudi runs)
bool brokerRunning();
/// the lock file the broker holds
const char* brokerLockFile();

class Bus {
 public:
  class Pub;
  class Sub;

  /// starts a broker inside this process (throws Error when one already runs)
  static std::unique_ptr<Bus> embedded(const PoolPlan& plan, const std::string& runtime_name);
  /// attaches to a running broker (throws Error when none runs)
  static std::unique_ptr<Bus> attach(const std::string& runtime_name);
  ~Bus();

  std::unique_ptr<Pub> advertise(const std::string& topic, const std::string& type, uint32_t history);
  std::unique_ptr<Sub> subscribe(const std::string& topic, const std::string& type, uint32_t queue,
                                 uint32_t history_request);

  struct Offered {
    std::string topic, type;
  };
  /// every catsim channel currently offered on the broker
  std::vector<Offered> discover();

  [[nodiscard]] bool isEmbedded() const;

 private:
  struct Impl;
  explicit Bus(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class Bus::Pub {
 public:
  ~Pub();
  /// a chunk of `size` payload bytes, or nullptr with `err` when the pool is exhausted
  void* loan(uint32_t size, std::string& err);
  void publish(void* payload, uint32_t used, int64_t sim_time_ns);
  void discard(void* payload);
  [[nodiscard]] bool hasSubscribers() const;
  [[nodiscard]] uint64_t published() const { return seq_; }

 private:
  friend class Bus;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  uint64_t seq_{0};
};

class Bus::Sub {
 public:
  ~Sub();
  /// true and the oldest chunk when one waits
  bool take(const void** payload, ChunkMeta* meta);
  void release(const void* payload);
  /// true once connected to a publisher
  [[nodiscard]] bool connected() const;
  /// true when the subscription was accepted (even with no publisher yet)
  [[nodiscard]] bool requestSettled() const;

 private:
  friend class Bus;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// ends a process that may have attached to a broker: with the broker alive, cleanly
/// (static destructors run and the runtime unregisters, so the broker never has to reap
/// it); with the broker gone, at once (a client of a dead broker must not try to unregister)
[[noreturn]] void exitAttached(int code);

/// lists the files a killed process would leave: with `embedded`, the broker's shared memory
/// and sockets; always the runtime's socket (for emergencyCleanup)
void prepareEmergencyCleanup(bool embedded, const std::string& runtime_name);
/// removes what prepareEmergencyCleanup listed; async-signal-safe (a second Ctrl-C)
void emergencyCleanup() noexcept;
/// removes the runtime sockets (/tmp/catsim_*_PID, .lock) of catsim processes that died
/// without cleaning up (SIGKILL); called when a host or a tool starts
void removeStaleRuntimeFiles();

/// sets iceoryx's own log level from CATSIM_IOX_LOG (default: fatal only; catsim reports in its own words)
void quietIceoryx();

}  // namespace catsim::core
