// The story of a run: check the scenario's budget, load the libraries, start the broker
// gateway, create and configure every instance, schedule them, publish the graph; then tick
// until the end, world control answering /catsim/control between ticks; then shut down.
#include "host.hpp"
#include "isolate.hpp"

#include "../bus/protocol.hpp"
#include "graph_publisher.hpp"
#include "report.hpp"

#include <catsim/strings.hpp>

#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/text.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

BudgetDemand budgetDemand(const Scenario& sc) {
  BudgetDemand d;
  d.origin = sc.file;
  for (auto& in : sc.instances) {
    for (uint32_t k = 0; k < in.manifest->any_topics; ++k) d.any_channels.push_back(in.manifest->any_max_size);
    for (bool pub : {true, false})
      for (auto& t : pub ? in.publishes : in.subscribes)
        d.uses.push_back({t.name, t.spec->type, t.max_size, t.spec->history, pub, t.spec->external, in.name.size()});
  }
  return d;
}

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
  // a stop at any stage ends start-up there: run() then returns at once and shutdown()
  // undoes what was done (the README's promise holds from the first moment)
  plan_ = planBudget(budgetDemand(sc_), {opt_.external_broker});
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
      throw Error("--isolated: " + std::to_string(threads - 1) +
                  " other thread(s) run in this process (a plugin library started them as it loaded, or the program "
                  "embedding the host did); a host enters private namespaces only from a process of one thread");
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
  if (broker && !opt_.external_broker) {
    Bus::checkNoBroker();
    acquireHostLock();  // one host an IPC world, its broker started or not
  }
  bus_ = Bus::host();
  bus_->setOfferRoom(plan_.offer_room, plan_.offer_publishers, plan_.listen_subscribers);
  clock_pub_ = bus_->advertise(kClockTopic, kClockType, 1, sizeof(msg::rosgraph_msgs::Clock));
  clock_published_ = &published_[kClockTopic];
  graph_pub_ = bus_->advertise(kGraphTopic, kGraphType, 1, plan_.graph_bytes);
  control_ = std::make_unique<WorldControl>(bus_->subscribe(kControlTopic, kControlType, 16, 0), stop_signal, stop_,
                                            opt_.quiet);
  if (broker)
    gateway_ = std::make_unique<BrokerGateway>(
        *bus_, plan_,
        GatewayOptions{opt_.runtime_name, opt_.external_broker, opt_.watch_tools, !opt_.eager_broker && !external});
  bool created = createInstances(std::move(loaded));
  startup_.configure = since(t);
  if (!created) return;
  schedule();
  publishGraph(*graph_pub_, instances_, sc_.file, sc_.step_ns, plan_.graph_bytes);
  if (gateway_) gateway_->configured(gatewayChannels());
  // the first tick needs the broker only when a process of its own takes part from the start
  // (an external controller, a bridge's peer): then the host waits for it
  if (external) {
    if (!gateway_->waitUp(stop_signal)) return;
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
    publishers_current_ = false;
  }
  // the specs now live in instances_; keep the scenario's list consistent for readers
  sc_.instances.clear();
  char err[CATSIM_ERROR_LENGTH];
  for (auto& in : instances_) {
    if (stopped()) return false;
    err[0] = '\0';
    in->self = in->plugin.api->create(hostApiTable(), in.get(), err, sizeof err);
    if (!in->self)
      throw Error(in->spec.origin + ": plugin " + in->spec.name + " could not be created: " + err + in->spec.set_by);
  }
  // those that take every channel (recorders) configure last, so the channels others advertise
  // as they configure (a player's, a Python controller's) are theirs too (see advertiseAny)
  std::vector<Instance*> order;
  for (bool all : {false, true})
    for (auto& in : instances_)
      if ((in->spec.manifest->subscribes_all != 0) == all) order.push_back(in.get());
  for (Instance* in : order) {
    if (stopped()) return false;
    err[0] = '\0';
    // a plugin that failed to configure is shut down like the others (it may hold files)
    in->configured = true;
    if (in->plugin.api->configure(in->self, err, sizeof err) != 0) {
      if (stopped()) return false;  // it gave up as asked (Context::stopping)
      throw Error(in->spec.origin + ": plugin " + in->spec.name + " failed to configure: " + err + in->spec.set_by);
    }
  }
  return !stopped();
}

void Host::schedule() {
  for (auto& in : instances_) {
    int ph = static_cast<int>(in->spec.manifest->phase);
    const auto* api = in->plugin.api;
    Task t;
    t.name = in->spec.name;
    t.label = "plugin " + in->spec.name + " (" + in->spec.manifest->name + ", " + in->spec.origin + ")";
    t.fn = ph == 0 ? api->pre_step : ph == 1 ? api->step : api->post_step;
    t.self = in->self;
    t.phase = ph;
    t.priority = in->spec.priority;
    t.order = in->spec.order;
    t.rate = in->spec.rate;
    for (auto& r : in->spec.subscribes) t.reads.push_back(r.name);
    for (auto& w : in->spec.publishes) t.writes.push_back(w.name);
    // a recorder reads every channel; a player may write any: neither shares a wave
    t.reads_all = in->spec.manifest->subscribes_all > 0 || in->spec.manifest->any_topics > 0 ||
                  in->spec.manifest->sub_any_topics > 0;
    if (!in->spec.manifest->runs_on.empty())
      for (auto& r : in->spec.subscribes)
        if (r.declared == in->spec.manifest->runs_on) {
          t.trigger = &published_[r.name];
          watched_.insert(r.name);
        }
    t.hot = &in->hot;
    sched_.add(std::move(t));
  }
  // the publishers of topics no trigger watches count on their own line from now on (a
  // publisher made later asks watched())
  scheduled_ = true;
  for (auto& p : pubs_)
    if (!watched_.count(p->topic)) p->topic_published = &p->unwatched;
  int threads = opt_.threads ? *opt_.threads : sc_.threads;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sched_.setThreads(threads);
  if (bus_) sched_.setGate(&bus_->gate());
  if (opt_.always_parallel) sched_.setAlwaysParallel();
}

GatewayChannels Host::gatewayChannels() const {
  // external topics go to the broker from the start; channels the host subscribes that
  // nothing in it publishes come from other processes (a second host with the world, a tool)
  GatewayChannels g;
  std::set<std::pair<std::string, std::string>> published, external;
  for (auto& in : instances_)
    for (bool pub : {true, false})
      for (auto& t : pub ? in->spec.publishes : in->spec.subscribes) {
        if (pub) published.emplace(t.name, t.spec->type);
        if (!t.spec->external) continue;
        external.emplace(t.name, t.spec->type);
      }
  for (auto& p : pubs_)
    if (external.count({p->topic, p->type})) g.external_out.emplace(p->topic, p->type);
  for (auto& s : subs_)
    if (external.count({s->topic, s->type})) g.external_in.emplace(s->topic, s->type);
  // only beside other hosts (on an external broker): with its own broker, what other
  // processes publish comes from tools, which ask ("listen"), and the broker's subscriber
  // ports stay for the tools' own subscriptions
  if (!opt_.external_broker) return g;
  for (auto& s : subs_)
    if (!published.count({s->topic, s->type}) && !external.count({s->topic, s->type}) && !isReservedTopic(s->topic))
      g.wanted.emplace(s->topic, s->type);
  return g;
}

void Host::publishClock(int64_t sim_ns) {
  auto loaned = clock_pub_->loan(sizeof(msg::rosgraph_msgs::Clock));
  if (!loaned) return;  // a tool holding every chunk must not stop the simulation
  void* p = *loaned;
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

bool Host::repace(std::optional<double>& rtf) {
  return control_->repace(rtf);
}

bool Host::pace(std::chrono::steady_clock::time_point until) {
  return control_->pace(until, sched_.simTimeNs());
}

void Host::refreshHot() {
  for (auto& in : instances_) {
    in->hot.clear();
    // a plugin of a few ports (a car's controller): a large one's loop is its own
    if (in->pubs.size() + in->subs.size() > 16) continue;
    in->hot.push_back(in->self);
    for (auto& [name, p] : in->pubs) {
      in->hot.push_back(p);
      p->pub->hotLines(in->hot);
    }
    for (auto& [name, s] : in->subs) {
      in->hot.push_back(s);
      s->sub->hotLines(in->hot);
    }
  }
}

bool Host::afterTick(int64_t sim_ns, uint64_t iteration) {
  if (iteration == 1)
    first_tick_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - opt_.started).count();
  // the ports' rings and free chunks settle in the first ticks; later, now and then
  if (iteration == 2 || iteration == 16 || (iteration & 4095) == 0) {
    refreshHot();
    sched_.hotChanged();
  }
  control_->afterTick(sim_ns);
  if ((iteration & 1023) == 0 && gateway_ && !broker_warned_) {
    // the broker failed after the run began (a host needs it only for tools): said once
    std::string e = gateway_->error();
    if (!e.empty()) {
      broker_warned_ = true;
      std::fprintf(stderr, "catsim-host: warning: %s\n", printable(e).c_str());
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

const catsim_host_api_t* Host::addEndpoint(std::unique_ptr<Instance> endpoint) {
  endpoint->host = this;
  endpoints_.push_back(std::move(endpoint));
  return hostApiTable();
}

StopReason Host::run(std::optional<uint64_t> max_ticks, const std::function<bool()>* until) {
  setup();
  if (stopped() || !bus_ || sched_.size() < instances_.size()) return StopReason::kSignal;  // stopped in start-up
  RunLimits lim;
  lim.end_ns = sc_.duration ? std::llround(*sc_.duration * 1e9) : INT64_MAX;
  lim.max_ticks = max_ticks;
  lim.rtf = opt_.rtf;
  lim.timed = opt_.stats;
  lim.stop = &stop_signal;
  lim.stop_too = &stop_;
  lim.until = until;
  control_->holdWhilePaused(sched_.simTimeNs());  // a host started paused waits before its first tick
  if (stopped()) return StopReason::kSignal;
  run_started_ = last_progress_ = std::chrono::steady_clock::now();
  StopReason why = sched_.run(lim, *this);
  if (why == StopReason::kPluginError) failure_ = sched_.failure();
  if (opt_.progress && sc_.duration)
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
  // every instance's shutdown runs, even after another failed. Those whose manifests say
  // parallel_shutdown (files to finish: a recording's CSVs, a figure) each run on a thread of their own
  // beside the others; their log lines and failures are told after, in the scenario's order
  struct Done {
    Instance* in;
    int rc{0};
    std::string err, log;
  };
  std::vector<Done> done;
  for (auto& in : instances_)
    if (in->self && in->configured) done.push_back(Done{in.get(), 0, {}, {}});
  auto shut = [](Done& d) {
    char err[CATSIM_ERROR_LENGTH];
    err[0] = '\0';
    d.rc = d.in->plugin.api->shutdown(d.in->self, err, sizeof err);
    d.err = err;
  };
  std::vector<std::thread> threads;
  for (Done& d : done)
    if (d.in->spec.manifest->parallel_shutdown) {
      d.in->log_to = &d.log;
      threads.emplace_back(shut, std::ref(d));
    }
  for (Done& d : done)
    if (!d.in->log_to) shut(d);
  for (auto& t : threads) t.join();
  for (Done& d : done) {
    if (d.in->log_to) {
      d.in->log_to = nullptr;
      std::fputs(d.log.c_str(), stderr);
    }
    if (d.rc == 0) continue;
    std::string line = "plugin " + d.in->spec.name + " failed to shut down: " + d.err;
    // the plugin that stopped the run failing again as it shuts down says nothing new
    if (failure_.empty())
      failure_ = line;
    else if (failure_.find("plugin " + d.in->spec.name + " ") != 0)
      std::fprintf(stderr, "catsim-host: warning: %s\n", printable(line).c_str());
  }
  for (auto& in : instances_)
    if (in->self) {
      in->plugin.api->destroy(in->self);
      in->self = nullptr;
    }
  gateway_.reset();  // its thread and broker ports first
  releaseHostLock();
  control_.reset();
  pubs_.clear();
  shared_subs_.clear();
  subs_.clear();
  endpoints_.clear();
  clock_pub_.reset();
  graph_pub_.reset();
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
