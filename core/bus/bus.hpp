// The shared-memory bus: iceoryx behind a small interface. Nothing outside
// core/bus includes an iceoryx header.
#pragma once

#include "../result.hpp"
#include "budget.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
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
/// the triple, or the reason iceoryx could not take the names
Result<ServiceName> toServiceName(const std::string& topic, const std::string& type);

/// true while some process holds the broker's lock (a catsim-host or iox-roudi runs)
bool brokerRunning();
/// the lock file the broker holds
const char* brokerLockFile();

/// A host with an embedded broker holds hostLockFile() for its life (one host an IPC world).
/// Unless told to start it at once, it starts the broker only when a tool first rings its
/// doorbell (a Unix socket at doorbellPath()): a run nobody watches never pays for the broker.
const char* hostLockFile();
const char* doorbellPath();
/// takes the host lock (throws Error naming the file when another host holds it)
void acquireHostLock();
/// releases it (and unlinks the doorbell)
void releaseHostLock();
/// the listening doorbell socket, non-blocking (throws Error)
int openDoorbell();
/// true while another process holds the host lock (a host runs, its broker maybe not yet)
bool hostRunning();
/// asks the host to start its broker, and waits (up to `timeout_s`) until it runs; false when
/// no host answers
bool ringDoorbell(double timeout_s = 20.0);

/// A bus is of a tool (attach: every channel is an iceoryx port) or of the host (host: every
/// channel is a local one, zero-copy inside the process and no broker port; the broker starts
/// beside it, and a channel goes to the broker only when another process asks: offer/listen).
struct LocalChannel;
struct LocalQueue;
class ChannelGate;

class Bus {
 public:
  class Pub;
  class Sub;

  /// the host's bus: local channels at once, no broker yet (startBroker / attachBroker)
  static std::unique_ptr<Bus> host();
  /// counts every change of who subscribes to the host's channels (a queue made or gone, a
  /// channel offered to the broker): a publisher's hasSubscribers() holds while it stands
  /// still, for a channel not offered (the broker's subscribers come and go unseen)
  [[nodiscard]] const std::atomic<uint64_t>& readersChanged() const;
  /// the door to this host's channels (see ChannelGate): its scheduler holds it for a tick on
  /// one thread
  [[nodiscard]] ChannelGate& gate();
  /// throws Error when a broker already runs (checked before a host starts its own)
  static void checkNoBroker();
  /// starts a broker inside this process for a host bus; may run on another thread while
  /// instances advertise and subscribe local channels (throws Error)
  void startBroker(const PoolPlan& plan, const std::string& runtime_name);
  /// a host bus on a running iox-roudi (--roudi external)
  void attachBroker(const std::string& runtime_name);
  /// attaches to a running broker (throws Error when none runs): a tool's bus
  static std::unique_ptr<Bus> attach(const std::string& runtime_name);
  /// a tool's bus with a broker inside this process (benchmarks: raw iceoryx ports)
  static std::unique_ptr<Bus> embedded(const PoolPlan& plan, const std::string& runtime_name);
  ~Bus();

  /// `max_size`: the largest message (the host's channels size their broker copies by it)
  std::unique_ptr<Pub> advertise(const std::string& topic, const std::string& type, uint32_t history,
                                 uint32_t max_size = 0);
  std::unique_ptr<Sub> subscribe(const std::string& topic, const std::string& type, uint32_t queue,
                                 uint32_t history_request);
  /// an iceoryx publisher even on the host's bus (the host's requests to other hosts)
  std::unique_ptr<Pub> advertiseBroker(const std::string& topic, const std::string& type, uint32_t history);
  /// an iceoryx subscriber even on the host's bus (the host's request channel)
  std::unique_ptr<Sub> subscribeBroker(const std::string& topic, const std::string& type, uint32_t queue,
                                       uint32_t history_request);

  /// host: the local channel (topic, type) gets a broker publisher (its history first, then a
  /// copy of every message) for subscribers in other processes; refused (the reason) when it
  /// has no such channel or the broker's budget has no room (ports, pools: setOfferRoom)
  /// `max_hz` > 0: the asker wants at most that many messages per second of wall time (a
  /// viewer); one asker of every message (0) makes the channel carry every message
  Result<void> offer(const std::string& topic, const std::string& type, uint32_t max_hz = 0);
  /// host: the local channel gets a broker subscriber; what other processes publish reaches
  /// the channel's subscribers when they take; refused as offer()
  Result<void> listen(const std::string& topic, const std::string& type);
  /// host: how many channels of each chunk class (limits.hpp chunkClass) the pools keep
  /// room for at the broker, and how many broker ports offers and listens may take
  void setOfferRoom(std::map<uint32_t, uint32_t> per_class, uint32_t publishers, uint32_t subscribers);
  /// host: the channels offered to the broker so far
  [[nodiscard]] size_t offeredCount() const;

  struct Offered {
    std::string topic, type;
  };
  /// every catsim channel currently offered on the broker
  std::vector<Offered> discover();

  [[nodiscard]] bool isEmbedded() const;
  /// the embedded broker connects what ports have asked for (it does so on every port request
  /// already; this is for a publisher made outside a request)
  void discoverNow();

  struct Impl;

 private:
  explicit Bus(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class Bus::Pub {
 public:
  ~Pub();
  /// a chunk of `size` payload bytes, or the reason there is none (the pool is exhausted)
  Result<void*> loan(uint32_t size);
  void publish(void* payload, uint32_t used, int64_t sim_time_ns);
  /// loans a chunk of `capacity` bytes, copies `size` bytes of `data` into it and publishes them
  /// (a local channel: under one lock); the reason when there is no chunk
  Result<void> publishCopy(const void* data, uint32_t size, uint32_t capacity, int64_t sim_time_ns);
  void discard(void* payload);
  [[nodiscard]] bool hasSubscribers() const;
  /// appends the addresses a publish reads or writes that stay put between messages (this
  /// port, its channel, the channel's queues and free chunks), for a prefetch before the
  /// publisher's plugin runs; only for a look, never to be read (they may be stale)
  void hotLines(std::vector<const void*>& out) const;
  /// host: the channel has gone to the broker (another process asked for it)
  [[nodiscard]] bool offered() const;
  [[nodiscard]] uint64_t published() const { return seq_; }
  /// the host's local channel behind this publisher (nullptr: a broker publisher, a tool's):
  /// the static loan, publish and publishCopy reach it without this object, numbering the
  /// messages from the caller's `seq` (a port uses these or the members, not both)
  [[nodiscard]] LocalChannel* localChannel() const { return local_; }
  static void* loan(LocalChannel* ch, uint32_t size);
  static void publish(LocalChannel* ch, uint64_t& seq, void* payload, uint32_t used, int64_t sim_time_ns);
  static void publishCopy(LocalChannel* ch, uint64_t& seq, const void* data, uint32_t size, uint32_t capacity,
                          int64_t sim_time_ns);

  struct Impl;

 private:
  friend class Bus;
  std::unique_ptr<Impl> impl_;
  LocalChannel* local_{nullptr};  // impl_'s local channel, one load nearer (every message passes here)
  uint64_t seq_{0};
};

class Bus::Sub {
 public:
  ~Sub();
  /// true and the oldest chunk when one waits
  bool take(const void** payload, ChunkMeta* meta);
  /// take and release at once: the oldest message (`latest`: the newest, the older ones
  /// dropped) copied into `out`, its first `size` bytes (zeros past its end)
  bool takeCopy(void* out, uint32_t size, bool latest, ChunkMeta* meta);
  void release(const void* payload);
  /// the host's local queue behind this subscriber (nullptr: a broker subscriber, a tool's):
  /// the static take, takeCopy and release reach it without this object (one line less a
  /// message for a thousand cars' subscribers)
  [[nodiscard]] LocalQueue* localQueue() const { return local_; }
  static bool take(LocalQueue* q, const void** payload, ChunkMeta* meta);
  static bool takeCopy(LocalQueue* q, void* out, uint32_t size, bool latest, ChunkMeta* meta);
  static void release(LocalQueue* q, const void* payload);
  /// how many messages of the host wait in this subscriber's queue, to be read without a
  /// lock (0: a take finds nothing, unless it pulls from other processes); nullptr for a
  /// subscriber of the broker's (a tool's)
  [[nodiscard]] const std::atomic<uint32_t>* waiting() const;
  /// as Pub::hotLines, for a take: this port, its queue and the queue's ring, its channel
  void hotLines(std::vector<const void*>& out) const;
  /// true once the broker took the subscription: with many publishers a channel allowed (as
  /// Debian builds iceoryx), that is before any publisher is connected, so a process knows
  /// it is connected by its first message (or by the publisher's hasSubscribers())
  [[nodiscard]] bool connected() const;
  /// `fn` is called whenever a message arrives for this subscriber, published in the host or
  /// by another process, from the publishing thread or the bus's listener thread (so it must
  /// be quick and take no lock a publisher holds: notify a condition, post a semaphore).
  /// False when arrivals from other processes will not be reported (the listener watches
  /// at most 128 channels): such a subscriber must be looked at now and then.
  bool onArrival(std::function<void()> fn);

  struct Impl;

 private:
  friend class Bus;
  Bus* bus_{nullptr};
  std::unique_ptr<Impl> impl_;
  LocalQueue* local_{nullptr};  // impl_'s local queue, one load nearer
};

/// a process whose ports live in another process's broker (a tool, a host on iox-roudi)
/// watches that it runs: stopped (SIGSTOP, a debugger, a machine that froze it) for longer
/// than the broker waits for a client's keep-alive, the broker has let it go and taken back
/// its chunks, and using a port then would corrupt the shared memory. Called before every use
/// of a broker port: such a process leaves at once with one line (exit 1) instead.
void checkStillAttached();

/// ends a process that may have attached to a broker: with the broker alive, cleanly
/// (static destructors run and the runtime unregisters, so the broker never has to reap
/// it); with the broker gone, at once (a client of a dead broker must not try to unregister)
[[noreturn]] void exitAttached(int code);
/// the code exitAttached is leaving with, or -1 while the process is not leaving
int exitingWith();

/// lists the files a killed process would leave: with `embedded`, the broker's shared memory
/// and sockets; always the runtime's socket (for emergencyCleanup)
void prepareEmergencyCleanup(bool embedded, const std::string& runtime_name);
/// removes what prepareEmergencyCleanup listed; async-signal-safe (a second Ctrl-C)
void emergencyCleanup() noexcept;
/// the iceoryx runtime name of a process attaching as `tool`: catsim's own tools (catsim-topic)
/// as catsim_topic_PID, any other program (an external controller) as catsimx_TOOL_PID, so that
/// removeStaleRuntimeFiles knows the files of either once it died
std::string clientRuntimeName(const std::string& tool, int pid);
/// the prefix of a client's runtime name that is not one of catsim's tools
inline constexpr std::string_view kClientRuntimePrefix = "catsimx_";
/// removes the runtime sockets (/tmp/catsim_*_PID, /tmp/catsimx_*_PID, .lock) of catsim
/// processes and clients that died without cleaning up (SIGKILL); called when a host or a tool
/// starts
void removeStaleRuntimeFiles();

/// sets iceoryx's own log level from CATSIM_IOX_LOG (default: fatal only; catsim reports in its own words)
void quietIceoryx();

}  // namespace catsim::core
