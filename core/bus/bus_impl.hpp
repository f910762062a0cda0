// Inside core/bus: the iceoryx ports and the host's local channels behind Bus, Bus::Pub and
// Bus::Sub. Only bus.cpp and local.cpp include it.
#pragma once

#include "bus.hpp"
#include "gate.hpp"

#include <iceoryx_posh/internal/roudi/roudi.hpp>
#include <iceoryx_posh/popo/listener.hpp>
#include <iceoryx_posh/popo/untyped_publisher.hpp>
#include <iceoryx_posh/popo/untyped_subscriber.hpp>
#include <iceoryx_posh/roudi/iceoryx_roudi_components.hpp>
#include <iceoryx_posh/runtime/posh_runtime_single_process.hpp>
#include <iceoryx_posh/runtime/service_discovery.hpp>

#include <algorithm>
#include <atomic>
#include <cstddef>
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
  uint32_t refs{0};                // queues and the history holding it, and takers not yet released
  uint32_t capacity{0};            // payload bytes
  LocalChunk* next_free{nullptr};  // in its channel's list of chunks to loan again
  [[nodiscard]] void* payload() { return reinterpret_cast<char*>(this) + sizeof(LocalChunk); }
  static LocalChunk* of(const void* payload) {
    return reinterpret_cast<LocalChunk*>(const_cast<char*>(static_cast<const char*>(payload)) - sizeof(LocalChunk));
  }
};
static_assert(sizeof(LocalChunk) == 64);

struct LocalQueue;

/// the lock of a local channel: held for a few dozen instructions by whoever publishes, takes
/// or releases (plugins of parallel waves, the listener's thread); uncontended it costs an
/// exchange, where a std::mutex costs two calls into the C library on every message. A solo
/// tick's thread takes none, and a thread that is not a tick thread passes the host's gate
/// first (see ChannelGate); `gate` is read only then
class ChannelLock {
 public:
  void lock(const std::shared_ptr<ChannelGate>& gate) noexcept {
    if (t_gate.solo) return;
    if (!t_gate.ticker) gate->enterOther();
    while (held_.exchange(true, std::memory_order_acquire)) {
      for (int spins = 0; held_.load(std::memory_order_relaxed); ++spins)
        if (spins > 64) std::this_thread::yield();
    }
  }
  void unlock(const std::shared_ptr<ChannelGate>& gate) noexcept {
    if (t_gate.solo) return;
    held_.store(false, std::memory_order_release);
    if (!t_gate.ticker) gate->leaveOther();
  }

 private:
  std::atomic<bool> held_{false};
};

/// up to N pointers inside the object that holds it, more on the heap: the storage of ChunkRing
/// and QueueList (a thousand cars' channels of one or two messages and queues each would
/// otherwise be as many lines more to fetch a tick)
template <class T, uint32_t N>
class InlinePointers {
 public:
  InlinePointers() = default;
  InlinePointers(const InlinePointers&) = delete;
  InlinePointers& operator=(const InlinePointers&) = delete;
  ~InlinePointers() { release(); }
  [[nodiscard]] T** data() const { return data_; }
  /// where the pointers are, when not inside it (for a prefetch), else nullptr
  [[nodiscard]] const void* outside() const { return data_ == inline_ ? nullptr : data_; }
  /// moves to `bigger` (from new[]; the caller has copied what it keeps into it)
  void adopt(T** bigger) {
    release();
    data_ = bigger;
  }
  static constexpr uint32_t kInline = N;

 private:
  void release() {
    if (data_ != inline_) delete[] data_;
  }
  T** data_{inline_};
  T* inline_[N]{};
};

/// a bounded FIFO of chunks (a queue's capacity or a channel's history): no allocation once it
/// has grown to its bound, and none at all up to two chunks; its size a power of two (a mask,
/// not a division)
class ChunkRing {
 public:
  [[nodiscard]] bool empty() const { return n_ == 0; }
  [[nodiscard]] size_t size() const { return n_; }
  LocalChunk* front() const { return buf_.data()[head_]; }
  LocalChunk* operator[](size_t i) const { return buf_.data()[(head_ + i) & mask_]; }
  void pop_front() {
    head_ = (head_ + 1) & mask_;
    --n_;
  }
  void push_back(LocalChunk* c) {
    if (n_ == mask_ + 1) grow();
    buf_.data()[(head_ + n_) & mask_] = c;
    ++n_;
  }
  void clear() { head_ = n_ = 0; }
  /// where its slots are, when not inside it (for a prefetch), else nullptr
  [[nodiscard]] const void* slots() const { return buf_.outside(); }

 private:
  [[gnu::noinline, gnu::cold]] void grow() {
    const uint32_t cap = 2 * (mask_ + 1);
    auto* b = new LocalChunk*[cap];
    for (uint32_t i = 0; i < n_; ++i) b[i] = (*this)[i];
    buf_.adopt(b);
    mask_ = cap - 1;
    head_ = 0;
  }
  InlinePointers<LocalChunk, 2> buf_;
  uint32_t head_{0}, n_{0}, mask_{decltype(buf_)::kInline - 1};
};

/// a channel's queues: up to two inside it (a car's channel has one or two subscribers)
class QueueList {
 public:
  [[nodiscard]] bool empty() const { return n_ == 0; }
  [[nodiscard]] size_t size() const { return n_; }
  LocalQueue** begin() const { return data_.data(); }
  LocalQueue** end() const { return data_.data() + n_; }
  void push_back(LocalQueue* q) {
    if (n_ == cap_) grow();
    data_.data()[n_++] = q;
  }
  void erase(LocalQueue* q) { n_ = static_cast<uint32_t>(std::remove(begin(), end(), q) - begin()); }
  /// where the list is, when not inside it (for a prefetch), else nullptr
  [[nodiscard]] const void* outside() const { return data_.outside(); }

 private:
  [[gnu::noinline, gnu::cold]] void grow() {
    auto* d = new LocalQueue*[2 * cap_];
    std::copy(begin(), end(), d);
    data_.adopt(d);
    cap_ *= 2;
  }
  InlinePointers<LocalQueue, 2> data_;
  uint32_t n_{0}, cap_{decltype(data_)::kInline};
};

/// a channel inside the host: every publisher and subscriber of (topic, type) in the process.
/// What a message touches comes first, on one line: the lock, the free chunks, the queues.
struct alignas(64) LocalChannel {
  ChannelLock m;
  uint32_t history{0};                               // the largest history of its publishers
  LocalChunk* free{nullptr};                         // chunks to loan again (a list through their headers)
  std::unique_ptr<iox::popo::UntypedPublisher> out;  // offered: subscribers in other processes
  std::unique_ptr<iox::popo::UntypedSubscriber> in;  // listened: publishers in other processes
  QueueList queues;
  // the rest, on the next lines
  ChunkRing kept;                                   // the newest `history` messages, for late subscribers
  std::atomic<uint64_t>* readers_changed{nullptr};  // the bus's, bumped when queues or out change
  std::shared_ptr<ChannelGate> gate;                // the bus's (the channel may outlive it)
  uint32_t max_size{0};                             // the largest max_size of its publishers
  uint32_t publishers{0};  // publishers in the host (none: it comes from other processes, if any)
  uint32_t out_class{0};
  int64_t out_interval_ns{0};  // offered: the least wall time between copies (0: every message)
  int64_t out_last_ns{0};      // wall time of the last copy
  bool out_short{false};       // the broker's pool ran dry once (warned)
  /// set while a queue of it wants to hear of arrivals: `in` is then pulled by the bus's
  /// listener thread the moment another process publishes, not when a subscriber next takes
  iox::popo::Listener* listener{nullptr};
  bool in_heard{false};  // `in` is attached to the listener
  std::string topic, type;
  ~LocalChannel();
};
// what a message touches of its channel (the members before `kept`) fits one line
static_assert(sizeof(uint64_t) + sizeof(LocalChunk*) + 2 * sizeof(void*) + sizeof(QueueList) <= 64);

/// holds a channel's lock for its scope
class ChannelGuard {
 public:
  explicit ChannelGuard(LocalChannel& ch) noexcept : ch_(ch) { ch_.m.lock(ch_.gate); }
  ~ChannelGuard() { ch_.m.unlock(ch_.gate); }
  ChannelGuard(const ChannelGuard&) = delete;
  ChannelGuard& operator=(const ChannelGuard&) = delete;

 private:
  LocalChannel& ch_;
};

/// a subscriber's queue in a local channel: what a take touches on one line
struct alignas(64) LocalQueue {
  /// q's size, kept with it under ch's lock and read without it: whether a take can find
  /// anything (most takes of a tick find nothing new on most channels)
  std::atomic<uint32_t> waiting{0};
  uint32_t capacity{1};
  LocalChannel* chan{nullptr};  // ch's
  ChunkRing q;
  bool notifies{false};  // notify is set
  // the rest, on the next line
  std::shared_ptr<LocalChannel> ch;
  std::function<void()> notify;  // called (under ch's lock) after a message was queued
  /// waiting = q's size (under ch's lock)
  void counted() { waiting.store(static_cast<uint32_t>(q.size()), std::memory_order_release); }
};
// what a take touches of its queue (the members before `ch`) fits one line
static_assert(2 * sizeof(uint32_t) + sizeof(LocalChannel*) + sizeof(ChunkRing) + sizeof(bool) <= 64);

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
  std::atomic<uint64_t> readers_changed{0};                             // Bus::readersChanged()
  std::shared_ptr<ChannelGate> gate = std::make_shared<ChannelGate>();  // Bus::gate(): its channels'
  std::map<uint32_t, uint32_t> room;  // offers the pools keep room for, per chunk class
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
