#include <catsim/client/client.hpp>

#include "../host/isolate.hpp"

#include "../bus/bus.hpp"
#include "../bus/limits.hpp"
#include "../bus/protocol.hpp"
#include "../config/msg_yaml.hpp"

#include <catsim/lockstep.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/wire.hpp>

#include <iceoryx_hoofs/error_handling/error_handling.hpp>

#include <semaphore.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

#include <thread>

namespace catsim::client {

namespace {
std::atomic<bool> g_stop{false};
sem_t g_stop_sem;  // posted by the signal handler (sem_post is async-signal-safe)

/// the waits to wake at a stop: a thread, started with the first wait, turns the signal's
/// post into their notifications (a condition variable cannot be notified from a handler)
struct StopWakers {
  std::mutex m;
  std::map<uint64_t, std::function<void()>> wakers;
  uint64_t next{0};
  static StopWakers& get() {
    static StopWakers* w = [] {
      auto* s = new StopWakers();  // never destroyed: its thread may outlive static destruction
      ::sem_init(&g_stop_sem, 0, 0);
      std::thread([s] {
        while (::sem_wait(&g_stop_sem) != 0) {
        }
        std::lock_guard<std::mutex> g(s->m);
        for (auto& [id, fn] : s->wakers) fn();
      }).detach();
      return s;
    }();
    return *w;
  }
  uint64_t add(std::function<void()> fn) {
    std::lock_guard<std::mutex> g(m);
    wakers.emplace(next, std::move(fn));
    return next++;
  }
  void remove(uint64_t id) {
    std::lock_guard<std::mutex> g(m);
    wakers.erase(id);
  }
};

void onStopSignal(int) {
  g_stop = true;
  static std::atomic<bool> posted{false};
  if (!posted.exchange(true)) ::sem_post(&g_stop_sem);
}
}  // namespace

struct Waiter::Impl {
  std::mutex m;
  std::condition_variable cv;
  bool woken{false};
  bool unheard{false};  // a subscriber whose arrivals the broker does not report
  uint64_t stop_id;
  Impl() : stop_id(StopWakers::get().add([this] { notify(); })) {}
  ~Impl() { StopWakers::get().remove(stop_id); }
  void notify() {
    {
      std::lock_guard<std::mutex> g(m);
      woken = true;
    }
    cv.notify_all();
  }
};

struct Message::Sub {
  std::unique_ptr<core::Bus::Sub> sub;
  // waitFor(): woken by the bus's listener when a message arrives; so is a Waiter it joined
  std::mutex m;
  std::condition_variable cv;
  bool arrived{false}, hooked{false}, heard{false};
  std::shared_ptr<Waiter::Impl> waiter;
  uint64_t stop_id{0};
  bool stop_hooked{false};
  ~Sub() {
    sub.reset();  // no arrival calls back once the rest goes
    if (stop_hooked) StopWakers::get().remove(stop_id);
  }
  /// under m: arrivals call back from now on
  void hook() {
    if (hooked) return;
    hooked = true;
    stop_id = StopWakers::get().add([this] {
      { std::lock_guard<std::mutex> g(m); }
      cv.notify_all();
    });
    stop_hooked = true;
    heard = sub->onArrival([this] {
      std::shared_ptr<Waiter::Impl> w;
      {
        std::lock_guard<std::mutex> g(m);
        arrived = true;
        w = waiter;
      }
      cv.notify_all();
      if (w) w->notify();
    });
  }
};

Waiter::Waiter() : impl_(std::make_shared<Impl>()) {}
Waiter::~Waiter() = default;

void Waiter::add(Subscriber& s) {
  if (!s.impl_) return;
  auto& sub = *s.impl_;
  std::lock_guard<std::mutex> lock(sub.m);
  sub.waiter = impl_;
  sub.hook();
  if (!sub.heard) impl_->unheard = true;
}

void Waiter::wake() {
  impl_->notify();
}

bool Waiter::wait(std::chrono::nanoseconds timeout) {
  auto& w = *impl_;
  std::unique_lock<std::mutex> lock(w.m);
  if (w.unheard) timeout = std::min<std::chrono::nanoseconds>(timeout, std::chrono::milliseconds(1));
  bool woke = w.cv.wait_for(lock, timeout, [&] { return w.woken || stopRequested(); });
  w.woken = false;
  return woke;
}

Message::Message(Message&& o) noexcept : sub_(o.sub_), p_(std::exchange(o.p_, nullptr)), info_(o.info_) {}
Message& Message::operator=(Message&& o) noexcept {
  if (this != &o) {
    if (p_) sub_->sub->release(p_);
    sub_ = o.sub_;
    p_ = std::exchange(o.p_, nullptr);
    info_ = o.info_;
  }
  return *this;
}
Message::~Message() {
  if (p_) sub_->sub->release(p_);
}

Subscriber::Subscriber() = default;
Subscriber::Subscriber(Subscriber&&) noexcept = default;
Subscriber& Subscriber::operator=(Subscriber&&) noexcept = default;
Subscriber::~Subscriber() = default;

Message Subscriber::waitFor(std::chrono::nanoseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto m = take()) return m;
    if (!impl_) return {};
    auto& s = *impl_;
    std::unique_lock<std::mutex> lock(s.m);
    if (!s.hooked) {
      s.hook();
      lock.unlock();
      continue;  // what came before the hook
    }
    // a subscriber the broker does not report (its listener is full) is looked at every ms
    auto until =
        s.heard ? deadline : std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(1));
    if (!s.cv.wait_until(lock, until, [&] { return s.arrived || stopRequested(); })) {
      if (until < deadline) continue;
      return take();
    }
    s.arrived = false;
    if (stopRequested()) return take();
  }
}

Message Subscriber::take() {
  for (;;) {
    const void* p = nullptr;
    core::ChunkMeta m;
    if (!impl_ || !impl_->sub->take(&p, &m)) return {};
    if (msg::validateLayout(*type_, p, m.used)) return Message(impl_.get(), p, {m.sim_time_ns, m.seq, m.used});
    impl_->sub->release(p);
    ++malformed_;
  }
}

struct Publisher::Impl {
  std::unique_ptr<core::Bus::Pub> pub;
};
Publisher::Publisher() = default;
Publisher::Publisher(Publisher&&) noexcept = default;
Publisher& Publisher::operator=(Publisher&&) noexcept = default;
Publisher::~Publisher() = default;

void* Publisher::loan(size_t size) {
  auto p = impl_->pub->loan(static_cast<uint32_t>(size));
  if (!p) throw Error(topic_ + ": " + p.why());
  return *p;
}
void Publisher::publish(void* payload, size_t used) {
  impl_->pub->publish(payload, static_cast<uint32_t>(used), -1);
}
bool Publisher::hasSubscribers() const {
  return impl_->pub->hasSubscribers();
}

struct Session::Impl {
  std::unique_ptr<core::Bus> bus;
  std::unique_ptr<core::Bus::Sub> graph;     // made once: every new port is a request to the broker
  std::unique_ptr<core::Bus::Pub> requests;  // asks the host to offer or listen on a channel
  std::string runtime;
  std::map<int64_t, core::Graph> graphs;  // the newest graph of each host on the broker
  /// the host's channels are local until a process asks: "offer" (this one subscribes) or
  /// "listen" (it publishes); the host answers within a millisecond, the broker connects
  /// the ports within its discovery period
  void request(const char* op, const std::string& topic, const std::string& type, uint32_t max_hz = 0) {
    // the first waits (up to a second) for the hosts to connect to this tool's requests, so
    // none is lost; later ones go straight out
    if (!requests_heard) {
      auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      while (!requests->hasSubscribers() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      requests_heard = true;
    }
    core::sendRequest(*requests, op, topic, type, runtime, max_hz);
  }
  bool requests_heard{false};
  ~Impl() {
    graph.reset();  // no arrival calls back into what goes next
    requests.reset();
  }
  // a wait for the next graph: woken as one arrives
  std::mutex graph_m;
  std::condition_variable graph_cv;
  bool graph_arrived{false}, graph_hooked{false}, graph_heard{false};
  /// waits until a graph arrives (or `deadline`); the first call hooks the arrivals
  void waitGraph(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(graph_m);
    if (!graph_hooked) {
      graph_hooked = true;
      graph_heard = graph->onArrival([this] {
        {
          std::lock_guard<std::mutex> g(graph_m);
          graph_arrived = true;
        }
        graph_cv.notify_all();
      });
      return;  // what came before the hook: taken by the caller first
    }
    // unheard (the listener is full): looked at every 2 ms
    auto until =
        graph_heard ? deadline : std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(2));
    graph_cv.wait_until(lock, until, [&] { return graph_arrived; });
    graph_arrived = false;
  }
};

namespace {
std::string g_tool = "catsim";                     // the tool's name, for the lines iceoryx's failures become
iox::cxx::GenericRAII* g_error_handler = nullptr;  // a global, so leak checkers see it held
std::thread::id g_tool_thread;                     // the thread that attached (the tool's own)

/// iceoryx's failures in a tool: with the host gone (the common case: it stopped while the
/// tool made a request) the tool leaves as it would have on its next check; otherwise one
/// line of ours, then the process ends (iceoryx cannot go on after a severe error)
void onIceoryxError(const iox::Error e, std::function<void()>, const iox::ErrorLevel level) {
  if (!core::brokerRunning() && std::this_thread::get_id() != g_tool_thread) {
    // the arrivals' listener thread, whose wait the ending broker took away: it rests, and
    // the tool sees the host gone on its own and ends as it does (a recorder closes its bag);
    // should the tool be leaving meanwhile (waiting for this thread), this thread ends it
    for (;;) {
      if (int code = core::exitingWith(); code >= 0) {
        core::emergencyCleanup();
        std::_Exit(code);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  // a request the broker refused as it shuts down (the host ending while the tool asked for a
  // channel): once the broker is gone, that was the host's end, not a failure
  if (level != iox::ErrorLevel::MODERATE && std::strstr(iox::ErrorHandler::toString(e), "RUNTIME_ROUDI_")) {
    for (int i = 0; i < 150 && core::brokerRunning(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!core::brokerRunning()) {
    std::fprintf(stderr, "%s: the host has stopped\n", g_tool.c_str());
    std::fflush(stdout);
    std::_Exit(0);
  }
  if (level == iox::ErrorLevel::MODERATE) return;
  std::fprintf(stderr, "%s: shared-memory error %s\n", g_tool.c_str(), iox::ErrorHandler::toString(e));
  std::fflush(stdout);
  std::_Exit(70);
}
}  // namespace

const char* const kClockTopic = core::kClockTopic;
const char* const kControlTopic = core::kControlTopic;

Session::Session(const std::string& tool) : impl_(std::make_unique<Impl>()) {
  g_tool = tool;
  g_tool_thread = std::this_thread::get_id();
  // kept for the process's life (never destroyed: iceoryx may report an error while exiting)
  if (!g_error_handler)
    g_error_handler = new iox::cxx::GenericRAII(iox::ErrorHandler::setTemporaryErrorHandler(&onIceoryxError));
  impl_->runtime = core::clientRuntimeName(tool, ::getpid());
  impl_->bus = core::Bus::attach(impl_->runtime);
  // every host on the broker keeps its graph for late joiners: room for several
  impl_->graph = impl_->bus->subscribe(core::kGraphTopic, core::kGraphType, 8, 1);
  impl_->requests = impl_->bus->advertise(core::kRequestTopic, core::kRequestType, core::kMaxHistory);
}

Session::~Session() {
  // with the broker gone, tearing down the runtime would wait on it: the process ends instead
  if (!core::brokerRunning()) (void)impl_->bus.release();
}

void Session::waitForGraph(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  impl_->waitGraph(deadline);  // the first call only hooks the arrivals
  if (std::chrono::steady_clock::now() < deadline) impl_->waitGraph(deadline);
}

bool Session::hostRunning() const {
  return core::brokerRunning();
}

Subscriber Session::subscribe(const std::string& topic, const msg::TypeInfo& type, uint32_t max_size, uint32_t history,
                              uint32_t max_hz) {
  Subscriber s;
  uint32_t queue = core::toolQueue(max_size ? max_size : type.size);
  impl_->request("offer", topic, type.name, max_hz);
  s.impl_ = std::make_unique<Message::Sub>();
  s.impl_->sub = impl_->bus->subscribe(topic, type.name, queue, history);
  s.type_ = &type;
  return s;
}

Publisher Session::advertise(const std::string& topic, const msg::TypeInfo& type) {
  Publisher p;
  impl_->request("listen", topic, type.name);
  p.impl_ = std::make_unique<Publisher::Impl>(Publisher::Impl{impl_->bus->advertise(topic, type.name, 1)});
  p.topic_ = topic;
  return p;
}

std::map<std::string, Topic> Session::topics(std::chrono::milliseconds wait) {
  std::map<std::string, Topic> rows;
  // the newest graph of each host: wait for the first one, then take whatever is newer
  auto deadline = std::chrono::steady_clock::now() + wait;
  for (;;) {
    const void* p = nullptr;
    core::ChunkMeta meta;
    while (impl_->graph->take(&p, &meta)) {
      const auto& ti = msg::Traits<msg::std_msgs::String>::info();
      if (msg::validateLayout(ti, p, meta.used))
        if (auto g = core::readGraph(std::string(static_cast<const msg::std_msgs::String*>(p)->data.view())))
          impl_->graphs[g->host_pid] = std::move(*g);
      impl_->graph->release(p);
    }
    if (!impl_->graphs.empty() || std::chrono::steady_clock::now() >= deadline) break;
    impl_->waitGraph(deadline);
  }
  for (auto it = impl_->graphs.begin(); it != impl_->graphs.end();) {
    // a host that has ended leaves its graph behind
    if (impl_->graphs.size() > 1 && ::kill(static_cast<pid_t>(it->first), 0) != 0 && errno == ESRCH)
      it = impl_->graphs.erase(it);
    else
      ++it;
  }
  for (auto& [pid, g] : impl_->graphs)
    for (auto& t : g.topics) {
      auto& r = rows[t.name];
      if (r.name.empty()) r = Topic{t.name, t.type, t.max_size, {}, {}, true};
      r.max_size = std::max(r.max_size, t.max_size);
      for (auto* side : {&t.publishers, &t.subscribers})
        for (auto& who : *side) {
          auto& list = side == &t.publishers ? r.publishers : r.subscribers;
          if (std::find(list.begin(), list.end(), who) == list.end()) list.push_back(who);
        }
    }
  for (auto& o : impl_->bus->discover()) {
    if (o.topic == core::kGraphTopic || o.topic == core::kRequestTopic) continue;
    auto& r = rows[o.topic];
    if (r.name.empty()) {
      r.name = o.topic;
      r.type = o.type;
    }
    if (!r.in_graph) r.publishers.push_back("(another process)");
  }
  return rows;
}

std::vector<uint64_t> messageFromYaml(const msg::TypeInfo& type, const std::string& yaml, size_t* size) {
  return core::messageFromYaml(type, core::loadYamlText(yaml, "message"), size);
}

Controller::Controller(const std::string& robot, const std::string& tool) : session_(std::make_unique<Session>(tool)) {
  const auto& period = msg::Traits<lockstep::Period>::info();
  // the tick keeps its newest for a late joiner: a controller started after the host waits
  session_->impl_->request("offer", lockstep::tickTopic(robot), period.name);
  tick_.impl_ = std::make_unique<Message::Sub>();
  tick_.impl_->sub = session_->impl_->bus->subscribe(lockstep::tickTopic(robot), period.name, 4, 1);
  tick_.type_ = &period;
  done_ = session_->advertise(lockstep::doneTopic(robot), period);
}

Controller::~Controller() = default;

std::optional<int64_t> Controller::next(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  auto use = [&](const Message& m) {
    period_ = static_cast<const lockstep::Period*>(m.data())->data;
    time_ns_ = m.info().sim_time_ns;
  };
  for (int spins = 0;; ++spins) {
    while (auto m = tick_.take()) use(m);
    if (period_ >= 0) return time_ns_;
    auto now = std::chrono::steady_clock::now();
    if (!session_->hostRunning() || stopRequested() || now > deadline) return std::nullopt;
    // spin briefly (the host waits for us), then wait for the tick to arrive (looking at the
    // host at least every 100 ms)
    if (spins > lockstep::kSpins)
      if (auto m = tick_.waitFor(std::min<std::chrono::nanoseconds>(deadline - now, std::chrono::milliseconds(100))))
        use(m);
  }
}

void Controller::done() {
  if (period_ < 0) return;
  void* p = done_.loan(sizeof(lockstep::Period));
  new (p) lockstep::Period{static_cast<uint32_t>(period_)};
  done_.publish(p, sizeof(lockstep::Period));
  period_ = -1;
}

std::vector<std::string> startTool(int argc, char** argv, const char* usage, bool none_is_fine) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if ((args.empty() && !none_is_fine) || (!args.empty() && (args[0] == "--help" || args[0] == "-h"))) {
    std::fputs(usage, args.empty() ? stderr : stdout);
    std::exit(args.empty() ? 2 : 0);
  }
  // --host PID: join an isolated host (catsim-host --isolated) before anything attaches
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--host") continue;
    auto pid = i + 1 < args.size() ? parseInt(args[i + 1]) : std::nullopt;
    const char* tool = std::strrchr(argv[0], '/') ? std::strrchr(argv[0], '/') + 1 : argv[0];
    if (!pid || *pid <= 0) {
      std::fprintf(stderr, "%s: --host needs the PID an isolated catsim-host printed\n", tool);
      std::exit(2);
    }
    try {
      char cwd[4096];
      bool have_cwd = ::getcwd(cwd, sizeof cwd) != nullptr;
      core::joinHost(static_cast<pid_t>(*pid));
      // joining a mount namespace moves to its root: back to where the tool was started
      if (have_cwd && ::chdir(core::outsidePath(cwd).c_str()) != 0) {
      }
    } catch (const Error& e) {
      std::fprintf(stderr, "%s: %s\n", tool, printable(e.what()).c_str());
      std::exit(1);
    }
    args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    break;
  }
  StopWakers::get();  // the semaphore the handler posts exists before any signal
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  return args;
}

bool stopRequested() {
  return g_stop.load(std::memory_order_relaxed);
}

void exit(int code) {
  core::exitAttached(code);
}

}  // namespace catsim::client
