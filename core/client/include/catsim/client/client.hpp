// The kernel's one face for tools: attach to the running host from another
// process, list its topics, subscribe and publish raw messages, build a message
// from text, and leave by the one exit rule. Tools include this and the SDK,
// nothing else of core/.
//
//   catsim::client::Session s("catsim_mytool");                 // throws catsim::Error: no host
//   auto topics = s.topics();                                   // name -> type, publishers, ...
//   auto sub = s.subscribe("/ego/vel", *catsim::msg::findType(topics.at("/ego/vel").type));
//   while (s.hostRunning()) if (auto m = sub.take()) use(m.data(), m.info().sim_time_ns);
//   catsim::client::exit(0);
#pragma once

#include <catsim/channel.hpp>
#include <catsim/error.hpp>
#include <catsim/msg/core.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace catsim::client {

/// the host's reserved topics a tool may use: simulation time, and the host's control
/// (catsim_msgs/Control: pause, resume, step, rtf)
extern const char* const kClockTopic;
extern const char* const kControlTopic;

/// one topic of the running host: from its graph, or offered by another process
struct Topic {
  std::string name, type;
  uint32_t max_size{0};  ///< bytes of one message; 0: unknown (offered by another process)
  std::vector<std::string> publishers, subscribers;
  bool in_graph{false};  ///< the host declared it (else only another process offers it)
};

class Session;

/// a received message in chunk layout, given back to its channel when dropped
class Message {
 public:
  Message() = default;
  Message(Message&& o) noexcept;
  Message& operator=(Message&& o) noexcept;
  Message(const Message&) = delete;
  Message& operator=(const Message&) = delete;
  ~Message();
  explicit operator bool() const { return p_ != nullptr; }
  [[nodiscard]] const void* data() const { return p_; }
  /// publish sim time (< 0 from a process without sim time), sequence, bytes in use
  [[nodiscard]] const sdk::MessageInfo& info() const { return info_; }
  struct Sub;  ///< the channel it came from (opaque)

 private:
  friend class Subscriber;
  Message(Sub* s, const void* p, sdk::MessageInfo i) : sub_(s), p_(p), info_(i) {}
  Sub* sub_{nullptr};
  const void* p_{nullptr};
  sdk::MessageInfo info_{};
};

/// receives one channel of the host
class Subscriber {
 public:
  Subscriber();
  Subscriber(Subscriber&&) noexcept;
  Subscriber& operator=(Subscriber&&) noexcept;
  ~Subscriber();
  /// the oldest waiting message; empty when none waits. A chunk whose layout does not
  /// fit its type (a damaged or hostile publisher) is dropped and counted in malformed().
  Message take();
  /// the oldest message, waiting up to `timeout` for one to arrive (woken as it comes, no
  /// polling); empty at the timeout or when a stop was requested (Ctrl-C)
  Message waitFor(std::chrono::nanoseconds timeout);
  [[nodiscard]] uint64_t malformed() const { return malformed_; }

 private:
  friend class Session;
  friend class Controller;
  friend class Waiter;
  std::unique_ptr<Message::Sub> impl_;
  const msg::TypeInfo* type_{nullptr};
  uint64_t malformed_{0};
};

/// Wakes a tool that reads many channels when a message arrives on any of them, when
/// another of its threads calls wake(), or when a stop is asked: one wait instead of a
/// polling loop.
///
///   client::Waiter w;
///   for (auto& s : subs) w.add(s);
///   while (!client::stopRequested()) {
///     for (auto& s : subs) while (auto m = s.take()) use(m);
///     w.wait(std::chrono::seconds(1));   // returns as soon as anything more arrives
///   }
class Waiter {
 public:
  Waiter();
  ~Waiter();
  Waiter(const Waiter&) = delete;
  Waiter& operator=(const Waiter&) = delete;
  /// wakes this waiter whenever a message arrives for `s` (a subscriber wakes the last
  /// waiter it was added to; it must outlive neither)
  void add(Subscriber& s);
  /// wakes wait() from any thread
  void wake();
  /// waits until something arrived or wake() was called since the last wait, a stop was
  /// asked, or `timeout`; true unless it timed out. When the broker could not watch a
  /// subscriber for this process (more than 128 channels), it waits at most 1 ms.
  bool wait(std::chrono::nanoseconds timeout);
  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

/// publishes onto one channel of the host
class Publisher {
 public:
  Publisher();
  Publisher(Publisher&&) noexcept;
  Publisher& operator=(Publisher&&) noexcept;
  ~Publisher();
  /// `size` bytes of shared memory (chunk layout); throws catsim::Error when none is free
  void* loan(size_t size);
  /// publishes a loan (no sim time: the host stamps it with the tick that takes it)
  void publish(void* payload, size_t used);
  /// true while anything subscribes
  [[nodiscard]] bool hasSubscribers() const;

 private:
  friend class Session;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string topic_;
};

/// A tool attached to the running host's channels.
class Session {
 public:
  /// attaches as "<tool>_<pid>" (a tool not named catsim-...: "catsimx_<tool>_<pid>", whose
  /// files the next catsim process removes if this one is killed); throws catsim::Error (one
  /// line) when no host runs
  explicit Session(const std::string& tool);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// every topic of the running host (its graph, waiting up to `wait` for it) plus
  /// what other processes offer
  std::map<std::string, Topic> topics(std::chrono::milliseconds wait = std::chrono::milliseconds(1500));
  /// waits (up to `timeout`) until a host publishes its graph again, as it does when its
  /// topics change: then topics() has the news
  void waitForGraph(std::chrono::milliseconds timeout);
  /// a subscriber keeping the newest few messages (16; 4 of messages above 64 KiB; the
  /// oldest are dropped beyond): what the host keeps room for, so a tool that stops reading
  /// never starves it. `max_size` (from topics()) picks the queue; 0: the type's fixed size.
  /// `history`: up to that many of the newest messages the channel keeps for late joiners
  /// (/clock keeps one: a tool sees the time at once, also while the host is paused)
  /// `max_hz` > 0: at most that many messages per second of wall time are copied out of the host
  /// for this channel (a viewer of point clouds at 40x real time), unless another tool wants them all
  Subscriber subscribe(const std::string& topic, const msg::TypeInfo& type, uint32_t max_size = 0, uint32_t history = 0,
                       uint32_t max_hz = 0);
  /// a publisher; throws catsim::Error for a name or type iceoryx cannot take
  Publisher advertise(const std::string& topic, const msg::TypeInfo& type);
  /// true while the host (its broker) runs
  [[nodiscard]] bool hostRunning() const;

 private:
  friend class Controller;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A controller in a process of its own, in lock step with the host: the scenario gives its
/// robot a lock-step entry (a plugin that speaks the protocol of <catsim/lockstep.hpp>), and
/// each of its periods the host waits until the controller says done
/// (or a timeout passes).
///
///   catsim::client::Controller c("ego");                                  // attaches
///   auto vel = c.session().subscribe("/ego/vel", catsim::msg::Traits<Twist>::info());
///   auto cmd = c.session().advertise("/ego/cmd_vel", catsim::msg::Traits<Twist>::info());
///   while (auto t = c.next()) {        // the host's period at sim time *t (ns)
///     while (auto m = vel.take()) ...  // everything published before the period
///     ... cmd.publish(...);
///     c.done();                        // the host goes on
///   }
class Controller {
 public:
  /// attaches as `tool` for `robot` (the robot of its lock-step entry); throws catsim::Error
  explicit Controller(const std::string& robot, const std::string& tool = "catsim_controller");
  ~Controller();
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  [[nodiscard]] Session& session() { return *session_; }
  /// waits for the host's next period: its sim time (ns); nullopt when the host ended, a
  /// signal arrived or `timeout` passed
  std::optional<int64_t> next(std::chrono::milliseconds timeout = std::chrono::hours(1));
  /// this period's outputs are published: the host may go on
  void done();

 private:
  std::unique_ptr<Session> session_;
  Subscriber tick_;
  Publisher done_;
  int64_t period_{-1}, time_ns_{0};
};

/// a message of `type` from YAML text ("{linear: {x: 1.0}}") in chunk layout (8-byte
/// aligned); `size` receives its bytes. Throws catsim::Error naming the field.
std::vector<uint64_t> messageFromYaml(const msg::TypeInfo& type, const std::string& yaml, size_t* size);

/// the common start of a tool: its arguments (argv[1..]); prints `usage` and exits for
/// --help / -h (status 0) or, unless `none_is_fine` (a tool whose bare call means something,
/// as catsim-view's attaching to the running host), no arguments (status 2); from now on
/// Ctrl-C and SIGTERM set stopRequested() instead of killing the tool
std::vector<std::string> startTool(int argc, char** argv, const char* usage, bool none_is_fine = false);
/// true once Ctrl-C or SIGTERM arrived (the tool finishes what it does and leaves)
bool stopRequested();

/// the one way a tool leaves: flushes, then exits cleanly while the host runs (the broker
/// unregisters the tool) or at once when the host is gone (a client of a dead broker must
/// not try to unregister)
[[noreturn]] void exit(int code);

}  // namespace catsim::client
