#include "bus.hpp"

#include "bus_impl.hpp"
#include "watch.hpp"

#include "../config/error.hpp"
#include "limits.hpp"

#include <catsim/strings.hpp>

#include <iceoryx_hoofs/log/logmanager.hpp>
#include <iceoryx_hoofs/posix_wrapper/posix_access_rights.hpp>
#include <iceoryx_posh/iceoryx_posh_config.hpp>
#include <iceoryx_posh/internal/roudi/roudi.hpp>
#include <iceoryx_posh/mepoo/chunk_header.hpp>
#include <iceoryx_posh/popo/untyped_publisher.hpp>
#include <iceoryx_posh/popo/untyped_subscriber.hpp>
#include <iceoryx_posh/roudi/iceoryx_roudi_components.hpp>
#include <iceoryx_posh/runtime/posh_runtime.hpp>
#include <iceoryx_posh/runtime/posh_runtime_single_process.hpp>
#include <iceoryx_posh/runtime/service_discovery.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <thread>

namespace catsim::core {

namespace {
constexpr const char* kEvent = "catsim";

iox::capro::IdString_t id(const std::string& s) {
  return iox::capro::IdString_t(iox::cxx::TruncateToCapacity, s);
}
}  // namespace

namespace {
/// std::cerr for a process that uses iceoryx: iceoryx's failed POSIX calls write
/// "file:line { function -> call } :::  [ errno ] text" (and its socket wrapper "internal
/// logic error in unix domain socket ...") straight to std::cerr, past its log level;
/// those lines are dropped (catsim reports in its own words), the rest pass
class IceoryxLineFilter : public std::streambuf {
 public:
  explicit IceoryxLineFilter(std::streambuf* out) : out_(out) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return 0;
    line_ += static_cast<char>(c);
    if (c == '\n') emit();
    return c;
  }
  // std::cerr flushes after every <<: a line is judged only once it is whole
  int sync() override { return out_->pubsync(); }

 private:
  void emit() {
    // and the broker's start-up chatter, which it writes past its log level too (the broker
    // starts on a thread while plugins print, so the streams cannot be muted around it)
    bool iceoryx =
        line_.find(":::  [") != std::string::npos ||
        line_.rfind("internal logic error in unix domain socket", 0) == 0 ||
        (line_.rfind("Reserving ", 0) == 0 && line_.find(" bytes in the shared memory [") != std::string::npos) ||
        line_.rfind("[ Reserving shared memory successful ]", 0) == 0 ||
        line_.rfind("RouDi is ready for clients", 0) == 0;
    if (!iceoryx) out_->sputn(line_.data(), static_cast<std::streamsize>(line_.size()));
    line_.clear();
  }
  std::streambuf* out_;
  std::string line_;
};
}  // namespace

void quietIceoryx() {
  static bool done = false;
  if (done) return;
  done = true;
  auto level = iox::log::LogLevel::kFatal;
  if (std::getenv("CATSIM_IOX_LOG") == nullptr) {
    // never destroyed: std::cerr is flushed at exit after function statics are gone
    static auto* filter = new IceoryxLineFilter(std::cerr.rdbuf());
    std::cerr.rdbuf(filter);
    static auto* out_filter = new IceoryxLineFilter(std::cout.rdbuf());
    std::cout.rdbuf(out_filter);
    static auto* log_filter = new IceoryxLineFilter(std::clog.rdbuf());
    std::clog.rdbuf(log_filter);
  }
  if (const char* e = std::getenv("CATSIM_IOX_LOG")) {
    std::string v = e;
    if (v == "warn")
      level = iox::log::LogLevel::kWarn;
    else if (v == "error")
      level = iox::log::LogLevel::kError;
    else if (v == "info")
      level = iox::log::LogLevel::kInfo;
    else if (v == "debug")
      level = iox::log::LogLevel::kDebug;
    else if (v == "off")
      level = iox::log::LogLevel::kOff;
  }
  iox::log::LogManager::GetLogManager().SetDefaultLogLevel(level, iox::log::LogLevelOutput::kHideLogLevel);
}

Result<ServiceName> toServiceName(const std::string& topic, const std::string& type) {
  for (const std::string* s : {&topic, &type}) {
    if (s->empty()) return refuse("is empty");
    if (s->size() > kMaxNameLength)
      return refuse("'" + *s + "' is " + std::to_string(s->size()) + " characters; iceoryx holds at most " +
                    std::to_string(kMaxNameLength));
    if (s->find(',') != std::string::npos) return refuse("'" + *s + "' contains ',' (iceoryx's separator)");
    for (unsigned char c : *s)
      if (c < 0x21 || c > 0x7e) return refuse("'" + *s + "' contains a space or control character");
  }
  return ServiceName{topic, type, kEvent};
}

namespace {
// paths for emergencyCleanup, fixed before any signal can arrive
constexpr int kMaxCleanupFiles = 8;
char g_cleanup[kMaxCleanupFiles][256];
std::atomic<int> g_cleanup_count{0};
}  // namespace

void prepareEmergencyCleanup(bool embedded, const std::string& runtime_name) {
  std::vector<std::string> files{"/tmp/" + runtime_name, "/tmp/" + runtime_name + ".lock"};
  if (embedded) {
    auto group = iox::posix::PosixGroup::getGroupOfCurrentProcess().getName();
    for (const char* f : {"/dev/shm/iceoryx_mgmt", "/tmp/roudi", "/tmp/roudi.lock", doorbellPath()})
      files.emplace_back(f);
    files.push_back(std::string("/dev/shm/") + group.c_str());
  }
  int n = 0;
  for (auto& f : files) {
    if (n == kMaxCleanupFiles || f.size() >= sizeof g_cleanup[0]) break;
    std::memcpy(g_cleanup[n], f.c_str(), f.size() + 1);
    ++n;
  }
  g_cleanup_count = n;
}

void emergencyCleanup() noexcept {
  int n = g_cleanup_count.load();
  for (int i = 0; i < n; ++i) ::unlink(g_cleanup[i]);
}

std::string clientRuntimeName(const std::string& tool, int pid) {
  std::string runtime =
      tool.rfind("catsim-", 0) == 0 || tool.rfind("catsim_", 0) == 0 ? tool : std::string(kClientRuntimePrefix) + tool;
  for (char& c : runtime)
    if (c == '-') c = '_';
  return runtime + "_" + std::to_string(pid);
}

void removeStaleRuntimeFiles() {
  // a runtime named catsim_<tool>_<pid> (catsimx_ for another program's) owns /tmp/<name> and its .lock
  DIR* d = ::opendir("/tmp");
  if (!d) return;
  std::vector<std::string> stale;
  while (dirent* e = ::readdir(d)) {
    std::string name = e->d_name;
    if (name.rfind("catsim_", 0) != 0 && name.rfind(kClientRuntimePrefix, 0) != 0) continue;
    std::string base = name.ends_with(".lock") ? name.substr(0, name.size() - 5) : name;
    size_t us = base.rfind('_');
    if (us == std::string::npos || us + 1 >= base.size()) continue;
    auto pid = parseInt(base.substr(us + 1));
    if (!pid || *pid <= 0 || *pid > INT32_MAX) continue;
    if (::kill(static_cast<pid_t>(*pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    // only what an iceoryx runtime makes: its socket, and its lock as a regular file
    struct stat st {};
    std::string path = "/tmp/" + name;
    if (::lstat(path.c_str(), &st) != 0) continue;
    if (name.ends_with(".lock") ? S_ISREG(st.st_mode) : S_ISSOCK(st.st_mode)) stale.push_back(path);
  }
  ::closedir(d);
  for (auto& f : stale) ::unlink(f.c_str());
}

namespace {
// the broker lets a client go after ~1.5 s without its keep-alive (iceoryx 2.0: 5 x 300 ms).
// A thread that wakes every 50 ms measures how long the process did not run: after SIGCONT
// (it was stopped) a gap over 1 s counts, without one (a debugger, a frozen machine) over 2 s,
// so a loaded machine's short stalls never count
constexpr auto kWatchRound = std::chrono::milliseconds(50);
constexpr int64_t kStoppedNs = 1000000000, kFrozenNs = 2000000000;
std::atomic<int64_t> g_alive_ns{0};  // steady clock of the watcher's last round
std::atomic<int64_t> g_gap_ns{0};    // the longest gap it saw
std::atomic<bool> g_watching{false};
volatile sig_atomic_t g_continued = 0;  // SIGCONT came
std::string g_watched_name;

void onContinue(int) {
  g_continued = 1;
}

int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void watchLiveness(const std::string& runtime) {
  if (g_watching.exchange(true)) return;
  g_watched_name = describeRuntime(runtime);
  g_alive_ns = steadyNs();
  struct sigaction old {};
  if (::sigaction(SIGCONT, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) {
    struct sigaction sa {};
    sa.sa_handler = onContinue;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGCONT, &sa, nullptr);
  }
  std::thread([] {
    for (;;) {
      int64_t before = steadyNs();
      std::this_thread::sleep_for(kWatchRound);
      int64_t after = steadyNs();
      if (after - before > g_gap_ns) g_gap_ns = after - before;
      g_alive_ns = after;
    }
  }).detach();
}
}  // namespace

void checkStillAttached() {
  if (!g_watching.load(std::memory_order_relaxed)) return;
  int64_t since = steadyNs() - g_alive_ns.load(std::memory_order_relaxed);
  int64_t gap = std::max(since, g_gap_ns.load(std::memory_order_relaxed));
  if (gap <= (g_continued ? kStoppedNs : kFrozenNs)) return;
  std::fprintf(stderr,
               "%s: this process was stopped for %.1f s, longer than the broker waits for it: the broker has let it "
               "go and closed its channels (start it again)\n",
               printable(g_watched_name).c_str(), static_cast<double>(gap) * 1e-9);
  std::fflush(stdout);
  std::fflush(stderr);
  emergencyCleanup();  // its runtime's socket; nothing of the shared memory is touched
  std::_Exit(1);
}

namespace {
std::atomic<Bus::Impl*> g_bus{nullptr};  // the process's bus (one per process)
std::atomic<bool> g_arrivals_stopped{false};
std::atomic<int> g_exit_code{-1};
}  // namespace

int exitingWith() {
  return g_exit_code.load();
}

bool arrivalsStopped() {
  return g_arrivals_stopped.load();
}

void exitAttached(int code) {
  g_exit_code = code;
  std::fflush(stdout);
  std::fflush(stderr);
  if (brokerRunning()) {
    // the listener's thread ends before std::exit takes iceoryx's runtime down under it
    if (Bus::Impl* b = g_bus.load()) {
      std::lock_guard<std::mutex> lock(b->listener_m);
      g_arrivals_stopped = true;
      b->listener.reset();
    }
    std::exit(code);
  }
  // a client of a dead broker leaves at once; its runtime's socket would stay behind
  emergencyCleanup();
  std::_Exit(code);
}

const char* brokerLockFile() {
  return "/tmp/iox-unique-roudi.lock";
}

namespace {
bool lockHeld(const char* path) {
  int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (!held) ::flock(fd, LOCK_UN);
  ::close(fd);
  return held;
}
std::atomic<int> g_host_lock{-1};  // this process's hold of the host lock
}  // namespace

bool brokerRunning() {
  return lockHeld(brokerLockFile());
}

const char* hostLockFile() {
  return "/tmp/catsim-host.lock";
}
const char* doorbellPath() {
  return "/tmp/catsim-host.doorbell";
}

void acquireHostLock() {
  if (g_host_lock.load() >= 0) return;
  int fd = ::open(hostLockFile(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) throw Error(std::string(hostLockFile()) + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw Error(std::string("another catsim-host is already running: ") + hostLockFile() +
                " is locked; stop it, run this one --isolated, or attach to a broker with --roudi external");
  }
  g_host_lock = fd;
}

void releaseHostLock() {
  int fd = g_host_lock.exchange(-1);
  if (fd < 0) return;
  ::unlink(doorbellPath());
  ::close(fd);
}

bool hostRunning() {
  return g_host_lock.load() < 0 && lockHeld(hostLockFile());
}

int openDoorbell() {
  ::unlink(doorbellPath());
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw Error(std::string("doorbell: ") + std::strerror(errno));
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, doorbellPath(), sizeof a.sun_path - 1);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 64) != 0) {
    int e = errno;
    ::close(fd);
    throw Error(std::string(doorbellPath()) + ": " + std::strerror(e));
  }
  return fd;
}

bool ringDoorbell(double timeout_s) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                         std::chrono::duration<double>(timeout_s));
  bool rung = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (brokerRunning()) return true;
    if (!rung) {
      int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
      sockaddr_un a{};
      a.sun_family = AF_UNIX;
      std::strncpy(a.sun_path, doorbellPath(), sizeof a.sun_path - 1);
      if (fd >= 0 && ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
        char c = 1;
        rung = ::send(fd, &c, 1, MSG_NOSIGNAL) == 1 || errno == EPIPE || errno == ECONNRESET;  // heard as it connected
      }
      if (fd >= 0) ::close(fd);
      if (!rung && !hostRunning()) return false;  // no host there
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(rung ? 2 : 20));
  }
  return brokerRunning();
}

PromptRouDi::PromptRouDi(iox::roudi::RouDiMemoryInterface& memory, iox::roudi::PortManager& ports,
                         RoudiStartupParameters parameters)
    : RouDi(memory, ports, parameters) {
  // started here, not in RouDi's constructor: its messages must reach the override below
  startProcessRuntimeMessagesThread();
}

PromptRouDi::~PromptRouDi() {
  shutdown();  // RouDi's own threads stop before this object's part is gone
}

void PromptRouDi::discoverNow() {
  auto guard = m_prcMgr.getScopeGuard();
  static_cast<iox::roudi::ProcessManagerInterface&>(*guard.operator->()).discoveryUpdate();
}

void PromptRouDi::processMessage(const iox::runtime::IpcMessage& message, const iox::runtime::IpcMessageType& cmd,
                                 const iox::RuntimeName_t& name) noexcept {
  RouDi::processMessage(message, cmd, name);
  // a port made (or a process gone): connect it now rather than in the next 100 ms loop
  switch (cmd) {
    case iox::runtime::IpcMessageType::CREATE_PUBLISHER:
    case iox::runtime::IpcMessageType::CREATE_SUBSCRIBER:
    case iox::runtime::IpcMessageType::CREATE_CONDITION_VARIABLE:
    case iox::runtime::IpcMessageType::REG:
      discoverNow();
      break;
    default:
      break;
  }
}

Bus::Bus(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  g_bus = impl_.get();
}

void Bus::discoverNow() {
  if (impl_->roudi) impl_->roudi->discoverNow();
}

iox::popo::Listener& Bus::Impl::arrivals() {
  std::lock_guard<std::mutex> lock(listener_m);
  if (!listener) listener = std::make_unique<iox::popo::Listener>();
  return *listener;
}
Bus::~Bus() {
  Impl* mine = impl_.get();
  g_bus.compare_exchange_strong(mine, nullptr);
}
bool Bus::isEmbedded() const {
  return impl_->embedded;
}

static void checkRuntimeName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name.find('/') != std::string::npos)
    throw Error("invalid iceoryx runtime name '" + name + "'");
}

std::unique_ptr<Bus> Bus::host() {
  quietIceoryx();
  auto impl = std::make_unique<Impl>();
  impl->host = true;
  return std::unique_ptr<Bus>(new Bus(std::move(impl)));
}

std::unique_ptr<Bus> Bus::embedded(const PoolPlan& plan, const std::string& runtime_name) {
  quietIceoryx();
  auto b = std::unique_ptr<Bus>(new Bus(std::make_unique<Impl>()));
  b->startBroker(plan, runtime_name);
  return b;
}

void Bus::checkNoBroker() {
  removeStaleRuntimeFiles();
  if (brokerRunning())
    throw Error(std::string("another catsim-host (or iox-roudi) is already running: ") + brokerLockFile() +
                " is locked; stop it, or attach to it with --roudi external");
  if (hostRunning())
    throw Error(std::string("another catsim-host (or iox-roudi) is already running: ") + hostLockFile() +
                " is locked; stop it, or run this one --isolated");
}

void Bus::startBroker(const PoolPlan& plan, const std::string& runtime_name) {
  checkRuntimeName(runtime_name);
  checkNoBroker();
  iox::RouDiConfig_t config;
  iox::mepoo::MePooConfig mempools;
  for (auto& [size, count] : plan.pools) mempools.addMemPool({size, count});
  auto group = iox::posix::PosixGroup::getGroupOfCurrentProcess().getName();
  config.m_sharedMemorySegments.push_back({group, group, mempools});
  impl_->embedded = true;
  // the broker's start-up chatter on std::cout and std::cerr is dropped by quietIceoryx's
  // line filters (CATSIM_IOX_LOG=info shows it)
  impl_->components = std::make_unique<iox::roudi::IceOryxRouDiComponents>(config);
  impl_->roudi = std::make_unique<PromptRouDi>(
      impl_->components->rouDiMemoryManager, impl_->components->portManager,
      iox::roudi::RouDi::RoudiStartupParameters{iox::roudi::MonitoringMode::ON, false,
                                                iox::roudi::RouDi::RuntimeMessagesThreadStart::DEFER_START});
  impl_->single = std::make_unique<iox::runtime::PoshRuntimeSingleProcess>(
      iox::RuntimeName_t(iox::cxx::TruncateToCapacity, runtime_name));
}

void Bus::attachBroker(const std::string& runtime_name) {
  checkRuntimeName(runtime_name);
  if (!brokerRunning()) throw Error(std::string("no iox-roudi is running (nothing holds ") + brokerLockFile() + ")");
  iox::runtime::PoshRuntime::initRuntime(iox::RuntimeName_t(iox::cxx::TruncateToCapacity, runtime_name));
  watchLiveness(runtime_name);
}

std::unique_ptr<Bus> Bus::attach(const std::string& runtime_name) {
  checkRuntimeName(runtime_name);
  quietIceoryx();
  removeStaleRuntimeFiles();
  // a host that has not started its broker yet starts it now
  if (!brokerRunning() && hostRunning()) ringDoorbell();
  if (!brokerRunning())
    throw Error(std::string("no catsim-host is running (nothing holds ") + brokerLockFile() +
                "); start one, e.g. build/bin/catsim-host configs/default.yaml");
  prepareEmergencyCleanup(false, runtime_name);
  iox::runtime::PoshRuntime::initRuntime(iox::RuntimeName_t(iox::cxx::TruncateToCapacity, runtime_name));
  watchLiveness(runtime_name);
  return std::unique_ptr<Bus>(new Bus(std::make_unique<Impl>()));
}

iox::capro::ServiceDescription serviceOf(const std::string& topic, const std::string& type) {
  auto n = toServiceName(topic, type);
  if (!n) throw Error("channel " + topic + ": " + n.why());
  return iox::capro::ServiceDescription(id(n->service), id(n->instance), id(n->event));
}

std::unique_ptr<iox::popo::UntypedPublisher> brokerPublisher(const std::string& topic, const std::string& type,
                                                             uint32_t history) {
  auto d = serviceOf(topic, type);
  iox::popo::PublisherOptions o;
  o.historyCapacity = std::min<uint64_t>(history, kMaxHistory);
  o.subscriberTooSlowPolicy = iox::popo::ConsumerTooSlowPolicy::DISCARD_OLDEST_DATA;
  return std::make_unique<iox::popo::UntypedPublisher>(d, o);
}

std::unique_ptr<iox::popo::UntypedSubscriber> brokerSubscriber(const std::string& topic, const std::string& type,
                                                               uint32_t queue, uint32_t history_request) {
  auto d = serviceOf(topic, type);
  iox::popo::SubscriberOptions o;
  o.queueCapacity = std::clamp<uint64_t>(queue, 1, kMaxQueue);
  o.historyRequest = std::min<uint64_t>(history_request, kMaxHistory);
  o.queueFullPolicy = iox::popo::QueueFullPolicy::DISCARD_OLDEST_DATA;
  return std::make_unique<iox::popo::UntypedSubscriber>(d, o);
}

std::vector<Bus::Offered> Bus::discover() {
  std::vector<Offered> out;
  if (!impl_->discovery) impl_->discovery = std::make_unique<iox::runtime::ServiceDiscovery>();
  impl_->discovery->findService(
      iox::cxx::nullopt, iox::cxx::nullopt, id(kEvent),
      [&](const iox::capro::ServiceDescription& d) {
        std::string topic = d.getServiceIDString().c_str();
        if (!topic.empty() && topic[0] == '/') out.push_back({topic, d.getInstanceIDString().c_str()});
      },
      iox::popo::MessagingPattern::PUB_SUB);
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.topic < b.topic; });
  out.erase(
      std::unique(out.begin(), out.end(), [](auto& a, auto& b) { return a.topic == b.topic && a.type == b.type; }),
      out.end());
  return out;
}

}  // namespace catsim::core
