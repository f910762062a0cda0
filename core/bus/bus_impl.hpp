// Inside core/bus: the iceoryx ports and the host's local channels behind Bus, Bus::Pub and
// Bus::Sub. Only bus.cpp and local.cpp include it.
#pragma once

#include "bus.hpp"

#include <iceoryx_posh/internal/roudi/roudi.hpp>
#include <iceoryx_posh/popo/listener.hpp>
#include <iceoryx_posh/popo/untyped_publisher.hpp>
#include <iceoryx_posh/popo/untyped_subscriber.hpp>
#include <iceoryx_posh/roudi/iceoryx_roudi_components.hpp>
#include <iceoryx_posh/runtime/posh_runtime_single_process.hpp>
#include <iceoryx_posh/runtime/service_discovery.hpp>

#include <algorithm>
#include <atomic>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace catsim::core {

iox::capro::ServiceDescription serviceOf(const std::string& topic, const std::string& type);
std::unique_ptr<iox::popo::UntypedPublisher> brokerPublisher(const std::string& topic, const std::string& type,
                                                             uint32_t history);
std::unique_ptr<iox::popo::UntypedSubscriber> brokerSubscriber(const std::string& topic, const std::string& type,
                                                               uint32_t queue, uint32_t history_request);

/// a message of a local channel: the header, then the payload (64-byte aligned)
struct alignas(64) LocalChunk {
  ChunkMeta meta;
  uint32_t refs{0};      // queues and the history holding it, and takers not yet released
  uint32_t capacity{0};  // payload bytes
  [[nodiscard]] void* payload() { return reinterpret_cast<char*>(this) + sizeof(LocalChunk); }
  static LocalChunk* of(const void* payload) {
    return reinterpret_cast<LocalChunk*>(const_cast<char*>(static_cast<const char*>(payload)) - sizeof(LocalChunk));
  }
};
static_assert(sizeof(LocalChunk) == 64);

struct LocalQueue;

/// the lock of a local channel: held for a few dozen instructions by whoever publishes, takes
/// or releases (plugins of parallel waves, the listener's thread); uncontended it costs an
/// exchange, where a std::mutex costs two calls into the C library on every message
class ChannelLock {
 public:
  void lock() noexcept {
    while (held_.exchange(true, std::memory_order_acquire)) {
      for (int spins = 0; held_.load(std::memory_order_relaxed); ++spins)
        if (spins > 64) std::this_thread::yield();
    }
  }
  void unlock() noexcept { held_.store(false, std::memory_order_release); }

 private:
  std::atomic<bool> held_{false};
};

/// a bounded FIFO of chunks on one array (a queue's capacity or a channel's history): no
/// allocation once it has grown to its bound; its size a power of two (a mask, not a division,
/// on every message)
class ChunkRing {
 public:
  [[nodiscard]] bool empty() const { return n_ == 0; }
  [[nodiscard]] size_t size() const { return n_; }
  LocalChunk* front() const { return buf_[head_]; }
  LocalChunk* operator[](size_t i) const { return buf_[(head_ + i) & mask_]; }
  void pop_front() {
    head_ = (head_ + 1) & mask_;
    --n_;
  }
  void push_back(LocalChunk* c) {
    if (n_ == buf_.size()) grow();
    buf_[(head_ + n_) & mask_] = c;
    ++n_;
  }
  void clear() { head_ = n_ = 0; }
  /// where its slots are (for a prefetch)
  [[nodiscard]] const void* slots() const { return buf_.data(); }
  /// the chunk the next pop_front() gives, or nullptr
  [[nodiscard]] const LocalChunk* next() const { return n_ ? buf_[head_] : nullptr; }

 private:
  void grow() {
    std::vector<LocalChunk*> b(std::max<size_t>(2, buf_.size() * 2));
    for (size_t i = 0; i < n_; ++i) b[i] = (*this)[i];
    buf_ = std::move(b);
    mask_ = buf_.size() - 1;
    head_ = 0;
  }
  std::vector<LocalChunk*> buf_;
  size_t head_{0}, n_{0}, mask_{0};
};

/// a channel inside the host: every publisher and subscriber of (topic, type) in the process
struct LocalChannel {
  std::string topic, type;
  ChannelLock m;
  uint32_t history{0};     // the largest history of its publishers
  uint32_t max_size{0};    // the largest max_size of its publishers
  uint32_t publishers{0};  // publishers in the host (none: it comes from other processes, if any)
  ChunkRing kept;          // the newest `history` messages, for late subscribers
  std::vector<LocalQueue*> queues;
  std::atomic<uint64_t>* readers_changed{nullptr};   // the bus's, bumped when queues or out change
  std::vector<LocalChunk*> spare;                    // chunks to loan again
  std::unique_ptr<iox::popo::UntypedPublisher> out;  // offered: subscribers in other processes
  std::unique_ptr<iox::popo::UntypedSubscriber> in;  // listened: publishers in other processes
  uint32_t out_class{0};
  int64_t out_interval_ns{0};  // offered: the least wall time between copies (0: every message)
  int64_t out_last_ns{0};      // wall time of the last copy
  bool out_short{false};       // the broker's pool ran dry once (warned)
  /// set while a queue of it wants to hear of arrivals: `in` is then pulled by the bus's
  /// listener thread the moment another process publishes, not when a subscriber next takes
  iox::popo::Listener* listener{nullptr};
  bool in_heard{false};  // `in` is attached to the listener
  ~LocalChannel();
};

struct LocalQueue {
  /// q's size, kept with it under ch.m and read without the lock: whether a take can find
  /// anything (most takes of a tick find nothing new on most channels)
  std::atomic<uint32_t> waiting{0};
  std::shared_ptr<LocalChannel> ch;
  ChunkRing q;
  uint32_t capacity{1};
  std::function<void()> notify;  // called (under ch.m) after a message was queued
  /// waiting = q's size (under ch.m)
  void counted() { waiting.store(static_cast<uint32_t>(q.size()), std::memory_order_release); }
};

/// the embedded broker, which connects ports the moment a process asks for one: iceoryx's
/// RouDi connects them in its discovery loop, every 100 ms, so a tool waited up to that long
/// for every port it made
class PromptRouDi : public iox::roudi::RouDi {
 public:
  PromptRouDi(iox::roudi::RouDiMemoryInterface& memory, iox::roudi::PortManager& ports,
              RoudiStartupParameters parameters);
  ~PromptRouDi() override;
  /// connects what the ports have asked for so far (from any thread)
  void discoverNow();

 protected:
  void processMessage(const iox::runtime::IpcMessage& message, const iox::runtime::IpcMessageType& cmd,
                      const iox::RuntimeName_t& name) noexcept override;
};

/// true once the process's listener is gone for its exit (exitAttached): subscribers it
/// watched are no longer detached from it
bool arrivalsStopped();

struct Bus::Impl {
  std::unique_ptr<iox::roudi::IceOryxRouDiComponents> components;
  std::unique_ptr<PromptRouDi> roudi;
  std::unique_ptr<iox::runtime::PoshRuntimeSingleProcess> single;
  std::unique_ptr<iox::runtime::ServiceDiscovery> discovery;  // one for the bus's life: its port is made once
  std::unique_ptr<iox::popo::Listener> listener;              // arrivals from the broker, on a thread of its own
  std::mutex listener_m;
  /// the listener, made on first use (the runtime must be up)
  iox::popo::Listener& arrivals();
  bool embedded{false};
  bool host{false};  // channels are local
  // the host's channels, by "topic type"
  std::mutex m;
  std::map<std::string, std::shared_ptr<LocalChannel>> channels;
  std::atomic<uint64_t> readers_changed{0};  // Bus::readersChanged()
  std::map<uint32_t, uint32_t> room;         // offers the pools keep room for, per chunk class
  std::map<uint32_t, uint32_t> offered_per_class;
  uint32_t pub_room{0}, sub_room{0}, offered{0}, listened{0};
  /// the channel (topic, type), made on first use
  std::shared_ptr<LocalChannel> channel(const std::string& topic, const std::string& type);
  /// the channel if the host has it, else nullptr and `why`
  Result<std::shared_ptr<LocalChannel>> find(const std::string& topic, const std::string& type);
  ~Impl();
};

struct Bus::Pub::Impl {
  std::unique_ptr<iox::popo::UntypedPublisher> pub;  // a tool's
  std::shared_ptr<LocalChannel> ch;                  // the host's
};

struct Bus::Sub::Impl {
  std::unique_ptr<iox::popo::UntypedSubscriber> sub;  // a tool's
  std::unique_ptr<LocalQueue> local;                  // the host's
  std::function<void()> notify;                       // a broker subscriber's arrivals
  iox::popo::Listener* listener{nullptr};             // it is attached to
  ~Impl();
};

}  // namespace catsim::core
