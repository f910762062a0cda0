// The C ABI the host offers plugins (catsim_host_api_t): every call from a
// plugin enters the kernel here. Failures are status codes plus one line in
// `err`, never exceptions (see CONTRIBUTING.md, "errors").
#include "host.hpp"
#include "isolate.hpp"

#include "../bus/gate.hpp"
#include "../bus/protocol.hpp"

#include <catsim/msg/types.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace catsim::core {

namespace {

void copyErr(char* err, size_t n, const std::string& s) {
  if (err && n) std::snprintf(err, n, "%s", s.c_str());
}

}  // namespace

struct HostApi {
  static Instance* I(void* ctx) { return static_cast<Instance*>(ctx); }

  static void log(void* ctx, int level, const char* text) {
    static const char* kNames[] = {"debug", "info", "warn", "error"};
    if (level < CATSIM_LOG_WARN && I(ctx)->host->opt_.quiet) return;
    std::string line = std::string("[") + kNames[std::clamp(level, 0, 3)] + "] " + I(ctx)->spec.name + ": " +
                       (I(ctx)->host->opt_.isolated ? insideText(text) : std::string(text)) + "\n";
    if (I(ctx)->log_to)
      *I(ctx)->log_to += line;
    else
      std::fputs(line.c_str(), stderr);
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
        if (v.type != ParamType::kString && v.type != ParamType::kPath) return 2;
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

  static std::string resolveFor(Instance* in, const std::string& topic, bool subscribing = false) {
    if (topic.empty()) return topic;
    // a remapped declared name resolves to its remapped channel (a subscription's first when
    // subscribing: an interposer may have moved it)
    for (bool publishes : {!subscribing, subscribing}) {
      const auto& ix = in->topicIndex(publishes).declared;
      if (auto it = ix.find(topic); it != ix.end())
        return (publishes ? in->spec.publishes : in->spec.subscribes)[it->second].name;
    }
    std::string name;
    try {
      name = resolveTopic(topic, in->spec.robot, "");
    } catch (const Error&) {
      return topic;
    }
    // a channel an interposer took over (/ego/cmd_vel read through /ego/cmd_vel_safe)
    if (subscribing) {
      if (auto it = in->spec.redirects.find(name); it != in->spec.redirects.end()) return it->second;
      if (auto& sh = in->spec.shared_redirects)
        if (auto it = sh->find(name); it != sh->end()) return it->second;
    }
    return name;
  }

  static const char* resolve(void* ctx, const char* topic) {
    auto* in = I(ctx);
    in->resolved_cache.push_back(resolveFor(in, topic ? topic : ""));
    return in->resolved_cache.back().c_str();
  }

  /// the topic an instance asks to advertise or subscribe, as its manifest declares it;
  /// nullptr with the reason in `err` when it declares no such topic or another type
  static const ResolvedTopic* declared(Instance* in, bool publishes, const std::string& asked, const std::string& name,
                                       const char* type, const char* md5, char* err, size_t n) {
    const char* verb = publishes ? "advertise" : "subscribe";
    const auto& list = publishes ? in->spec.publishes : in->spec.subscribes;
    const ResolvedTopic* t = nullptr;
    // a per-vehicle topic is asked for by its full name ("~/vel" would be every vehicle's);
    // the first in the list that either name matches
    const auto& ix = in->topicIndex(publishes);
    size_t at = SIZE_MAX;
    if (auto it = ix.declared.find(asked); it != ix.declared.end()) at = it->second;
    if (auto it = ix.name.find(name); it != ix.name.end()) at = std::min(at, it->second);
    if (at != SIZE_MAX) t = &list[at];
    if (!t) {
      copyErr(err, n,
              std::string(verb) + "(" + asked + "): the manifest of " + in->spec.manifest->name +
                  " declares no such topic under " + (publishes ? "publishes" : "subscribes"));
      return nullptr;
    }
    if (t->spec->type != type || std::strcmp(t->spec->info->md5, md5) != 0) {
      copyErr(err, n,
              std::string(verb) + "(" + asked + "): the manifest declares " + t->spec->type + " but the plugin uses " +
                  type);
      return nullptr;
    }
    return t;
  }

  // a publisher port for an instance, its publishes counted per topic (runs_on triggers); throws catsim::Error
  static PubHandle* addPub(Instance* in, const std::string& name, const std::string& type, uint32_t history,
                           uint32_t max_size) {
    auto h = std::make_unique<PubHandle>();
    h->host = in->host;
    h->pub = in->host->bus_->advertise(name, type, history, max_size);
    h->local = h->pub->localChannel();
    h->readers_changed = &in->host->bus_->readersChanged();
    h->topic = name;
    h->max_size = max_size;
    h->type = type;
    h->topic_published = in->host->watched(name) ? &in->host->published_[name] : &h->unwatched;
    PubHandle* raw = h.get();
    in->pubs[name] = raw;
    in->host->pubs_.push_back(std::move(h));
    return raw;
  }

  static void* advertise(void* ctx, const char* topic, const char* type, const char* md5, char* err, size_t n) {
    auto* in = I(ctx);
    std::lock_guard<std::mutex> lock(in->host->api_mutex_);
    std::string asked = topic ? topic : "", name = resolveFor(in, asked);
    type = type ? type : "";
    md5 = md5 ? md5 : "";
    if (in->spec.manifest->any_topics && !declared(in, true, asked, name, type, md5, nullptr, 0))
      return advertiseAny(in, name, type, err, n);
    const ResolvedTopic* t = declared(in, true, asked, name, type, md5, err, n);
    if (!t) return nullptr;
    if (auto it = in->pubs.find(t->name); it != in->pubs.end()) return it->second;
    try {
      return addPub(in, t->name, t->spec->type, t->spec->history, t->max_size);
    } catch (const std::exception& e) {
      copyErr(err, n, e.what());
      return nullptr;
    }
  }

  // a topic known only at run time: checked here as the scenario checks declared ones
  static void* advertiseAny(Instance* in, const std::string& name, const std::string& type, char* err, size_t n) {
    if (auto ok = checkTopicName(name); !ok) {
      copyErr(err, n, "advertise(" + name + "): topic " + ok.why());
      return nullptr;
    }
    if (!msg::findType(type)) {
      copyErr(err, n, "advertise(" + name + "): unknown message type " + type);
      return nullptr;
    }
    if (isReservedTopic(name)) {
      copyErr(err, n, "advertise(" + name + "): the host publishes it itself");
      return nullptr;
    }
    if (auto it = in->pubs.find(name); it != in->pubs.end()) return it->second;
    for (auto& other : in->host->instances_)
      for (bool pub : {true, false})
        for (auto& t : pub ? other->spec.publishes : other->spec.subscribes) {
          if (t.name != name) continue;
          if (t.spec->type != type) {
            copyErr(err, n,
                    "advertise(" + name + "): it is " + t.spec->type + " for " + other->spec.name + ", not " + type);
            return nullptr;
          }
          // a channel has its source in the scenario: a bridge or a player does not write it
          // too; controllers may share one, as declared ones do (a warm-up's human hands a car
          // over to the controller after it)
          bool handover = in->spec.manifest->kind == "controller" && other->spec.manifest->kind == "controller";
          if (pub && other.get() != in && !handover) {
            copyErr(err, n,
                    "advertise(" + name + "): " + other->spec.name + " (" + other->spec.origin +
                        ") publishes it in this run; a channel has one source");
            return nullptr;
          }
        }
    if (in->pubs.size() >= in->spec.manifest->any_topics + in->spec.publishes.size()) {
      copyErr(err, n,
              "advertise(" + name + "): more than the " + std::to_string(in->spec.manifest->any_topics) +
                  " channels the manifest's publishes_any allows");
      return nullptr;
    }
    // a type of fixed size needs no more than its size (a chunk is loaned at the channel's size)
    const msg::TypeInfo* info = msg::findType(type);
    uint32_t max_size = info->isVariable() ? in->spec.manifest->any_max_size : info->size;
    try {
      PubHandle* h = addPub(in, name, type, 0, max_size);
      // the instance declares it now: the graph, the embedding face's topics() and a second
      // advertise see it as any declared channel
      TopicSpec spec;
      spec.name = name;
      spec.type = type;
      spec.info = info;
      spec.max_size = max_size;
      in->owned_specs.push_back(spec);
      in->spec.publishes.push_back({name, name, &in->owned_specs.back(), max_size});
      in->host->publishers_current_ = false;
      // an instance that takes every channel (a recorder of topics: all) and has not
      // configured yet takes this one too, as it would a declared one
      for (auto& other : in->host->instances_) {
        const uint32_t queue = other->spec.manifest->subscribes_all;
        if (!queue || other->configured || other.get() == in) continue;
        bool has = false;
        for (auto& t : other->spec.subscribes) has |= t.name == name;
        if (has) continue;
        TopicSpec copy = spec;
        copy.queue = queue;
        copy.shared = false;
        other->owned_specs.push_back(copy);
        other->spec.subscribes.push_back({name, name, &other->owned_specs.back(), max_size});
      }
      return h;
    } catch (const std::exception& e) {
      copyErr(err, n, e.what());
      return nullptr;
    }
  }

  static void* subscribe(void* ctx, const char* topic, const char* type, const char* md5, char* err, size_t n) {
    auto* in = I(ctx);
    std::lock_guard<std::mutex> lock(in->host->api_mutex_);
    std::string asked = topic ? topic : "", name = resolveFor(in, asked, true);
    type = type ? type : "";
    md5 = md5 ? md5 : "";
    if (in->spec.manifest->sub_any_topics && !declared(in, false, asked, name, type, md5, nullptr, 0))
      if (!subscribeAny(in, asked, name, type, err, n)) return nullptr;
    const ResolvedTopic* t = declared(in, false, asked, name, type, md5, err, n);
    if (!t) return nullptr;
    if (auto it = in->subs.find(t->name); it != in->subs.end()) return it->second;
    // a shared subscription: every instance of the host that asks gets the same one
    const std::string shared_key = t->name + " " + t->spec->type;
    if (t->spec->shared)
      if (auto it = in->host->shared_subs_.find(shared_key); it != in->host->shared_subs_.end()) {
        in->subs[t->name] = it->second;
        return it->second;
      }
    // late joiners get what a publisher keeps in its history (at least the newest message, for
    // publishers in other processes: a world description another host published at its start)
    uint32_t history = 1;
    bool external = t->spec->external;
    if (const auto* p = in->host->publishersOf(t->name))
      history = std::max(history, p->history), external |= p->external;
    try {
      auto h = std::make_unique<SubHandle>();
      h->host = in->host;
      h->sub = in->host->bus_->subscribe(t->name, t->spec->type, t->spec->queue, history);
      h->topic = t->name;
      h->type = t->spec->type;
      h->waiting = h->sub->waiting();
      h->local = h->sub->localQueue();
      h->external = external;
      // a subscription made while the run goes on: what other processes publish reaches it
      if (external && in->host->gateway_ && in->host->gateway_->up())
        in->host->bus_->listen(t->name, t->spec->type).orThrow(t->name + ": ");
      SubHandle* raw = h.get();
      in->subs[t->name] = raw;
      if (t->spec->shared) in->host->shared_subs_[shared_key] = raw;
      in->host->subs_.push_back(std::move(h));
      return raw;
    } catch (const std::exception& e) {
      copyErr(err, n, e.what());
      return nullptr;
    }
  }

  // a channel chosen at run time (subscribes_any): one some instance of the run publishes, or
  // /clock; checked as the scenario checks declared ones, then declared for the instance
  static bool subscribeAny(Instance* in, const std::string& asked, const std::string& name, const std::string& type,
                           char* err, size_t n) {
    if (auto ok = checkTopicName(name); !ok) {
      copyErr(err, n, "subscribe(" + asked + "): topic " + ok.why());
      return false;
    }
    const msg::TypeInfo* info = msg::findType(type);
    if (!info) {
      copyErr(err, n, "subscribe(" + asked + "): unknown message type " + type);
      return false;
    }
    const ResolvedTopic* source = nullptr;
    for (auto& other : in->host->instances_)
      for (auto& t : other->spec.publishes)
        if (t.name == name && !source) source = &t;
    TopicSpec spec;
    uint32_t max_size = info->size;
    if (source) {
      if (source->spec->type != type) {
        copyErr(err, n, "subscribe(" + asked + "): " + name + " is " + source->spec->type + ", not " + type);
        return false;
      }
      spec = *source->spec;
      max_size = source->max_size;
    } else if (name == kClockTopic) {
      if (type != kClockType) {
        copyErr(err, n, "subscribe(" + asked + "): " + name + " is " + std::string(kClockType) + ", not " + type);
        return false;
      }
      spec.type = type;
      spec.info = info;
    } else {
      copyErr(err, n, "subscribe(" + asked + "): no plugin of this run publishes " + name);
      return false;
    }
    if (in->any_subscriptions >= in->spec.manifest->sub_any_topics) {
      copyErr(err, n,
              "subscribe(" + asked + "): more than the " + std::to_string(in->spec.manifest->sub_any_topics) +
                  " channels the manifest's subscribes_any allows");
      return false;
    }
    ++in->any_subscriptions;
    spec.name = asked;
    spec.queue = in->spec.manifest->sub_any_queue;
    spec.per_vehicle = false;
    spec.switch_param.clear();
    spec.shared = false;
    spec.external = false;
    in->owned_specs.push_back(spec);
    in->spec.subscribes.push_back({asked, name, &in->owned_specs.back(), max_size});
    return true;
  }

  // a message larger than the channel's max_size (its chunk): the reason, for loan and publish_copy
  static bool fits(const PubHandle* p, size_t size, char* err, size_t n) {
    if (size <= p->max_size) [[likely]]
      return true;
    tooBig(p, size, err, n);
    return false;
  }
  [[gnu::cold, gnu::noinline]] static void tooBig(const PubHandle* p, size_t size, char* err, size_t n) {
    copyErr(err, n,
            "a message of " + std::to_string(size) + " bytes on " + p->topic + " exceeds the max_size of " +
                std::to_string(p->max_size) + " its manifest declares");
  }

  // what every publish counts
  static void published(PubHandle* p) {
    ++p->count;
    ++*p->topic_published;
  }

  static void* loan(void* pub, size_t size, char* err, size_t n) {
    auto* p = static_cast<PubHandle*>(pub);
    if (!fits(p, size, err, n)) return nullptr;
    // always a chunk of the channel's own max_size: a local channel reuses its chunks, and
    // an offered one copies into the broker's pool of that class
    if (p->local) return Bus::Pub::loan(p->local, p->max_size);
    auto chunk = p->pub->loan(p->max_size);
    if (!chunk) {
      copyErr(err, n, p->topic + ": " + chunk.why());
      return nullptr;
    }
    return *chunk;
  }

  static int publish(void* pub, void* payload, size_t used) {
    auto* p = static_cast<PubHandle*>(pub);
    if (p->local)
      Bus::Pub::publish(p->local, p->seq, payload, static_cast<uint32_t>(used), p->host->sched_.simTimeNs());
    else
      p->pub->publish(payload, static_cast<uint32_t>(used), p->host->sched_.simTimeNs());
    published(p);
    return 0;
  }

  static int publishCopy(void* pub, const void* data, size_t size, char* err, size_t n) {
    auto* p = static_cast<PubHandle*>(pub);
    if (!fits(p, size, err, n)) return 1;
    // a chunk of the channel's own max_size, as loan() gives
    if (p->local) {
      Bus::Pub::publishCopy(p->local, p->seq, data, static_cast<uint32_t>(size), p->max_size,
                            p->host->sched_.simTimeNs());
      published(p);
      return 0;
    }
    auto r = p->pub->publishCopy(data, static_cast<uint32_t>(size), p->max_size, p->host->sched_.simTimeNs());
    if (!r) {
      copyErr(err, n, p->topic + ": " + r.why());
      return 1;
    }
    published(p);
    return 0;
  }

  static void discard(void* pub, void* payload) { static_cast<PubHandle*>(pub)->pub->discard(payload); }

  // take and take_copy: `busTake(meta)` asks the channel, unless nothing of the host waits in
  // the queue (then the broker is asked every 16th tick only: messages from other processes
  // arrive that way)
  template <class F>
  static int takeWith(SubHandle* s, catsim_msg_info_t* info, F&& busTake) {
    if (s->waiting && s->waiting->load(std::memory_order_acquire) == 0 && !s->external &&
        !s->arrived.load(std::memory_order_relaxed) && (s->host->sched_.iteration() & 15) != 0)
      return 0;
    ChunkMeta m;
    if (!busTake(&m)) {
      s->arrived = false;
      return 0;
    }
    *info = catsim_msg_info_t{m.sim_time_ns, m.seq, m.used};
    return 1;
  }

  static int take(void* sub, const void** payload, catsim_msg_info_t* info) {
    auto* s = static_cast<SubHandle*>(sub);
    return takeWith(s, info, [&](ChunkMeta* m) {
      return s->local ? Bus::Sub::take(s->local, payload, m) : s->sub->take(payload, m);
    });
  }

  static int takeCopy(void* sub, void* out, size_t size, int latest, catsim_msg_info_t* info) {
    auto* s = static_cast<SubHandle*>(sub);
    return takeWith(s, info, [&](ChunkMeta* m) {
      return s->local ? Bus::Sub::takeCopy(s->local, out, static_cast<uint32_t>(size), latest != 0, m)
                      : s->sub->takeCopy(out, static_cast<uint32_t>(size), latest != 0, m);
    });
  }

  static void release(void* sub, const void* payload) {
    auto* s = static_cast<SubHandle*>(sub);
    if (s->local)
      Bus::Sub::release(s->local, payload);
    else
      s->sub->release(payload);
  }

  // until a message arrives (from the host or another process), without polling
  static int wait(void* sub, int64_t timeout_ns) {
    auto* s = static_cast<SubHandle*>(sub);
    // what comes from another process reaches the queue through the listener's thread, which
    // waits at the gate a solo tick holds: open while waiting (and before wait_m, which the
    // listener's call takes)
    SoloPause pause(&s->host->bus().gate());
    std::unique_lock<std::mutex> lock(s->wait_m);
    if (!s->hooked) {
      s->hooked = true;
      s->sub->onArrival([s] {
        {
          std::lock_guard<std::mutex> g(s->wait_m);
          s->arrived = true;
        }
        s->wait_cv.notify_all();
      });
    }
    auto stop = [s] { return Host::stop_signal.load() != 0 || s->host->stop_.load() != 0; };
    s->wait_cv.wait_for(lock, std::chrono::nanoseconds(std::max<int64_t>(timeout_ns, 0)),
                        [&] { return s->arrived.load() || stop(); });
    return s->arrived.load() ? 1 : 0;
  }

  static void parallelFor(void* ctx, size_t n, size_t grain, void (*fn)(void*, size_t, size_t), void* arg) {
    I(ctx)->host->sched_.parallelFor(n, grain, fn, arg);
  }

  static void requestStop(void* ctx, const char* reason) {
    auto* in = I(ctx);
    std::lock_guard<std::mutex> lock(in->host->api_mutex_);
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

  // a publisher asks every tick of a channel nobody may read (a car's steering, its path):
  // the answer holds until the bus's subscribers change, for a channel not offered
  static int hasSubscribers(void* pub) {
    auto* p = static_cast<PubHandle*>(pub);
    const uint64_t now = p->readers_changed->load(std::memory_order_acquire);  // before asking
    if (const uint64_t held = p->subscribed.load(std::memory_order_relaxed); held >> 1 == now)
      return static_cast<int>(held & 1);
    const bool yes = p->pub->hasSubscribers();
    if (!p->pub->offered()) p->subscribed.store(now << 1 | (yes ? 1 : 0), std::memory_order_relaxed);
    return yes ? 1 : 0;
  }

  static int subscriptionCount(void* ctx) { return static_cast<int>(I(ctx)->spec.subscribes.size()); }
  static const ResolvedTopic* subscription(void* ctx, int i) {
    auto& s = I(ctx)->spec.subscribes;
    return i >= 0 && static_cast<size_t>(i) < s.size() ? &s[static_cast<size_t>(i)] : nullptr;
  }
  static const char* subscriptionTopic(void* ctx, int i) {
    const ResolvedTopic* t = subscription(ctx, i);
    return t ? t->name.c_str() : "";
  }
  static const char* subscriptionType(void* ctx, int i) {
    const ResolvedTopic* t = subscription(ctx, i);
    return t ? t->spec->type.c_str() : "";
  }
  static int stopping(void* ctx) { return I(ctx)->host->stopped() ? 1 : 0; }
  static int64_t stepNs(void* ctx) { return I(ctx)->host->sc_.step_ns; }
  static uint64_t hostId(void* ctx) { return I(ctx)->host->id_; }
  static int64_t endNs(void* ctx) {
    auto& d = I(ctx)->host->sc_.duration;
    return d ? std::llround(*d * 1e9) : 0;
  }
};

const Host::Publishers* Host::publishersOf(const std::string& topic) {
  if (!publishers_current_) {
    publishers_.clear();
    for (auto& other : instances_)
      for (auto& p : other->spec.publishes) {
        auto& e = publishers_[p.name];
        e.history = std::max(e.history, p.spec->history);
        e.external |= p.spec->external;
      }
    publishers_current_ = true;
  }
  auto it = publishers_.find(topic);
  return it == publishers_.end() ? nullptr : &it->second;
}

const catsim_host_api_t* hostApiTable() {
  static const catsim_host_api_t t{sizeof(catsim_host_api_t),
                                   CATSIM_API_VERSION,
                                   &HostApi::log,
                                   &HostApi::param,
                                   &HostApi::robot,
                                   &HostApi::instanceName,
                                   &HostApi::seed,
                                   &HostApi::advertise,
                                   &HostApi::subscribe,
                                   &HostApi::loan,
                                   &HostApi::publish,
                                   &HostApi::discard,
                                   &HostApi::take,
                                   &HostApi::release,
                                   &HostApi::requestStop,
                                   &HostApi::resolve,
                                   &HostApi::vehicleCount,
                                   &HostApi::vehicleRobot,
                                   &HostApi::vehicleTopics,
                                   &HostApi::vehicleParam,
                                   &HostApi::hasSubscribers,
                                   &HostApi::subscriptionCount,
                                   &HostApi::subscriptionTopic,
                                   &HostApi::subscriptionType,
                                   &HostApi::stepNs,
                                   &HostApi::endNs,
                                   &HostApi::wait,
                                   &HostApi::stopping,
                                   &HostApi::parallelFor,
                                   &HostApi::publishCopy,
                                   &HostApi::takeCopy,
                                   &HostApi::hostId};
  return &t;
}

}  // namespace catsim::core
