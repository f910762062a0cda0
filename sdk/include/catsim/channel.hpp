// Typed channels over host-owned shared memory.
//
//   auto pub = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel");
//   auto m = pub.loan();            // a chunk in shared memory, zero-initialised
//   m->linear.x = 3.0;
//   pub.publish(std::move(m));      // no copy: subscribers read this chunk
//
//   auto sub = ctx.subscribe<msg::std_msgs::Float64>("~/lead_dist");
//   while (auto r = sub.take()) use(r->data, r.info().sim_time_ns);  // r is falsy when empty
//
// Variable-length messages reserve room for their arrays at loan time and
// allocate them from the loan: `auto s = pub.loan(n * sizeof(float)); s.alloc(s->ranges, n);`
#pragma once

#include <catsim/abi.h>
#include <catsim/error.hpp>
#include <catsim/msg/core.hpp>

#include <cstddef>
#include <cstring>
#include <new>
#include <optional>
#include <string>
#include <utility>

namespace catsim::sdk {

template <msg::Message T>
class Publisher;

/// A chunk loaned from a publisher: write it, then publish it (or drop it to give it back).
template <msg::Message T>
class Loan {
 public:
  Loan(Loan&& o) noexcept
      : host_(o.host_), pub_(o.pub_), p_(std::exchange(o.p_, nullptr)), cap_(o.cap_), used_(o.used_) {}
  Loan& operator=(Loan&&) = delete;
  Loan(const Loan&) = delete;
  ~Loan() {
    if (p_) host_->discard(pub_, p_);
  }
  T* operator->() { return p_; }
  T& operator*() { return *p_; }
  T* get() { return p_; }

  /// gives `arr` room for n elements from the loan's reserve; throws Error when it is too small
  template <class E>
  E* alloc(msg::Array<E>& arr, uint32_t n) {
    E* where = static_cast<E*>(reserve(size_t{n} * sizeof(E), alignof(E)));
    for (uint32_t i = 0; i < n; ++i) new (where + i) E{};
    arr.bind(n ? where : static_cast<void*>(&arr), n);
    return where;
  }
  /// copies `s` into the loan's reserve and points `str` at it
  void assign(msg::VarString& str, std::string_view s) {
    char* where = static_cast<char*>(reserve(s.size(), 1));
    std::memcpy(where, s.data(), s.size());
    str.bind(s.empty() ? static_cast<void*>(&str) : where, static_cast<uint32_t>(s.size()));
  }

 private:
  friend class Publisher<T>;
  Loan(const catsim_host_api_t* h, void* pub, T* p, size_t cap)
      : host_(h), pub_(pub), p_(p), cap_(cap), used_(sizeof(T)) {}
  void* reserve(size_t bytes, size_t align) {
    size_t start = (used_ + align - 1) / align * align;
    if (start + bytes > cap_)
      throw Error("message of type " + std::string(msg::Traits<T>::info().name) + " needs " +
                  std::to_string(start + bytes) + " bytes but its loan holds " + std::to_string(cap_));
    used_ = start + bytes;
    return reinterpret_cast<char*>(p_) + start;
  }
  const catsim_host_api_t* host_;
  void* pub_;
  T* p_;
  size_t cap_;
  size_t used_;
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
  [[nodiscard]] bool hasSubscribers() const {
    if (host_->struct_size < offsetof(catsim_host_api_t, has_subscribers) + sizeof(host_->has_subscribers)) return true;
    return host_->has_subscribers(h_) == 1;
  }
  /// a zero-initialised chunk with `extra` bytes of room for variable arrays
  Loan<T> loan(size_t extra = 0) {
    char err[256] = {0};
    void* p = host_->loan(h_, sizeof(T) + extra, err, sizeof err);
    if (!p) throw Error(err);
    std::memset(p, 0, sizeof(T) + extra);
    return Loan<T>(host_, h_, new (p) T{}, sizeof(T) + extra);
  }
  /// publishes a loan; its chunk now belongs to the subscribers
  void publish(Loan<T>&& l) { host_->publish(h_, std::exchange(l.p_, nullptr), l.used_); }
  /// copies a fixed-size message into a chunk and publishes it
  void publish(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    auto l = loan();
    *l = value;
    publish(std::move(l));
  }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
};

/// A received message: read-only, returned to the channel when dropped.
/// An empty Received (nothing was waiting) converts to false.
template <msg::Message T>
class Received {
 public:
  Received() = default;
  Received(Received&& o) noexcept : host_(o.host_), sub_(o.sub_), p_(std::exchange(o.p_, nullptr)), info_(o.info_) {}
  Received(const Received&) = delete;
  Received& operator=(Received&& o) noexcept {
    if (this != &o) {
      reset();
      host_ = o.host_;
      sub_ = o.sub_;
      p_ = std::exchange(o.p_, nullptr);
      info_ = o.info_;
    }
    return *this;
  }
  ~Received() { reset(); }
  explicit operator bool() const { return p_ != nullptr; }
  const T* operator->() const { return p_; }
  const T& operator*() const { return *p_; }
  /// when it was published (sim time), its sequence number and size
  [[nodiscard]] const catsim_msg_info_t& info() const { return info_; }
  /// gives the chunk back now
  void reset() {
    if (p_) host_->release(sub_, std::exchange(p_, nullptr));
  }

 private:
  template <msg::Message U>
  friend class Subscriber;
  Received(const catsim_host_api_t* h, void* s, const T* p, catsim_msg_info_t i) : host_(h), sub_(s), p_(p), info_(i) {}
  const catsim_host_api_t* host_{nullptr};
  void* sub_{nullptr};
  const T* p_{nullptr};
  catsim_msg_info_t info_{};
};

/// Receives messages of type T from one channel, oldest first.
template <msg::Message T>
class Subscriber {
 public:
  Subscriber() = default;
  Subscriber(const catsim_host_api_t* host, void* handle) : host_(host), h_(handle) {}
  [[nodiscard]] bool valid() const { return h_ != nullptr; }

  /// the oldest waiting message; an empty Received when none is waiting
  Received<T> take() {
    const void* p = nullptr;
    catsim_msg_info_t info{};
    if (host_->take(h_, &p, &info) != 1) return {};
    return Received<T>(host_, h_, static_cast<const T*>(p), info);
  }
  /// drains the queue and returns the newest message (empty when none waited)
  Received<T> takeLatest() {
    Received<T> last;
    while (auto r = take()) last = std::move(r);
    return last;
  }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
};

/// Publishes messages of a type known only at run time (players, bridges).
class RawPublisher {
 public:
  RawPublisher() = default;
  RawPublisher(const catsim_host_api_t* host, void* handle, const msg::TypeInfo* type)
      : host_(host), h_(handle), type_(type) {}
  [[nodiscard]] const msg::TypeInfo& type() const { return *type_; }
  /// `size` bytes of shared memory for one message in chunk layout; throws Error when refused
  void* loan(size_t size) {
    char err[256] = {0};
    void* p = host_->loan(h_, size, err, sizeof err);
    if (!p) throw Error(err);
    return p;
  }
  void publish(void* payload, size_t used) { host_->publish(h_, payload, used); }
  void discard(void* payload) { host_->discard(h_, payload); }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
  const msg::TypeInfo* type_{nullptr};
};

/// A received message of a type known only at run time (see RawSubscriber).
class RawReceived {
 public:
  RawReceived() = default;
  RawReceived(const catsim_host_api_t* h, void* s, const void* p, catsim_msg_info_t i)
      : host_(h), sub_(s), p_(p), info_(i) {}
  RawReceived(RawReceived&& o) noexcept
      : host_(o.host_), sub_(o.sub_), p_(std::exchange(o.p_, nullptr)), info_(o.info_) {}
  RawReceived(const RawReceived&) = delete;
  RawReceived& operator=(RawReceived&&) = delete;
  ~RawReceived() {
    if (p_) host_->release(sub_, p_);
  }
  explicit operator bool() const { return p_ != nullptr; }
  /// the message in chunk layout (decode with msg::TypeInfo, see catsim/msg/codec.hpp)
  [[nodiscard]] const void* data() const { return p_; }
  [[nodiscard]] const catsim_msg_info_t& info() const { return info_; }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* sub_{nullptr};
  const void* p_{nullptr};
  catsim_msg_info_t info_{};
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
  RawReceived take() {
    const void* p = nullptr;
    catsim_msg_info_t info{};
    if (host_->take(h_, &p, &info) != 1) return {};
    return RawReceived(host_, h_, p, info);
  }

 private:
  const catsim_host_api_t* host_{nullptr};
  void* h_{nullptr};
  const msg::TypeInfo* type_{nullptr};
  std::string topic_;
};

}  // namespace catsim::sdk
