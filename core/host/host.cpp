// The story of a run: check the scenario's budget, load the libraries, start the
// broker, create and configure every instance, schedule them, connect their
// channels, publish the graph; then tick until the end; then shut down.
#include "host.hpp"
#include "isolate.hpp"

#include "../bus/protocol.hpp"
#include "report.hpp"

#include <catsim/strings.hpp>

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/wire.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

namespace catsim::core {

std::atomic<int> Host::stop_signal{0};

namespace {

uint64_t splitmix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

uint64_t fnv(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

double since(std::chrono::steady_clock::time_point& t) {
  auto now = std::chrono::steady_clock::now();
  double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

}  // namespace

Host::Host(Scenario scenario, HostOptions options)
    : sc_(std::move(scenario)), opt_(std::move(options)), sched_(sc_.step_ns) {
  if (opt_.seed) sc_.seed = *opt_.seed;
  if (opt_.duration) sc_.duration = opt_.duration;
  if (sc_.duration && !(*sc_.duration * 1e9 >= static_cast<double>(sc_.step_ns)))
    throw Error("duration: " + msg::formatDouble(*sc_.duration) + " s is shorter than one step (" +
                msg::formatDouble(static_cast<double>(sc_.step_ns) * 1e-9) + " s)");
  if (opt_.runtime_name.empty()) opt_.runtime_name = "catsim_host_" + std::to_string(::getpid());
  clock_rate_ = Rate::fromHz(sc_.clock_rate);
}

Host::~Host() {
  shutdown();
}

void Host::setup() {
  if (set_up_) return;
  set_up_ = true;
  // the whole scenario is checked before any library loads, and every library
  // before the broker starts or any instance is created
  auto t = std::chrono::steady_clock::now();
  startup_.scenario = std::chrono::duration<double>(t - opt_.started).count();
  // a signal at any stage ends start-up there: run() then returns at once and shutdown()
  // undoes what was done (the README's promise holds from the first moment)
  auto stopped = [&] { return stop_signal.load() != 0; };
  plan_ = planBudget(sc_, {opt_.external_broker, opt_.mirror_queue});
  std::vector<LoadedPlugin> loaded;
  for (auto& spec : sc_.instances) {
    if (stopped()) return;
    loaded.push_back(loadPlugin(spec.manifest));
  }
  startup_.libraries = since(t);

  if (stopped()) return;
  if (opt_.isolated) {
    // namespaces can only be entered by a process with one thread
    size_t threads = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator("/proc/self/task")) ++threads;
    if (threads > 1)
      throw Error("--isolated: a plugin library started " + std::to_string(threads - 1) +
                  " thread(s) as it loaded; the host cannot enter private namespaces");
    isolate();
    // the machine's /tmp is reachable under another name inside
    for (auto& spec : sc_.instances)
      for (auto& [k, v] : spec.params)
        if (v.type == ParamType::kPath) v.s = outsidePath(v.s);
    if (!opt_.quiet && !opt_.no_broker)
      std::fprintf(stderr, "[info] isolated: tools join with --host %d\n", static_cast<int>(::getpid()));
  }
  // external topics (a controller in a process of its own) need the broker from the start
  bool external = false;
  for (auto& in : sc_.instances)
    for (auto* list : {&in.publishes, &in.subscribes})
      for (auto& tp : *list) external |= tp.spec->external;
  const bool broker = !opt_.no_broker || external;
  prepareEmergencyCleanup(broker && !opt_.external_broker, opt_.runtime_name);
  // channels between instances are local: the broker starts on a thread of its own while
  // instances configure, and only what other processes take part in goes to it
  if (broker && !opt_.external_broker) Bus::checkNoBroker();
  bus_ = Bus::host();
  bus_->setOfferRoom(plan_.offer_room, plan_.offer_publishers, plan_.listen_subscribers);
  clock_pub_ = bus_->advertise(kClockTopic, kClockType, 1, sizeof(msg::rosgraph_msgs::Clock));
  clock_published_ = &published_[kClockTopic];
  graph_pub_ = bus_->advertise(kGraphTopic, kGraphType, 1, plan_.graph_bytes);
  control_ = bus_->subscribe(kControlTopic, kControlType, 16, 0);
  if (broker) broker_thread_ = std::thread([this] { brokerThread(); });
  bool created = createInstances(std::move(loaded));
  startup_.configure = since(t);
  if (!created) return;
  schedule();
  publishGraph();
  {
    std::lock_guard<std::mutex> lock(outside_m_);
    configured_ = true;
  }
  outside_cv_.notify_all();
  // the first tick needs the broker only when a process of its own takes part from the start
  // (an external controller, a bridge's peer): then the host waits for it
  if (external) {
    std::unique_lock<std::mutex> lock(outside_m_);
    outside_cv_.wait(lock, [&] { return broker_up_.load() || !broker_error_.empty(); });
    if (!broker_error_.empty()) throw Error(broker_error_);
    startup_.broker = since(t);
  }
  startup_.connect = since(t);
}

bool Host::createInstances(std::vector<LoadedPlugin> loaded) {
  for (size_t i = 0; i < sc_.instances.size(); ++i) {
    auto in = std::make_unique<Instance>();
    in->host = this;
    in->spec = std::move(sc_.instances[i]);
    in->plugin = loaded[i];
    in->seed = splitmix(sc_.seed ^ fnv(in->spec.name));
    instances_.push_back(std::move(in));
  }
  // the specs now live in instances_; keep the scenario's list consistent for readers
  sc_.instances.clear();
  char err[CATSIM_ERROR_LENGTH];
  for (auto& in : instances_) {
    if (stop_signal) return false;
    err[0] = '\0';
    in->self = in->plugin.api->create(hostApiTable(), in.get(), err, sizeof err);
    if (!in->self)
      throw Error(in->spec.origin + ": plugin " + in->spec.name + " could not be created: " + err + in->spec.set_by);
  }
  for (auto& in : instances_) {
    if (stop_signal) return false;
    err[0] = '\0';
    // a plugin that failed to configure is shut down like the others (it may hold files)
    in->configured = true;
    if (in->plugin.api->configure(in->self, err, sizeof err) != 0)
      throw Error(in->spec.origin + ": plugin " + in->spec.name + " failed to configure: " + err + in->spec.set_by);
  }
  return true;
}

void Host::schedule() {
  for (auto& in : instances_) {
    int ph = static_cast<int>(in->spec.manifest.phase);
    const auto* api = in->plugin.api;
    Task t;
    t.name = in->spec.name;
    t.label = "plugin " + in->spec.name + " (" + in->spec.manifest.name + ", " + in->spec.origin + ")";
    t.fn = ph == 0 ? api->pre_step : ph == 1 ? api->step : api->post_step;
    t.self = in->self;
    t.phase = ph;
    t.priority = in->spec.manifest.priority;
    t.order = in->spec.order;
    t.rate = in->spec.rate;
    for (auto& r : in->spec.subscribes) t.reads.push_back(r.name);
    for (auto& w : in->spec.publishes) t.writes.push_back(w.name);
    // a recorder reads every channel; a player may write any: neither shares a wave
    t.reads_all = in->spec.manifest.subscribes_all > 0 || in->spec.manifest.any_topics > 0;
    if (!in->spec.manifest.runs_on.empty())
      for (auto& r : in->spec.subscribes)
        if (r.declared == in->spec.manifest.runs_on) t.trigger = &published_[r.name];
    sched_.add(std::move(t));
  }
  int threads = opt_.threads ? *opt_.threads : sc_.threads;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sched_.setThreads(threads);
}

void Host::brokerThread() {
  // the broker starts while instances configure (and, but for external topics, while the
  // first ticks run); then what other processes take part in goes to it: the graph for every
  // tool, the topics declared external (a controller in its own process publishes or
  // subscribes them), and the request channel through which tools ask for the rest
  try {
    if (opt_.external_broker)
      bus_->attachBroker(opt_.runtime_name);
    else
      bus_->startBroker(plan_, opt_.runtime_name);
    {
      std::unique_lock<std::mutex> lock(outside_m_);
      outside_cv_.wait(lock, [&] { return configured_ || requests_stop_.load(); });
    }
    if (requests_stop_) return;
    std::string why;
    if (!bus_->offer(kGraphTopic, kGraphType, why)) throw Error(std::string(kGraphTopic) + ": " + why);
    std::set<std::pair<std::string, std::string>> external;
    for (auto& in : instances_)
      for (auto* list : {&in->spec.publishes, &in->spec.subscribes})
        for (auto& t : *list)
          if (t.spec->external) external.emplace(t.name, t.spec->type);
    for (auto& [topic, type] : external) {
      bool published = false;
      for (auto& p : pubs_) published |= p->topic == topic;
      if (published && !bus_->offer(topic, type, why)) throw Error(topic + ": " + why);
      bool subscribed = false;
      for (auto& s : subs_) subscribed |= s->topic == topic;
      if (subscribed && !bus_->listen(topic, type, why)) throw Error(topic + ": " + why);
    }
    requests_ = bus_->subscribeBroker(kRequestTopic, kRequestType, kMaxQueue, kMaxHistory);
    // channels the host subscribes that nothing in it publishes come from other processes (a
    // second host with the world, a tool): listened to, and asked for from other hosts
    std::set<std::pair<std::string, std::string>> published, wanted;
    for (auto& p : pubs_) published.emplace(p->topic, p->type);
    for (auto& s : subs_)
      if (!published.count({s->topic, s->type}) && !external.count({s->topic, s->type}) && !isReservedTopic(s->topic))
        wanted.emplace(s->topic, s->type);
    if (!wanted.empty()) {
      asks_ = bus_->advertiseBroker(kRequestTopic, kRequestType, kMaxHistory);
      for (auto& [topic, type] : wanted)
        if (!bus_->listen(topic, type, why)) throw Error(topic + ": " + why);
      wanted_.assign(wanted.begin(), wanted.end());
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(outside_m_);
    broker_error_ = std::string("the broker: ") + e.what();
    outside_cv_.notify_all();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(outside_m_);
    broker_up_ = true;
  }
  outside_cv_.notify_all();
  serveRequests();
}

void Host::serveRequests() {
  // a tool's request: "offer TOPIC TYPE RUNTIME" (it subscribes) or "listen TOPIC TYPE RUNTIME"
  // (it publishes); refusals are one line each, once per tool and topic
  std::set<std::string> refused;
  auto next_ask = std::chrono::steady_clock::now();
  // tools that die or stop answering are named from here, twice a second, whatever the run
  // does (paused, at the slowest rtf, in a long tick)
  if (!opt_.mirror_queue) watch_ = std::make_unique<ToolWatch>(opt_.runtime_name);
  auto next_watch = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (!requests_stop_) {
    if (watch_ && std::chrono::steady_clock::now() >= next_watch) {
      next_watch = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
      watch_->poll();
    }
    // asked again each second: a host that starts later, or connects after the first ask
    if (asks_ && std::chrono::steady_clock::now() >= next_ask) {
      next_ask = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      for (auto& [topic, type] : wanted_) sendRequest(*asks_, "offer", topic, type, opt_.runtime_name);
    }
    const void* p = nullptr;
    ChunkMeta meta;
    bool any = false;
    while (requests_->take(&p, &meta)) {
      any = true;
      std::string text;
      const auto& ti = msg::Traits<msg::std_msgs::String>::info();
      if (msg::validateLayout(ti, p, meta.used))
        text = std::string(static_cast<const msg::std_msgs::String*>(p)->data.view());
      requests_->release(p);
      std::string op, topic, type, runtime, why;
      uint32_t max_hz = 0;
      if (!parseRequest(text, op, topic, type, runtime, &max_hz) || runtime == opt_.runtime_name) continue;
      bool ok = op == "offer" ? bus_->offer(topic, type, why, max_hz) : bus_->listen(topic, type, why);
      if (!ok && !why.starts_with("no ") && refused.insert(runtime + " " + op + " " + topic).second)
        std::fprintf(stderr, "catsim-host: warning: %s asked for %s: refused: %s (the run goes on)\n",
                     printable(describeRuntime(runtime)).c_str(), printable(topic).c_str(), printable(why).c_str());
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Host::publishGraph() {
  Graph g;
  g.host_pid = ::getpid();
  g.scenario = sc_.file;
  g.step_ns = sc_.step_ns;
  std::map<std::string, GraphTopic> topics;
  topics[kClockTopic] = {
      kClockTopic, kClockType, msg::Traits<msg::rosgraph_msgs::Clock>::info().size, {"catsim-host"}, {}};
  topics[kControlTopic] = {
      kControlTopic, kControlType, msg::Traits<msg::catsim_msgs::Control>::info().size, {}, {"catsim-host"}};
  for (auto& in : instances_)
    for (bool pub : {true, false})
      for (auto& t : pub ? in->spec.publishes : in->spec.subscribes) {
        auto& e = topics[t.name];
        e.name = t.name;
        e.type = t.spec->type;
        e.max_size = std::max(e.max_size, t.max_size);
        (pub ? e.publishers : e.subscribers).push_back(in->spec.name);
      }
  for (auto& [name, t] : topics) g.topics.push_back(t);
  std::string text = writeGraph(g, plan_.graph_bytes - sizeof(msg::std_msgs::String));
  size_t size = sizeof(msg::std_msgs::String) + text.size();
  std::string err;
  void* p = graph_pub_->loan(static_cast<uint32_t>(size), err);
  if (!p) throw Error(std::string("cannot publish ") + kGraphTopic + ": " + err);
  auto* m = new (p) msg::std_msgs::String{};
  char* tail = static_cast<char*>(p) + sizeof(msg::std_msgs::String);
  std::memcpy(tail, text.data(), text.size());
  m->data.bind(tail, static_cast<uint32_t>(text.size()));
  graph_pub_->publish(p, static_cast<uint32_t>(size), 0);
}

void Host::publishClock(int64_t sim_ns) {
  std::string err;
  void* p = clock_pub_->loan(sizeof(msg::rosgraph_msgs::Clock), err);
  if (!p) return;  // a tool holding every chunk must not stop the simulation
  new (p) msg::rosgraph_msgs::Clock{msg::Time::fromNs(sim_ns)};
  clock_pub_->publish(p, sizeof(msg::rosgraph_msgs::Clock), sim_ns);
  ++*clock_published_;
}

void Host::beforePhases(int64_t sim_ns) {
  // /clock carries the time this tick reaches (the StepInfo rule), before any phase, so
  // every plugin of the tick (a recorder too) sees it; it goes out only while someone
  // listens: its values depend on sim time alone, so listeners see the same stream either way
  if (!clock_rate_.everyTick() && sim_ns < dueTime(clock_rate_, clock_k_)) return;
  // (once a tool has asked for it, it keeps going, so the next tool's first message, from
  // the history, is the time now and not when the last tool left)
  if (!clock_pub_->hasSubscribers() && !clock_pub_->offered()) return;
  publishClock(sim_ns);
  if (!clock_rate_.everyTick())
    while (dueTime(clock_rate_, clock_k_) <= sim_ns) ++clock_k_;
}

void Host::applyControl(int64_t sim_ns) {
  const void* p = nullptr;
  ChunkMeta meta;
  while (control_->take(&p, &meta)) {
    msg::catsim_msgs::Control c{};
    bool whole = meta.used >= sizeof c;
    if (whole) std::memcpy(&c, p, sizeof c);
    control_->release(p);
    // every field is ranged as its command-line twin is; anything else is one warning
    std::string refused;
    if (!whole)
      refused = "a message of " + std::to_string(meta.used) + " bytes, not a catsim_msgs/Control";
    else if (c.command == msg::catsim_msgs::Control::kStep && (c.steps < 1 || c.steps > kMaxControlSteps))
      refused = "step needs steps from 1 to " + std::to_string(kMaxControlSteps) + ", got " + std::to_string(c.steps);
    else if (c.command == msg::catsim_msgs::Control::kRtf && !(c.rtf == 0 || (c.rtf >= kMinRtf && c.rtf <= kMaxRtf)))
      refused = "rtf needs 0 (as fast as possible) or a factor from 0.001 to 1e6, got " + msg::formatDouble(c.rtf);
    else if (c.command < msg::catsim_msgs::Control::kPause || c.command > msg::catsim_msgs::Control::kRtf)
      refused = "unknown command " + std::to_string(c.command) + " (1 pause, 2 resume, 3 step, 4 rtf)";
    if (!refused.empty()) {
      std::fprintf(stderr, "catsim-host: warning: %s: %s; ignored\n", kControlTopic, refused.c_str());
      continue;
    }
    const char* what = nullptr;
    char line[96];
    switch (c.command) {
      case msg::catsim_msgs::Control::kPause:
        if (!paused_) what = "paused";
        paused_ = true;
        steps_left_ = 0;
        break;
      case msg::catsim_msgs::Control::kResume:
        if (paused_) what = "resumed";
        paused_ = false;
        steps_left_ = 0;
        break;
      case msg::catsim_msgs::Control::kStep:
        paused_ = false;
        steps_left_ = c.steps;
        break;
      default:  // kRtf
        new_rtf_ = c.rtf > 0 ? std::optional<double>(c.rtf) : std::nullopt;
        std::snprintf(line, sizeof line, "real-time factor %s", c.rtf > 0 ? std::to_string(c.rtf).c_str() : "max");
        what = line;
        break;
    }
    if (what && !opt_.quiet)
      std::fprintf(stderr, "[info] %s at %.3f s of sim time (%s)\n", what, static_cast<double>(sim_ns) * 1e-9,
                   kControlTopic);
  }
}

void Host::waitWhilePaused(int64_t sim_ns) {
  if (!paused_) return;
  repace_ = true;
  while (paused_ && !stop_signal) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    applyControl(sim_ns);
  }
}

void Host::control(int64_t sim_ns) {
  applyControl(sim_ns);
  if (steps_left_ > 0 && --steps_left_ == 0) paused_ = true;
  waitWhilePaused(sim_ns);
}

bool Host::idle() {
  applyControl(sched_.simTimeNs());
  waitWhilePaused(sched_.simTimeNs());
  return repace_ || new_rtf_.has_value();
}

bool Host::repace(std::optional<double>& rtf) {
  bool again = repace_;
  repace_ = false;
  if (new_rtf_) {
    rtf = *new_rtf_;
    new_rtf_.reset();
    again = true;
  }
  return again;
}

bool Host::afterTick(int64_t sim_ns, uint64_t iteration) {
  if (iteration == 1)
    first_tick_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - opt_.started).count();
  control(sim_ns);
  if ((iteration & 1023) == 0 && !broker_warned_) {
    // the broker failed after the run began (a host needs it only for tools): said once
    std::lock_guard<std::mutex> lock(outside_m_);
    if (!broker_error_.empty()) {
      broker_warned_ = true;
      std::fprintf(stderr, "catsim-host: warning: %s\n", printable(broker_error_).c_str());
    }
  }
  if (opt_.progress && (iteration & 255) == 0) {
    auto now = std::chrono::steady_clock::now();
    if (now - last_progress_ > std::chrono::milliseconds(200)) {
      last_progress_ = now;
      printProgress(static_cast<double>(sim_ns) * 1e-9, std::chrono::duration<double>(now - run_started_).count(),
                    sc_.duration, false);
    }
  }
  return stop_request_.empty();
}

std::pair<const catsim_host_api_t*, void*> Host::addMirrorInstance() {
  setup();
  auto in = std::make_unique<Instance>();
  in->host = this;
  in->spec.name = "fixture";
  // a test reads outputs in bulk after many ticks: its queues hold all iceoryx allows
  auto deep = [&](const ResolvedTopic& t) {
    in->owned_specs.push_back(*t.spec);
    in->owned_specs.back().queue = std::max<uint32_t>(fixtureQueue(opt_.mirror_queue, t.max_size), 1);
    return ResolvedTopic{t.declared, t.name, &in->owned_specs.back(), t.max_size};
  };
  for (auto& other : instances_) {
    if (in->spec.robot.empty()) in->spec.robot = other->spec.robot;
    for (auto& t : other->spec.subscribes) in->spec.publishes.push_back(t);
    for (auto& t : other->spec.publishes) in->spec.subscribes.push_back(deep(t));
  }
  in->owned_specs.push_back(TopicSpec{});
  TopicSpec& clock = in->owned_specs.back();
  clock.name = kClockTopic;
  clock.type = kClockType;
  clock.info = &msg::Traits<msg::rosgraph_msgs::Clock>::info();
  clock.max_size = clock.info->size;
  clock.queue = 64;
  in->spec.subscribes.push_back({kClockTopic, kClockTopic, &clock, clock.max_size});
  void* ctx = in.get();
  mirrors_.push_back(std::move(in));
  return {hostApiTable(), ctx};
}

StopReason Host::run(std::optional<uint64_t> max_ticks) {
  setup();
  if (stop_signal || !bus_ || sched_.size() < instances_.size()) return StopReason::kSignal;  // stopped in start-up
  RunLimits lim;
  lim.end_ns = sc_.duration ? std::llround(*sc_.duration * 1e9) : INT64_MAX;
  lim.max_ticks = max_ticks;
  lim.rtf = opt_.rtf;
  lim.timed = opt_.stats;
  lim.stop = &stop_signal;
  run_started_ = last_progress_ = std::chrono::steady_clock::now();
  StopReason why = sched_.run(lim, *this);
  if (why == StopReason::kPluginError) failure_ = sched_.failure();
  if (opt_.progress)
    printProgress(static_cast<double>(sched_.simTimeNs()) * 1e-9,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started_).count(), sc_.duration,
                  true);
  if (why == StopReason::kRequested && !opt_.quiet)
    std::fprintf(stderr, "[info] %s (the run ends at %.3f s of sim time)\n", printable(stop_request_).c_str(),
                 static_cast<double>(sched_.simTimeNs()) * 1e-9);
  return why;
}

void Host::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  // every instance's shutdown runs, even after another failed
  char err[CATSIM_ERROR_LENGTH];
  for (auto& in : instances_) {
    if (!in->self || !in->configured) continue;
    err[0] = '\0';
    if (in->plugin.api->shutdown(in->self, err, sizeof err) != 0) {
      std::string line = "plugin " + in->spec.name + " failed to shut down: " + err;
      // the plugin that stopped the run failing again as it shuts down says nothing new
      if (failure_.empty())
        failure_ = line;
      else if (failure_.find("plugin " + in->spec.name + " ") != 0)
        std::fprintf(stderr, "catsim-host: warning: %s\n", printable(line).c_str());
    }
  }
  for (auto& in : instances_)
    if (in->self) {
      in->plugin.api->destroy(in->self);
      in->self = nullptr;
    }
  {
    std::lock_guard<std::mutex> lock(outside_m_);
    requests_stop_ = true;
  }
  outside_cv_.notify_all();
  if (broker_thread_.joinable()) broker_thread_.join();
  requests_.reset();
  asks_.reset();
  control_.reset();
  pubs_.clear();
  shared_subs_.clear();
  subs_.clear();
  mirrors_.clear();
  clock_pub_.reset();
  graph_pub_.reset();
  watch_.reset();
  instances_.clear();  // every object a library made is gone (the libraries stay mapped)
  bus_.reset();
}

std::string Host::statsReport() const {
  RunFigures f;
  f.sim_s = static_cast<double>(sched_.simRunNs()) * 1e-9;
  f.wall_s = sched_.wallSeconds();
  f.first_tick_s = first_tick_s_;
  f.pool_mib = static_cast<double>(plan_.bytes) / (1 << 20);
  f.startup = &startup_;
  f.sched = &sched_;
  f.thread_busy_ns = sched_.threadBusyNs();
  f.messages[kClockTopic] = clock_pub_ ? clock_pub_->published() : 0;
  for (auto& p : pubs_) f.messages[p->topic] += p->count;
  return core::statsReport(f);
}

}  // namespace catsim::core
