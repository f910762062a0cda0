#include <catsim/client/client.hpp>

#include "../host/isolate.hpp"

#include "../bus/bus.hpp"
#include "../bus/limits.hpp"
#include "../bus/protocol.hpp"
#include "../config/msg_yaml.hpp"

#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/wire.hpp>

#include <iceoryx_hoofs/error_handling/error_handling.hpp>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <thread>

namespace catsim::client {

struct Message::Sub {
  std::unique_ptr<core::Bus::Sub> sub;
};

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
  std::string err;
  void* p = impl_->pub->loan(static_cast<uint32_t>(size), err);
  if (!p) throw Error(topic_ + ": " + err);
  return p;
}
void Publisher::publish(void* payload, size_t used) {
  impl_->pub->publish(payload, static_cast<uint32_t>(used), -1);
}
bool Publisher::hasSubscribers() const {
  return impl_->pub->hasSubscribers();
}

struct Session::Impl {
  std::unique_ptr<core::Bus> bus;
  std::unique_ptr<core::Bus::Sub> graph;  // made once: every new port is a request to the broker
  std::string graph_text;                 // the newest graph seen
};

namespace {
std::string g_tool = "catsim";  // the tool's name, for the lines iceoryx's failures become

/// iceoryx's failures in a tool: with the host gone (the common case: it stopped while the
/// tool made a request) the tool leaves as it would have on its next check; otherwise one
/// line of ours, then the process ends (iceoryx cannot go on after a severe error)
void onIceoryxError(const iox::Error e, std::function<void()>, const iox::ErrorLevel level) {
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

Session::Session(const std::string& tool) : impl_(std::make_unique<Impl>()) {
  g_tool = tool;
  static auto* handler = new iox::cxx::GenericRAII(iox::ErrorHandler::setTemporaryErrorHandler(&onIceoryxError));
  (void)handler;
  std::string runtime = tool;
  for (char& c : runtime)
    if (c == '-') c = '_';
  impl_->bus = core::Bus::attach(runtime + "_" + std::to_string(::getpid()));
  impl_->graph = impl_->bus->subscribe(core::kGraphTopic, core::kGraphType, 1, 1);
}

Session::~Session() {
  // with the broker gone, tearing down the runtime would wait on it: the process ends instead
  if (!core::brokerRunning()) (void)impl_->bus.release();
}

bool Session::hostRunning() const {
  return core::brokerRunning();
}

Subscriber Session::subscribe(const std::string& topic, const msg::TypeInfo& type, uint32_t max_size) {
  Subscriber s;
  uint32_t queue = core::toolQueue(max_size ? max_size : type.size);
  s.impl_ = std::make_unique<Message::Sub>(Message::Sub{impl_->bus->subscribe(topic, type.name, queue, 0)});
  s.type_ = &type;
  return s;
}

Publisher Session::advertise(const std::string& topic, const msg::TypeInfo& type) {
  Publisher p;
  p.impl_ = std::make_unique<Publisher::Impl>(Publisher::Impl{impl_->bus->advertise(topic, type.name, 1)});
  p.topic_ = topic;
  return p;
}

std::map<std::string, Topic> Session::topics(std::chrono::milliseconds wait) {
  std::map<std::string, Topic> rows;
  // the newest graph: wait for the first one, then take whatever is newer
  auto deadline = std::chrono::steady_clock::now() + wait;
  for (;;) {
    const void* p = nullptr;
    core::ChunkMeta meta;
    while (impl_->graph->take(&p, &meta)) {
      const auto& ti = msg::Traits<msg::std_msgs::String>::info();
      if (msg::validateLayout(ti, p, meta.used))
        impl_->graph_text = std::string(static_cast<const msg::std_msgs::String*>(p)->data.view());
      impl_->graph->release(p);
    }
    if (!impl_->graph_text.empty() || std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (auto g = core::readGraph(impl_->graph_text))
    for (auto& t : g->topics) rows[t.name] = Topic{t.name, t.type, t.max_size, t.publishers, t.subscribers, true};
  for (auto& o : impl_->bus->discover()) {
    if (o.topic == core::kGraphTopic) continue;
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
  const auto& u32 = msg::Traits<msg::std_msgs::UInt32>::info();
  // the tick keeps its newest for a late joiner: a controller started after the host waits
  tick_.impl_ = std::make_unique<Message::Sub>(
      Message::Sub{session_->impl_->bus->subscribe("/" + robot + "/external/tick", u32.name, 4, 1)});
  tick_.type_ = &u32;
  done_ = session_->advertise("/" + robot + "/external/done", u32);
}

Controller::~Controller() = default;

std::optional<int64_t> Controller::next(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  int spins = 0;
  for (;;) {
    while (auto m = tick_.take()) {
      period_ = static_cast<const msg::std_msgs::UInt32*>(m.data())->data;
      time_ns_ = m.info().sim_time_ns;
    }
    if (period_ >= 0) return time_ns_;
    if (!session_->hostRunning() || stopRequested() || std::chrono::steady_clock::now() > deadline) return std::nullopt;
    // spin briefly (the host waits for us), then sleep
    if (++spins > 2000) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

void Controller::done() {
  if (period_ < 0) return;
  void* p = done_.loan(sizeof(msg::std_msgs::UInt32));
  new (p) msg::std_msgs::UInt32{static_cast<uint32_t>(period_)};
  done_.publish(p, sizeof(msg::std_msgs::UInt32));
  period_ = -1;
}

namespace {
std::atomic<bool> g_stop{false};
void onStopSignal(int) {
  g_stop = true;
}
}  // namespace

std::vector<std::string> startTool(int argc, char** argv, const char* usage) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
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
