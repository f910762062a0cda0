// The shared-memory bus: iceoryx behind a small interface. Nothing outside
// core/bus includes an iceoryx header.
#pragma once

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

/// iceoryx limits (Debian's 2.0.3 build), checked before iceoryx sees a request
inline constexpr uint32_t kMaxPublishers = 512;
inline constexpr uint32_t kMaxSubscribers = 1024;
inline constexpr uint32_t kMaxMemPools = 32;
/// ports kept free for the broker's own services and for tools that attach
inline constexpr uint32_t kReservedPublishers = 16;
inline constexpr uint32_t kReservedSubscribers = 32;

/// what one channel needs from the memory pools
struct ChannelDemand {
  uint32_t max_size{0};
  uint32_t history{0};
  uint32_t queued{0};  // sum of the queue depths of its subscribers in the host
};

struct PoolPlan {
  std::vector<std::pair<uint32_t, uint32_t>> pools;  // (payload bytes, chunk count), ascending
  uint64_t bytes{0};                                 // total payload memory
};

/// sizes iceoryx memory pools from what the channels declare
PoolPlan planPools(const std::vector<ChannelDemand>& channels);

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

  /// starts a broker inside this process (throws UserError when one already runs)
  static std::unique_ptr<Bus> embedded(const PoolPlan& plan, const std::string& runtime_name);
  /// attaches to a running broker (throws UserError when none runs)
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

/// sets iceoryx's own log level from CATSIM_IOX_LOG (default: errors only)
void quietIceoryx();

}  // namespace catsim::core
