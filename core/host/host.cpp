#include "host.hpp"

#include "../sched/rate.hpp"

#include <catsim/msg/codec.hpp>
#include <catsim/msg/types.hpp>

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace catsim::core {

std::atomic<int> Host::stop_signal{0};

/// a publisher as a plugin holds it
struct Host::PubHandle {
  Host* host;
  std::unique_ptr<Bus::Pub> pub;
  std::string topic;
  uint32_t max_size;
  uint64_t count{0};
  uint64_t* topic_published{nullptr};  // every publish on this topic inside the host
};

struct Host::SubHandle {
  Host* host;
  std::unique_ptr<Bus::Sub> sub;
  std::string topic;
  const uint64_t* topic_published{nullptr};
  uint64_t seen{0};  // topic_published when the queue was last found empty
};

struct Host::Instance {
  Host* host;
  InstanceSpec spec;
  LoadedPlugin plugin;
  void* self{nullptr};
  uint64_t seed{0};
  std::map<std::string, PubHandle*> pubs;  // by resolved topic
  std::map<std::string, SubHandle*> subs;
  std::vector<std::string> resolved_cache;  // strings returned through the C ABI
  std::deque<TopicSpec> owned_specs;        // specs this instance made for itself (stable addresses)
  // figures for --stats
  uint64_t calls{0};
  int64_t total_ns{0}, max_ns{0};
  int64_t last_run_ns{0};
};

/// one scheduled call: kept small and contiguous for the tick loop
struct Host::Slot {
  catsim_step_fn fn;
  void* self;
  Instance* inst;
  Rate rate;
  int64_t due_ns;
  int64_t k;
};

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

void copyErr(char* err, size_t n, const std::string& s) {
  if (err && n) std::snprintf(err, n, "%s", s.c_str());
}

const ResolvedTopic* findTopic(const std::vector<ResolvedTopic>& list, const std::string& asked,
                               const std::string& resolved) {
  // a per-vehicle topic is asked for by its full name ("~/vel" would be every vehicle's)
  for (auto& t : list)
    if ((t.declared == asked && !t.spec->per_vehicle) || t.name == resolved) return &t;
  return nullptr;
}

}  // namespace

/// the C ABI the host offers plugins (catsim_host_api_t)
struct HostApi {
  static Host::Instance* I(void* ctx) { return static_cast<Host::Instance*>(ctx); }

  static void log(void* ctx, int level, const char* text) {
    static const char* kNames[] = {"debug", "info", "warn", "error"};
    if (level < CATSIM_LOG_WARN && I(ctx)->host->opt_.quiet) return;
    std::fprintf(stderr, "[%s] %s: %s\n", kNames[std::clamp(level, 0, 3)], I(ctx)->spec.name.c_str(), text);
  }

  static int paramFrom(const std::map<std::string, ParamValue>& ps, const char* name, int type, void* out) {
    auto it = ps.find(name);
    if (it == ps.end()) return 1;
    const ParamValue& v = it->second;
    switch (type) {
      case CATSIM_PARAM_BOOL:
        if (v.type != ParamType::kBool) return 2;
        *static_cast<uint8_t*>(out) = v.b;
        return 0;
      case CATSIM_PARAM_INT:
        if (v.type != ParamType::kInt) return 2;
        *static_cast<int64_t*>(out) = v.i;
        return 0;
      case CATSIM_PARAM_DOUBLE:
        if (v.type != ParamType::kDouble && v.type != ParamType::kInt) return 2;
        *static_cast<double*>(out) = v.d;
        return 0;
      case CATSIM_PARAM_STRING:
        if (v.type != ParamType::kString) return 2;
        *static_cast<const char**>(out) = v.s.c_str();
        return 0;
      default:
        return 2;
    }
  }

  static int param(void* ctx, const char* name, int type, void* out) {
    return paramFrom(I(ctx)->spec.params, name, type, out);
  }

  static const char* robot(void* ctx) { return I(ctx)->spec.robot.c_str(); }
  static const char* instanceName(void* ctx) { return I(ctx)->spec.name.c_str(); }
  static uint64_t seed(void* ctx) { return I(ctx)->seed; }

  static std::string resolveFor(Host::Instance* in, const std::string& topic) {
    if (topic.empty()) return topic;
    // a remapped declared name resolves to its remapped channel
    for (auto* list : {&in->spec.publishes, &in->spec.subscribes})
      for (auto& t : *list)
        if (t.declared == topic && !t.spec->per_vehicle) return t.name;
    try {
      return resolveTopic(topic, in->spec.robot, "");
    } catch (const UserError&) {
      return topic;
    }
  }

  static const char* resolve(void* ctx, const char* topic) {
    auto* in = I(ctx);
    in->resolved_cache.push_back(resolveFor(in, topic ? topic : ""));
    return in->resolved_cache.back().c_str();
  }

  // a publisher port for an instance, counted for the take() fast path; throws UserError
  static Host::PubHandle* addPub(Host::Instance* in, const std::string& name, const std::string& type, uint32_t history,
                                 uint32_t max_size) {
    auto h = std::make_unique<Host::PubHandle>(
        Host::PubHandle{in->host, in->host->bus_->advertise(name, type, history), name, max_size, 0});
    h->topic_published = &in->host->published_[name];
    Host::PubHandle* raw = h.get();
    in->pubs[name] = raw;
    in->host->pubs_.push_back(std::move(h));
    return raw;
  }

  static void* advertise(void* ctx, const char* topic, const char* type, const char* md5, char* err, size_t n) {
    auto* in = I(ctx);
    std::string asked = topic ? topic : "";
    std::string name = resolveFor(in, asked);
    const ResolvedTopic* t = findTopic(in->spec.publishes, asked, name);
    if (!t && in->spec.manifest.any_topics) return advertiseAny(in, name, type ? type : "", err, n);
    if (!t) {
      copyErr(err, n,
              "advertise(" + asked + "): the manifest of " + in->spec.manifest.name +
                  " declares no such topic under publishes");
      return nullptr;
    }
    if (t->spec->type != type || std::strcmp(t->spec->info->md5, md5) != 0) {
      copyErr(err, n,
              "advertise(" + asked + "): the manifest declares " + t->spec->type + " but the plugin uses " + type);
      return nullptr;
    }
    if (auto it = in->pubs.find(t->name); it != in->pubs.end()) return it->second;
    try {
      return addPub(in, t->name, t->spec->type, t->spec->history, t->max_size);
    } catch (const std::exception& e) {
      copyErr(err, n, e.what());
      return nullptr;
    }
  }

  // a topic known only at run time: checked here as the scenario checks declared ones
  static void* advertiseAny(Host::Instance* in, const std::string& name, const std::string& type, char* err, size_t n) {
    std::string bad = checkTopicName(name);
    if (!bad.empty()) {
      copyErr(err, n, "advertise(" + name + "): topic " + bad);
      return nullptr;
    }
    const msg::TypeInfo* info = msg::findType(type);
    if (!info) {
      copyErr(err, n, "advertise(" + name + "): unknown message type " + type);
      return nullptr;
    }
    if (auto it = in->pubs.find(name); it != in->pubs.end()) return it->second;
    for (auto& other : in->host->instances_)
      for (auto* list : {&other->spec.publishes, &other->spec.subscribes})
        for (auto& t : *list)
          if (t.name == name && t.spec->type != type) {
            copyErr(err, n,
                    "advertise(" + name + "): it is " + t.spec->type + " for " + other->spec.name + ", not " + type);
            return nullptr;
          }
    if (in->pubs.size() >= in->spec.manifest.any_topics + in->spec.publishes.size()) {
      copyErr(err, n,
              "advertise(" + name + "): more than the " + std::to_string(in->spec.manifest.any_topics) +
                  " channels the manifest's publishes_any allows");
      return nullptr;
    }
    try {
      return addPub(in, name, type, 0, in->spec.manifest.any_max_size);
    } catch (const std::exception& e) {
      copyErr(err, n, e.what());
      return nullptr;
    }
  }

  static void* subscribe(void* ctx, const char* topic, const char* type, const char* md5, char* err, size_t n) {
    auto* in = I(ctx);
    std::string asked = topic ? topic : "";
    std::string name = resolveFor(in, asked);
    const ResolvedTopic* t = findTopic(in->spec.subscribes, asked, name);
    if (!t) {
      copyErr(err, n,
              "subscribe(" + asked + "): the manifest of " + in->spec.manifest.name +
                  " declares no such topic under subscribes");
      return nullptr;
    }
    if (t->spec->type != type || std::strcmp(t->spec->info->md5, md5) != 0) {
      copyErr(err, n,
              "subscribe(" + asked + "): the manifest declares " + t->spec->type + " but the plugin uses " + type);
      return nullptr;
    }
    if (auto it = in->subs.find(t->name); it != in->subs.end()) return it->second;
    // late joiners get what a publisher keeps in its history
    uint32_t history = 0;
    for (auto& other : in->host->instances_)
      for (auto& p : other->spec.publishes)
        if (p.name == t->name) history = std::max(history, p.spec->history);
    try {
      auto h = std::make_unique<Host::SubHandle>(Host::SubHandle{
          in->host, in->host->bus_->subscribe(t->name, t->spec->type, t->spec->queue, history), t->name});
      h->topic_published = &in->host->published_[t->name];
      in->subs[t->name] = h.get();
      in->host->subs_.push_back(std::move(h));
      return in->subs[t->name];
    } catch (const std::exception& e) {
      copyErr(err, n, e.what());
      return nullptr;
    }
  }

  static void* loan(void* pub, size_t size, char* err, size_t n) {
    auto* p = static_cast<Host::PubHandle*>(pub);
    if (size > p->max_size) {
      copyErr(err, n,
              "a message of " + std::to_string(size) + " bytes on " + p->topic + " exceeds the max_size of " +
                  std::to_string(p->max_size) + " its manifest declares");
      return nullptr;
    }
    std::string why;
    void* chunk = p->pub->loan(static_cast<uint32_t>(size), why);
    if (!chunk) copyErr(err, n, p->topic + ": " + why);
    return chunk;
  }

  static int publish(void* pub, void* payload, size_t used) {
    auto* p = static_cast<Host::PubHandle*>(pub);
    p->pub->publish(payload, static_cast<uint32_t>(used), p->host->sim_ns_);
    ++p->count;
    ++*p->topic_published;
    return 0;
  }

  static void discard(void* pub, void* payload) { static_cast<Host::PubHandle*>(pub)->pub->discard(payload); }

  static int take(void* sub, const void** payload, catsim_msg_info_t* info) {
    auto* s = static_cast<Host::SubHandle*>(sub);
    // nothing published inside the host since the queue was last empty: skip asking the
    // broker, except every 16th tick (messages from other processes arrive that way)
    if (*s->topic_published == s->seen && (s->host->iteration_ & 15) != 0) return 0;
    ChunkMeta m;
    if (!s->sub->take(payload, &m)) {
      s->seen = *s->topic_published;
      return 0;
    }
    *info = catsim_msg_info_t{m.sim_time_ns, m.seq, m.used};
    return 1;
  }

  static void release(void* sub, const void* payload) { static_cast<Host::SubHandle*>(sub)->sub->release(payload); }

  static void requestStop(void* ctx, const char* reason) {
    auto* in = I(ctx);
    if (in->host->stop_request_.empty()) in->host->stop_request_ = in->spec.name + ": " + (reason ? reason : "");
  }

  static const VehicleSpec* vehicle(void* ctx, int i) {
    auto& vs = I(ctx)->host->sc_.vehicles;
    return i >= 0 && static_cast<size_t>(i) < vs.size() ? &vs[static_cast<size_t>(i)] : nullptr;
  }
  static int vehicleCount(void* ctx) { return static_cast<int>(I(ctx)->host->sc_.vehicles.size()); }
  static const char* vehicleRobot(void* ctx, int i) {
    const VehicleSpec* v = vehicle(ctx, i);
    return v ? v->robot.c_str() : "";
  }
  static int vehicleTopics(void* ctx, int i) {
    const VehicleSpec* v = vehicle(ctx, i);
    return v && v->topics ? 1 : 0;
  }
  static int vehicleParam(void* ctx, int i, const char* name, int type, void* out) {
    const VehicleSpec* v = vehicle(ctx, i);
    if (!v) return 1;
    return paramFrom(v->params, name, type, out);
  }

  static int hasSubscribers(void* pub) { return static_cast<Host::PubHandle*>(pub)->pub->hasSubscribers() ? 1 : 0; }

  static int subscriptionCount(void* ctx) { return static_cast<int>(I(ctx)->spec.subscribes.size()); }
  static const char* subscriptionTopic(void* ctx, int i) {
    auto& s = I(ctx)->spec.subscribes;
    return i >= 0 && static_cast<size_t>(i) < s.size() ? s[static_cast<size_t>(i)].name.c_str() : "";
  }
  static const char* subscriptionType(void* ctx, int i) {
    auto& s = I(ctx)->spec.subscribes;
    return i >= 0 && static_cast<size_t>(i) < s.size() ? s[static_cast<size_t>(i)].spec->type.c_str() : "";
  }

  static const catsim_host_api_t* table() {
    static const catsim_host_api_t t{sizeof(catsim_host_api_t),
                                     CATSIM_API_VERSION,
                                     &log,
                                     &param,
                                     &robot,
                                     &instanceName,
                                     &seed,
                                     &advertise,
                                     &subscribe,
                                     &loan,
                                     &publish,
                                     &discard,
                                     &take,
                                     &release,
                                     &requestStop,
                                     &resolve,
                                     &vehicleCount,
                                     &vehicleRobot,
                                     &vehicleTopics,
                                     &vehicleParam,
                                     &hasSubscribers,
                                     &subscriptionCount,
                                     &subscriptionTopic,
                                     &subscriptionType};
    return &t;
  }
};

Host::Host(Scenario scenario, HostOptions options) : sc_(std::move(scenario)), opt_(std::move(options)) {
  if (opt_.seed) sc_.seed = *opt_.seed;
  if (opt_.duration) sc_.duration = opt_.duration;
  if (opt_.runtime_name.empty()) opt_.runtime_name = "catsim_host_" + std::to_string(::getpid());
  if (sc_.clock_rate > 0) clock_rate_ = Rate{std::llround(sc_.clock_rate * 1e6), 1000000};
}

Host::~Host() {
  shutdown();
}

void Host::checkLimits() {
  // ports: every declared publisher and subscriber, plus the host's own
  uint64_t pubs = 2, subs = 0;
  std::map<std::string, ChannelDemand> demand;
  demand["/clock"] = {msg::Traits<msg::rosgraph_msgs::Clock>::info().size, 0, opt_.mirror_queue};
  demand["/catsim/graph"] = {64 * 1024, 1, 0};
  for (auto& in : sc_.instances) {
    pubs += in.publishes.size() + in.manifest.any_topics;
    subs += in.subscribes.size();
    for (uint32_t k = 0; k < in.manifest.any_topics; ++k)
      demand["(any " + in.name + " " + std::to_string(k) + ")"] = {in.manifest.any_max_size, 0, 8};
    for (auto& t : in.publishes) {
      auto& d = demand[t.name];
      d.max_size = std::max(d.max_size, t.max_size);
      d.history += t.spec->history;
      d.queued += 8 + opt_.mirror_queue;  // a fixture holds up to its queue depth of outputs
    }
    for (auto& t : in.subscribes) {
      auto& d = demand[t.name];
      d.max_size = std::max(d.max_size, t.max_size);
      d.queued += t.spec->queue + 2;
    }
  }
  const std::string at = sc_.file + ": ";
  if (pubs > kMaxPublishers - kReservedPublishers)
    throw UserError(at + "plugins: the scenario declares " + std::to_string(pubs) +
                    " publishers; the iceoryx broker allows " + std::to_string(kMaxPublishers) +
                    " machine-wide, of which catsim keeps " + std::to_string(kReservedPublishers) +
                    " for the broker and tools (switch off per-robot topics you do not need)");
  if (subs > kMaxSubscribers - kReservedSubscribers)
    throw UserError(at + "plugins: the scenario declares " + std::to_string(subs) +
                    " subscribers; the iceoryx broker allows " + std::to_string(kMaxSubscribers) +
                    " machine-wide, of which catsim keeps " + std::to_string(kReservedSubscribers) +
                    " for the broker and tools");
  std::vector<ChannelDemand> list;
  for (auto& [k, v] : demand) list.push_back(v);
  plan_ = planPools(list);
  const PoolPlan& plan = plan_;
  if (plan.pools.size() > kMaxMemPools)
    throw UserError(at + "the scenario's channels need " + std::to_string(plan.pools.size()) +
                    " memory pools; iceoryx allows " + std::to_string(kMaxMemPools));
  if (!opt_.external_broker) {
    struct statvfs vs {};
    if (::statvfs("/dev/shm", &vs) == 0) {
      uint64_t free_bytes = uint64_t{vs.f_bavail} * vs.f_frsize;
      // the broker's management segment (port tables) comes on top of the pools
      constexpr uint64_t kMgmt = 80ull << 20;
      if (plan.bytes + kMgmt > free_bytes)
        throw UserError(at + "the scenario's channels need " + std::to_string((plan.bytes + kMgmt) >> 20) +
                        " MiB of shared memory but /dev/shm has " + std::to_string(free_bytes >> 20) +
                        " MiB free (lower max_size or queue depths, or grow /dev/shm)");
    }
  }
}

void Host::startBus() {
  bus_ = opt_.external_broker ? Bus::attach(opt_.runtime_name) : Bus::embedded(plan_, opt_.runtime_name);
}

void Host::setup() {
  if (set_up_) return;
  set_up_ = true;
  // the whole scenario is checked before any library loads, and every library
  // before the broker starts or any instance is created
  using C = std::chrono::steady_clock;
  auto mark = [&](double& into, C::time_point& since) {
    auto now = C::now();
    into = std::chrono::duration<double>(now - since).count();
    since = now;
  };
  C::time_point t = C::now();
  startup_.scenario = std::chrono::duration<double>(t - opt_.started).count();
  checkLimits();
  std::vector<LoadedPlugin> loaded;
  for (auto& spec : sc_.instances) loaded.push_back(loadPlugin(spec.manifest));
  mark(startup_.libraries, t);
  startBus();
  mark(startup_.broker, t);
  clock_pub_ = bus_->advertise("/clock", "rosgraph_msgs/Clock", 1);
  clock_published_ = &published_["/clock"];
  graph_pub_ = bus_->advertise("/catsim/graph", "std_msgs/String", 1);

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
  for (auto& in : instances_) {
    char err[1024] = {0};
    in->self = in->plugin.api->create(HostApi::table(), in.get(), err, sizeof err);
    if (!in->self) throw UserError(in->spec.origin + ": plugin " + in->spec.name + " could not be created: " + err);
  }
  for (auto& in : instances_) {
    char err[1024] = {0};
    if (in->plugin.api->configure(in->self, err, sizeof err) != 0)
      throw UserError(in->spec.origin + ": plugin " + in->spec.name + " failed to configure: " + err);
  }
  mark(startup_.configure, t);
  // schedule: by phase, then priority, then scenario order
  for (auto& in : instances_) {
    int ph = static_cast<int>(in->spec.manifest.phase);
    const auto* api = in->plugin.api;
    catsim_step_fn fn = ph == 0 ? api->pre_step : ph == 1 ? api->step : api->post_step;
    phases_[ph].push_back(Slot{fn, in->self, in.get(), in->spec.rate, 0, 0});
  }
  for (auto& ph : phases_)
    std::stable_sort(ph.begin(), ph.end(), [](const Slot& a, const Slot& b) {
      if (a.inst->spec.manifest.priority != b.inst->spec.manifest.priority)
        return a.inst->spec.manifest.priority < b.inst->spec.manifest.priority;
      return a.inst->spec.order < b.inst->spec.order;
    });
  waitForConnections();
  publishGraph();
  mark(startup_.connect, t);
}

void Host::waitForConnections() {
  // iceoryx connects ports in the broker's discovery loop (every 100 ms): lock
  // step needs every channel between instances live before the first tick
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  std::set<std::string> offered{"/clock"};
  for (auto& p : pubs_) offered.insert(p->topic);
  for (;;) {
    std::string pending;
    for (auto& s : subs_)
      if (offered.count(s->topic) && !s->sub->connected()) pending += (pending.empty() ? "" : ", ") + s->topic;
    if (pending.empty()) return;
    if (std::chrono::steady_clock::now() > deadline)
      throw UserError("channels did not connect within 5 s: " + pending + " (is the broker overloaded?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Host::publishGraph() {
  std::ostringstream o;
  o << "host_pid: " << ::getpid() << "\nscenario: \"" << sc_.file << "\"\nstep_ns: " << sc_.step_ns << "\ntopics:\n";
  struct T {
    std::string type;
    uint32_t max_size{0};
    std::vector<std::string> pubs, subs;
  };
  std::map<std::string, T> topics;
  topics["/clock"] = {"rosgraph_msgs/Clock", msg::Traits<msg::rosgraph_msgs::Clock>::info().size, {"catsim-host"}, {}};
  for (auto& in : instances_) {
    for (auto& t : in->spec.publishes) {
      auto& e = topics[t.name];
      e.type = t.spec->type;
      e.max_size = std::max(e.max_size, t.max_size);
      e.pubs.push_back(in->spec.name);
    }
    for (auto& t : in->spec.subscribes) {
      auto& e = topics[t.name];
      e.type = t.spec->type;
      e.max_size = std::max(e.max_size, t.max_size);
      e.subs.push_back(in->spec.name);
    }
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s + "]";
  };
  for (auto& [name, t] : topics)
    o << "  - {name: " << name << ", type: " << t.type << ", max_size: " << t.max_size
      << ", publishers: " << list(t.pubs) << ", subscribers: " << list(t.subs) << "}\n";
  std::string text = o.str();
  std::string err;
  size_t size = sizeof(msg::std_msgs::String) + text.size();
  if (size > 64 * 1024) {
    text = text.substr(0, 64 * 1024 - sizeof(msg::std_msgs::String) - 64) + "\n# (truncated)\n";
    size = sizeof(msg::std_msgs::String) + text.size();
  }
  void* p = graph_pub_->loan(static_cast<uint32_t>(size), err);
  if (!p) throw UserError("cannot publish /catsim/graph: " + err);
  auto* m = new (p) msg::std_msgs::String{};
  char* tail = static_cast<char*>(p) + sizeof(msg::std_msgs::String);
  std::memcpy(tail, text.data(), text.size());
  m->data.bind(tail, static_cast<uint32_t>(text.size()));
  graph_pub_->publish(p, static_cast<uint32_t>(size), 0);
}

void Host::publishClock() {
  std::string err;
  void* p = clock_pub_->loan(sizeof(msg::rosgraph_msgs::Clock), err);
  if (!p) return;  // a tool holding every chunk must not stop the simulation
  new (p) msg::rosgraph_msgs::Clock{msg::Time::fromNs(sim_ns_)};
  clock_pub_->publish(p, sizeof(msg::rosgraph_msgs::Clock), sim_ns_);
  ++*clock_published_;
}

bool Host::runPhase(int phase) {
  char err[1024];
  for (Slot& s : phases_[phase]) {
    if (sim_ns_ < s.due_ns) continue;
    Instance* in = s.inst;
    catsim_step_info_t info{sim_ns_, sim_ns_ - in->last_run_ns, iteration_, 0};
    in->last_run_ns = sim_ns_;
    // the next due time after now, on the exact grid
    if (!s.rate.everyTick()) {
      do s.due_ns = dueTime(s.rate, ++s.k);
      while (s.due_ns <= sim_ns_);
    }
    err[0] = '\0';
    int rc;
    if (opt_.stats) {
      auto t0 = std::chrono::steady_clock::now();
      rc = s.fn(s.self, &info, err, sizeof err);
      int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
      ++in->calls;
      in->total_ns += ns;
      in->max_ns = std::max(in->max_ns, ns);
    } else {
      rc = s.fn(s.self, &info, err, sizeof err);
      ++in->calls;
    }
    if (rc != 0) {
      static const char* kHook[] = {"preStep", "step", "postStep"};
      char t[32];
      std::snprintf(t, sizeof t, "%.3f", sim_ns_ * 1e-9);
      failure_ = "plugin " + in->spec.name + " (" + in->spec.manifest.name + ", " + in->spec.origin + ") failed in " +
                 kHook[phase] + " at t=" + t + " s: " + err;
      return false;
    }
  }
  return true;
}

void Host::printProgress(bool final_line) {
  auto now = std::chrono::steady_clock::now();
  double wall = std::chrono::duration<double>(now - run_started_).count();
  double sim = sim_ns_ * 1e-9;
  double rtf = wall > 0 ? sim / wall : 0;
  char line[160];
  if (sc_.duration) {
    double left = rtf > 0 ? (*sc_.duration - sim) / rtf : 0;
    std::snprintf(line, sizeof line, "\rsim %.2f / %.2f s  rtf %.1fx  left %.1f s   ", sim, *sc_.duration, rtf,
                  std::max(0.0, left));
  } else {
    std::snprintf(line, sizeof line, "\rsim %.2f s  rtf %.1fx   ", sim, rtf);
  }
  std::fputs(line, stderr);
  if (final_line) std::fputs("\n", stderr);
  std::fflush(stderr);
}

std::pair<const catsim_host_api_t*, void*> Host::addMirrorInstance() {
  setup();
  auto in = std::make_unique<Instance>();
  in->host = this;
  in->spec.name = "fixture";
  // a test reads outputs in bulk after many ticks: its queues hold all iceoryx allows
  auto deep = [&](const ResolvedTopic& t) {
    in->owned_specs.push_back(*t.spec);
    in->owned_specs.back().queue = std::max<uint32_t>(opt_.mirror_queue, 1);
    return ResolvedTopic{t.declared, t.name, &in->owned_specs.back(), t.max_size};
  };
  for (auto& other : instances_) {
    if (in->spec.robot.empty()) in->spec.robot = other->spec.robot;
    for (auto& t : other->spec.subscribes) in->spec.publishes.push_back(t);
    for (auto& t : other->spec.publishes) in->spec.subscribes.push_back(deep(t));
  }
  static const TopicSpec kClock = [] {
    TopicSpec t;
    t.name = "/clock";
    t.type = "rosgraph_msgs/Clock";
    t.info = &msg::Traits<msg::rosgraph_msgs::Clock>::info();
    t.max_size = sizeof(msg::rosgraph_msgs::Clock);
    t.queue = 64;
    return t;
  }();
  in->spec.subscribes.push_back({"/clock", "/clock", &kClock, kClock.max_size});
  void* ctx = in.get();
  mirrors_.push_back(std::move(in));
  connections_pending_ = true;
  return {HostApi::table(), ctx};
}

StopReason Host::run(std::optional<uint64_t> max_ticks) {
  setup();
  if (connections_pending_) {
    waitForConnections();
    connections_pending_ = false;
  }
  const int64_t dt = sc_.step_ns;
  const int64_t end_ns = sc_.duration ? std::llround(*sc_.duration * 1e9) : INT64_MAX;
  run_started_ = last_progress_ = std::chrono::steady_clock::now();
  const int64_t sim_start = sim_ns_;
  uint64_t ticks = 0;
  StopReason why = StopReason::kDuration;
  for (;;) {
    if (sim_ns_ + dt > end_ns) {
      why = StopReason::kDuration;
      break;
    }
    if (max_ticks && ticks >= *max_ticks) {
      why = StopReason::kTicks;
      break;
    }
    if (stop_signal.load(std::memory_order_relaxed)) {
      why = StopReason::kSignal;
      break;
    }
    sim_ns_ += dt;
    ++iteration_;
    ++ticks;
    if (!runPhase(0) || !runPhase(1) || !runPhase(2)) {
      why = StopReason::kPluginError;
      break;
    }
    // /clock goes out when someone listens (a tool, a recorder, a plugin): its values
    // depend on sim time alone, so listeners see the same stream either way
    if ((clock_rate_.everyTick() || sim_ns_ >= dueTime(clock_rate_, clock_k_)) && clock_pub_->hasSubscribers()) {
      publishClock();
      if (!clock_rate_.everyTick())
        while (dueTime(clock_rate_, clock_k_) <= sim_ns_) ++clock_k_;
    }
    if (iteration_ == 1)
      first_tick_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - opt_.started).count();
    if (!stop_request_.empty()) {
      why = StopReason::kRequested;
      break;
    }
    if (opt_.rtf) {
      auto target = run_started_ + std::chrono::nanoseconds(
                                       static_cast<int64_t>(static_cast<double>(sim_ns_ - sim_start) / *opt_.rtf));
      if (target > std::chrono::steady_clock::now()) std::this_thread::sleep_until(target);
    }
    if (opt_.progress && (ticks & 255) == 0) {
      auto now = std::chrono::steady_clock::now();
      if (now - last_progress_ > std::chrono::milliseconds(200)) {
        last_progress_ = now;
        printProgress(false);
      }
    }
  }
  if (opt_.progress) printProgress(true);
  run_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started_).count();
  run_sim_ns_ += sim_ns_ - sim_start;
  return why;
}

void Host::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  // every instance's shutdown runs, even after another failed
  for (auto& in : instances_) {
    if (!in->self) continue;
    char err[1024] = {0};
    if (in->plugin.api->shutdown(in->self, err, sizeof err) != 0) {
      std::fprintf(stderr, "catsim-host: warning: plugin %s failed to shut down: %s\n", in->spec.name.c_str(), err);
      if (failure_.empty()) failure_ = "plugin " + in->spec.name + " failed to shut down: " + err;
    }
  }
  for (auto& in : instances_)
    if (in->self) {
      in->plugin.api->destroy(in->self);
      in->self = nullptr;
    }
  pubs_.clear();
  subs_.clear();
  mirrors_.clear();
  clock_pub_.reset();
  graph_pub_.reset();
  instances_.clear();  // every object a library made is gone (the libraries stay mapped)
  bus_.reset();
}

std::string Host::statsReport() const {
  std::ostringstream o;
  double sim = run_sim_ns_ * 1e-9;
  char buf[256];
  std::snprintf(buf, sizeof buf, "sim time %.3f s in %.3f s wall: real-time factor %.1fx; start to first tick %.3f s\n",
                sim, run_wall_s_, run_wall_s_ > 0 ? sim / run_wall_s_ : 0.0, first_tick_s_);
  o << buf;
  std::snprintf(buf, sizeof buf,
                "start-up: scenario %.3f s, libraries %.3f s, broker %.3f s (%.1f MiB of pools), configure %.3f s, "
                "channels %.3f s\n",
                startup_.scenario, startup_.libraries, startup_.broker, static_cast<double>(plan_.bytes) / (1 << 20),
                startup_.configure, startup_.connect);
  o << buf;
  o << "plugin                           calls      mean us     max us\n";
  for (auto& in : instances_) {
    std::snprintf(buf, sizeof buf, "%-30s %8" PRIu64 " %12.2f %10.2f\n", in->spec.name.c_str(), in->calls,
                  in->calls ? in->total_ns / 1e3 / static_cast<double>(in->calls) : 0.0, in->max_ns / 1e3);
    o << buf;
  }
  std::map<std::string, uint64_t> counts;
  counts["/clock"] = clock_pub_ ? clock_pub_->published() : 0;
  for (auto& p : pubs_) counts[p->topic] += p->count;
  o << "topic                                    messages\n";
  for (auto& [t, c] : counts) {
    std::snprintf(buf, sizeof buf, "%-40s %8" PRIu64 "\n", t.c_str(), c);
    o << buf;
  }
  return o.str();
}

}  // namespace catsim::core
