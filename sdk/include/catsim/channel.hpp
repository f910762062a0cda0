// Typed channels over host-owned shared memory.
//
//   auto pub = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel");
//   auto m = pub.loan();            // a chunk in shared memory, zero-initialised
//   m->linear.x = 3.0;
//   pub.publish(std::move(m));      // no copy: subscribers read this chunk
//
//   auto sub = ctx.subscribe<msg::std_msgs::Float64>("~/lead_dist");
//   while (auto r = sub.take()) use(r->data, r.info().simTime());  // r is falsy when empty
//
// Variable-length messages reserve room for their arrays at loan time and
// allocate them from the loan: `auto s = pub.loan(n * sizeof(float)); s.alloc(s->ranges, n);`
//
// Channels of a type known only at run time (recorders, players, bridges) use
// RawPublisher / RawSubscriber with a msg::TypeInfo.
#pragma once

#include <catsim/abi.h>
#include <catsim/error.hpp>
#include <catsim/msg/core.hpp>

#include <chrono>
#include <cstddef>
#include <cstring>
#include <new>
#include <string>
#include <type_traits>
#include <utility>

namespace catsim::sdk {

/// What travels with every received message.
struct MessageInfo {
  int64_t sim_time_ns{0};  ///< sim time at which it was published; < 0 from a process that has no sim time
  uint64_t seq{0};         ///< per-publisher sequence number, from 0
  uint32_t size{0};        ///< bytes of its chunk in use

  /// false for a message from another process that knows no sim time (a tool's pub)
  [[nodiscard]] bool hasSimTime() const { return sim_time_ns >= 0; }
  [[nodiscard]] double simTime() const { return static_cast<double>(sim_time_ns) * 1e-9; }
  static MessageInfo from(const catsim_msg_info_t& c) { return {c.sim_time_ns, c.seq, c.size}; }
};

namespace detail {
/// a chunk taken from a subscriber: given back to the channel when dropped
class Taken {
 public:
  Taken() = default;
  Taken(const catsim_host_api_t* h, void* s, const void* p, const catsim_msg_info_t& i)
      : p_(p), host_(h), sub_(s), info_(MessageInfo::from(i)) {}
  /// a copy already given back (take_copy): nothing to release
  Taken(const void* copy, const catsim_msg_info_t& i) : p_(copy), info_(MessageInfo::from(i)) {}
  Taken(Taken&& o) noexcept : p_(std::exchange(o.p_, nullptr)), host_(o.host_), sub_(o.sub_), info_(o.info_) {}
  Taken& operator=(Taken&& o) noexcept {
    if (this != &o) {
      reset();
      host_ = o.host_;
      sub_ = o.sub_;
      p_ = std::exchange(o.p_, nullptr);
      info_ = o.info_;
    }
    return *this;
  }
  Taken(const Taken&) = delete;
  Taken& operator=(const Taken&) = delete;
  ~Taken() { reset(); }
  explicit operator bool() const { return p_ != nullptr; }
  /// when it was published (sim time), its sequence number and size
  [[nodiscard]] const MessageInfo& info() const { return info_; }
  /// gives the chunk back now
  void reset() {
    if (p_ && host_) host_->release(sub_, p_);
    p_ = nullptr;
  }

 protected:
  /// an empty Taken now holds a copy at `copy` (take_copy filled it): nothing to release
  void holdCopy(const void* copy, const catsim_msg_info_t& i) {
    p_ = copy;
    info_ = MessageInfo::from(i);
  }
  const void* p_{nullptr};

 private:
  const catsim_host_api_t* host_{nullptr};
  void* sub_{nullptr};
  MessageInfo info_{};
};

/// takes the oldest waiting chunk of a subscription (an empty Taken when none waits)
inline Taken take(const catsim_host_api_t* host, void* sub) {
  const void* p = nullptr;
  catsim_msg_info_t info{};
  if (!host || host->take(sub, &p, &info) != 1) return {};
  return Taken(host, sub, p, info);
}

/// takes the oldest chunk, waiting up to `timeout` for one to arrive (a host before plugin
/// API 1.2 cannot wait: a take, then an empty Taken)
inline Taken waitFor(const catsim_host_api_t* host, void* sub, std::chrono::nanoseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (Taken t = take(host, sub)) return t;
    if (!host || !CATSIM_ABI_HAS(host, catsim_host_api_t, wait)) return {};
    auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || host->wait(sub, left.count()) == 0) return take(host, sub);
  }
}

/// a loaned chunk: given back to the channel unless published
class Loaned {
 public:
  Loaned(const catsim_host_api_t* h, void* pub, void* p, size_t cap) : host_(h), pub_(pub), p_(p), cap_(cap) {}
  Loaned(Loaned&& o) noexcept
      : host_(o.host_), pub_(o.pub_), p_(std::exchange(o.p_, nullptr)), cap_(o.cap_), used_(o.used_) {}
  Loaned& operator=(Loaned&&) = delete;
  Loaned(const Loaned&) = delete;
  ~Loaned() {
    if (p_) host_->discard(pub_, p_);
  }
  /// bytes the chunk holds
  [[nodiscard]] size_t capacity() const { return cap_; }

 protected:
  void publishUsed(size_t used) { host_->publish(pub_, std::exchange(p_, nullptr), used); }
  const catsim_host_api_t* host_;
  void* pub_;
  void* p_;
  size_t cap_;
  size_t used_{0};
};

/// a chunk of `size` bytes from a publisher; throws Error with the host's reason
inline void* loanChunk(const catsim_host_api_t* host, void* pub, size_t size) {
  char err[CATSIM_ERROR_LENGTH];  // not zeroed: a loan is on every message's path
  err[0] = '\0';
  void* p = host->loan(pub, size, err, sizeof err);
  if (!p) throw Error(err);
  return p;
}

inline bool hasSubscribers(const catsim_host_api_t* host, void* pub) {
  if (!CATSIM_ABI_HAS(host, catsim_host_api_t, has_subscribers)) return true;  // an old host: assume someone listens
  return host->has_subscribers(pub) == 1;
}
}  // namespace detail

template <msg::Message T>
class Publisher;

/// A chunk loaned from a publisher: write it, then publish it (or drop it to give it back).
template <msg::Message T>
class Loan : public detail::Loaned {
 public:
  T* operator->() { return static_cast<T*>(p_); }
  T& operator*() { return *static_cast<T*>(p_); }
  T* get() { return static_cast<T*>(p_); }

  /// gives `arr` room for n elements from the loan's reserve; throws Error when it is too small
  template <class E>
  E* alloc(msg::Array<E>& arr, uint32_t n) {
    E* where = static_cast<E*>(reserve(size_t{n} * sizeof(E), alignof(E)));
    for (uint32_t i = 0; i < n; ++i) new (where + i) E{};
    arr.bind(n ? where : static_cast<void*>(&arr), n);
    return where;
  }
  /// fills the loan with a whole message laid out as a chunk is (each array's offset
  /// relative to itself, as catsim::world::encode lays one out); throws Error when it does not fit
  void copyFrom(const void* image, size_t n) {
    if (n > cap_)
      throw Error("message of type " + std::string(msg::Traits<T>::info().name) + " needs " + std::to_string(n) +
                  " bytes but its loan holds " + std::to_string(cap_));
    std::memcpy(p_, image, n);
    used_ = n;
  }
  /// copies `s` into the loan's reserve and points `str` at it
  void assign(msg::VarString& str, std::string_view s) {
    char* where = static_cast<char*>(reserve(s.size(), 1));
    std::memcpy(where, s.data(), s.size());
    str.bind(s.empty() ? static_cast<void*>(&str) : where, static_cast<uint32_t>(s.size()));
  }

 private:
  friend class Publisher<T>;
  Loan(const catsim_host_api_t* h, void* pub, T* p, size_t cap) : Loaned(h, pub, p, cap) { used_ = sizeof(T); }
  void* reserve(size_t bytes, size_t align) {
    size_t start = (used_ + align - 1) / align * align;
    if (start + bytes > cap_)
      throw Error("message of type " + std::string(msg::Traits<T>::info().name) + " needs " +
                  std::to_string(start + bytes) + " bytes but its loan holds " + std::to_string(cap_));
    used_ = start + bytes;
    return static_cast<char*>(p_) + start;
  }
  void publish() { publishUsed(used_); }
};

/// Publishes messages of type T on one channel.
template <msg::Message T>
class Publisher {
 public:
  Publisher() = default;
  Publisher(const catsim_host_api_t* host, void* handle) : host_(host), h_(handle) {}
  [[nodiscard]] bool valid() const { return h_ != nullptr; }

  /// true when anything subscribes (another plugin, a tool, a recorder): a
  /// costly message nobody reads need not be built
  [[nodiscard]] bool hasSubscribers() const { return detail::hasSubscribers(host_, h_); }
  /// a zero-initialised chunk with `extra` bytes of room for variable arrays
  Loan<T> loan(size_t extra = 0) {
    void* p = detail::loanChunk(host_, h_, sizeof(T) + extra);
    if constexpr (std::is_trivially_copyable_v<T>) {
      // a copy of the default message, its padding zero (a static object's): one pass over
      // the chunk, where zeroing it and then constructing T on it wrote an Odometry three times
      static const T kDefault{};
      std::memcpy(p, &kDefault, sizeof(T));
      if (extra) std::memset(static_cast<char*>(p) + sizeof(T), 0, extra);
      return Loan<T>(host_, h_, std::launder(static_cast<T*>(p)), sizeof(T) + extra);
    } else {
      std::memset(p, 0, sizeof(T) + extra);
      return Loan<T>(host_, h_, new (p) T{}, sizeof(T) + extra);
    }
  }
  /// publishes a loan; its chunk now belongs to the subscribers
  void publish(Loan<T>&& l) { l.publish(); }
  /// copies a fixed-size message into a chunk and publishes it (one call into the host)
  void publish(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (CATSIM_ABI_HAS(host_, catsim_host_api_t, publish_copy)) {
      char err[CATSIM_ERROR_LENGTH];  // not zeroed: on every message's path
      err[0] = '\0';
      if (host_->publish_copy(h_, &value, sizeof(T), err, sizeof err) != 0) throw Error(err);
      return;
    }
    auto l = loan();
    *l = value;
    publish(std::move(l));
  }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
};

template <msg::Message T>
class Subscriber;

/// messages of at most this many bytes and no variable arrays are taken as a copy (take and
/// release in one call into the host); larger ones are read in place, in their chunk
inline constexpr size_t kCopiedMessageBytes = 256;

/// A received message: read-only, returned to the channel when dropped (a small one is a copy,
/// returned at once). An empty Received (nothing was waiting) converts to false.
template <msg::Message T>
class Received : public detail::Taken {
 public:
  Received() = default;
  explicit Received(detail::Taken&& t) : Taken(std::move(t)) {}
  Received(Received&& o) noexcept : Taken(std::move(o)) { adopt(o); }
  Received& operator=(Received&& o) noexcept {
    if (this != &o) {
      Taken::operator=(std::move(o));
      adopt(o);
    }
    return *this;
  }
  const T* operator->() const { return static_cast<const T*>(p_); }
  const T& operator*() const { return *static_cast<const T*>(p_); }

 private:
  friend class Subscriber<T>;
  void holdCopy(const catsim_msg_info_t& i) { Taken::holdCopy(copy_, i); }
  static constexpr bool kCopies = sizeof(T) <= kCopiedMessageBytes;
  // a copy moves with the Received that holds it
  void adopt(const Received& o) {
    if (kCopies && p_ == static_cast<const void*>(o.copy_)) {
      std::memcpy(copy_, o.copy_, sizeof(T));
      p_ = copy_;
    }
  }
  alignas(T) unsigned char copy_[kCopies ? sizeof(T) : 1];
};

/// Receives messages of type T from one channel, oldest first.
template <msg::Message T>
class Subscriber {
 public:
  Subscriber() = default;
  Subscriber(const catsim_host_api_t* host, void* handle)
      : host_(host),
        h_(handle),
        copies_(Received<T>::kCopies && host && !msg::Traits<T>::info().isVariable() &&
                CATSIM_ABI_HAS(host, catsim_host_api_t, take_copy)) {}
  [[nodiscard]] bool valid() const { return h_ != nullptr; }

  /// the oldest waiting message; an empty Received when none is waiting
  Received<T> take() {
    if (copies_) [[likely]]
      return copied(0);
    return takeChunk();
  }
  /// drains the queue and returns the newest message (empty when none waited)
  Received<T> takeLatest() {
    if (copies_) [[likely]]
      return copied(1);
    return takeLatestChunk();
  }
  /// the oldest message, waiting up to `timeout` of wall time for one to arrive (from the host
  /// or another process) without polling; empty at the timeout or when the run is stopping.
  /// For a plugin that waits on another process in lock step (external_sync).
  Received<T> waitFor(std::chrono::nanoseconds timeout) { return Received<T>(detail::waitFor(host_, h_, timeout)); }

 private:
  // a small message's take is a copy made in one call (inline: the caller keeps the copy in its
  // own frame and reads what it needs of it); a chunk's, out of line
  [[gnu::always_inline]] Received<T> copied(int latest) {
    Received<T> r;
    catsim_msg_info_t info{};
    if (host_->take_copy(h_, r.copy_, sizeof(T), latest, &info) == 1) r.holdCopy(info);
    return r;
  }
  [[gnu::noinline]] Received<T> takeChunk() { return Received<T>(detail::take(host_, h_)); }
  [[gnu::noinline]] Received<T> takeLatestChunk() {
    Received<T> last;
    while (auto r = takeChunk()) last = std::move(r);
    return last;
  }
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
  bool copies_{false};  // a small type of fixed size, and a host that copies (plugin API 1.3)
};

/// A chunk loaned from a RawPublisher: fill `size` bytes in chunk layout, then publish.
class RawLoan : public detail::Loaned {
 public:
  using Loaned::Loaned;
  [[nodiscard]] void* data() { return p_; }

 private:
  friend class RawPublisher;
  void publish(size_t used) { publishUsed(used); }
};

/// Publishes messages of a type known only at run time (players, bridges).
class RawPublisher {
 public:
  RawPublisher() = default;
  RawPublisher(const catsim_host_api_t* host, void* handle, const msg::TypeInfo* type)
      : host_(host), h_(handle), type_(type) {}
  /// false for a default-made one (no channel)
  [[nodiscard]] bool valid() const { return h_ != nullptr; }
  [[nodiscard]] const msg::TypeInfo& type() const { return *type_; }
  [[nodiscard]] bool hasSubscribers() const { return detail::hasSubscribers(host_, h_); }
  /// `size` bytes of shared memory for one message in chunk layout; throws Error when refused
  RawLoan loan(size_t size) { return RawLoan(host_, h_, detail::loanChunk(host_, h_, size), size); }
  /// publishes the first `used` bytes of a loan
  void publish(RawLoan&& l, size_t used) { l.publish(used); }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
  const msg::TypeInfo* type_{nullptr};
};

/// A received message of a type known only at run time (see RawSubscriber).
class RawReceived : public detail::Taken {
 public:
  RawReceived() = default;
  explicit RawReceived(detail::Taken&& t) : Taken(std::move(t)) {}
  /// the message in chunk layout (decode with its msg::TypeInfo, see catsim/msg/wire.hpp and text.hpp)
  [[nodiscard]] const void* data() const { return p_; }
};

/// Receives messages whose type is known only at run time (recorders, bridges).
class RawSubscriber {
 public:
  RawSubscriber() = default;
  RawSubscriber(const catsim_host_api_t* host, void* handle, const msg::TypeInfo* type, std::string topic)
      : host_(host), h_(handle), type_(type), topic_(std::move(topic)) {}
  [[nodiscard]] const msg::TypeInfo& type() const { return *type_; }
  [[nodiscard]] const std::string& topic() const { return topic_; }
  /// the oldest waiting message; empty when none waits
  RawReceived take() { return RawReceived(detail::take(host_, h_)); }
  /// the oldest message, waiting up to `timeout` for one (as Subscriber::waitFor)
  RawReceived waitFor(std::chrono::nanoseconds timeout) { return RawReceived(detail::waitFor(host_, h_, timeout)); }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
  const msg::TypeInfo* type_{nullptr};
  std::string topic_;
};

}  // namespace catsim::sdk
