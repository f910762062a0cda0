#include "wire.hpp"

#include "../bus/protocol.hpp"

#include <catsim/files.hpp>
#include <catsim/msg/types.hpp>

#include <filesystem>
#include <map>
#include <set>
#include <tuple>

namespace fs = std::filesystem;

namespace catsim::core {

namespace {

// every topic has one type across all instances and the host's own channels
void checkTopicTypes(const Scenario& sc) {
  struct Seen {
    std::string type, who;
  };
  std::map<std::string, Seen> seen{{kClockTopic, {kClockType, "the host"}}, {kGraphTopic, {kGraphType, "the host"}}};
  for (auto& inst : sc.instances) {
    for (auto& t : inst.publishes)
      if (isReservedTopic(t.name))
        throw Error(inst.origin + ": plugins: " + inst.name + " publishes " + t.name +
                    ", which the host publishes itself");
    for (auto* list : {&inst.publishes, &inst.subscribes})
      for (auto& t : *list) {
        auto [it, fresh] = seen.emplace(t.name, Seen{t.spec->type, inst.name + " (" + inst.origin + ")"});
        if (!fresh && it->second.type != t.spec->type)
          throw Error(inst.origin + ": plugins: topic " + t.name + " is " + t.spec->type + " for " + inst.name +
                      " but " + it->second.type + " for " + it->second.who);
      }
  }
}

// interposers: an instance that interposes on channel C (reads C, publishes C') takes C's
// place for every other instance subscribing to C; several on one channel chain in phase,
// priority and scenario order (the first reads C, the next the first's output, ...)
void interpose(Scenario& sc) {
  struct Hop {
    InstanceSpec* in;
    std::string from, to;  // channels
  };
  std::map<std::string, std::vector<Hop>> chains;
  std::map<std::string, std::vector<std::pair<InstanceSpec*, ResolvedTopic*>>> subs_by;
  for (auto& in : sc.instances)
    for (auto& t : in.subscribes) subs_by[t.name].emplace_back(&in, &t);
  auto shared = std::make_shared<std::map<std::string, std::string>>();
  for (auto& in : sc.instances) {
    if (!in.manifest->interposes) continue;
    const ResolvedTopic *from = nullptr, *to = nullptr;
    for (auto& t : in.subscribes)
      if (t.declared == in.manifest->interposes->topic) from = &t;
    for (auto& t : in.publishes)
      if (t.declared == in.manifest->interposes->with) to = &t;
    if (!from || !to) continue;  // switched off
    if (from->name == to->name)
      throw Error(in.origin + ": plugins: " + in.name + " interposes on " + from->name + " with the same channel");
    chains[from->name].push_back({&in, from->name, to->name});
  }
  // two interposers cannot write one channel, and a chain cannot lead back to where it began
  std::map<std::string, const Hop*> writer;
  std::map<std::string, std::vector<const Hop*>> next;
  for (auto& [channel, hops] : chains)
    for (auto& h : hops) {
      auto [it, fresh] = writer.emplace(h.to, &h);
      if (!fresh)
        throw Error(h.in->origin + ": plugins: " + h.in->name + " and " + it->second->in->name + " (" +
                    it->second->in->origin + ") both interpose onto " + h.to + "; give one another output (remap:)");
      next[h.from].push_back(&h);
    }
  for (auto& [start, hops] : next) {
    // depth-first along from -> to
    std::vector<std::pair<std::string, std::vector<std::string>>> stack{{start, {}}};
    std::set<std::string> seen;
    while (!stack.empty()) {
      auto [at, names] = stack.back();
      stack.pop_back();
      if (!seen.insert(at).second) continue;
      auto it = next.find(at);
      if (it == next.end()) continue;
      for (const Hop* h : it->second) {
        auto path = names;
        path.push_back(h->in->name + " (" + h->from + " -> " + h->to + ")");
        if (h->to == start)
          throw Error(h->in->origin + ": plugins: interposers make a cycle: " + join(path, ", ") +
                      "; a channel's commands would come back to it");
        stack.emplace_back(h->to, path);
      }
    }
  }
  for (auto& [channel, hops] : chains) {
    std::stable_sort(hops.begin(), hops.end(), [](const Hop& a, const Hop& b) {
      auto key = [](const InstanceSpec* i) {
        return std::make_tuple(static_cast<int>(i->manifest->phase), i->priority, i->order);
      };
      return key(a.in) < key(b.in);
    });
    std::string current = channel;
    std::set<const InstanceSpec*> on_chain;
    for (auto& h : hops) on_chain.insert(h.in);
    // the subscriptions of `channel` move to `to` (an index by channel: a ring of 1000 cars
    // has 1000 chains and 3000 instances)
    auto move = [&](InstanceSpec* only, const std::string& to) {
      auto& list = subs_by[channel];
      std::vector<std::pair<InstanceSpec*, ResolvedTopic*>> keep;
      for (auto& e : list) {
        bool chain = on_chain.count(e.first) > 0;
        if (only ? e.first != only : chain) {
          keep.push_back(e);
          continue;
        }
        e.second->name = to;
        subs_by[to].push_back(e);
      }
      subs_by[channel] = std::move(keep);
    };
    for (auto& h : hops) {
      if (current != channel) move(h.in, current);
      h.in->redirects[channel] = current;  // a chain member asks by the first name for its own hop
      current = h.to;
    }
    move(nullptr, current);
    (*shared)[channel] = current;
  }
  for (auto& in : sc.instances) in.shared_redirects = shared;
}

// instances that take every channel (recorders) get one subscription per published topic
void subscribeAll(Scenario& sc) {
  static const TopicSpec kClock = [] {
    TopicSpec t;
    t.name = kClockTopic;
    t.type = kClockType;
    t.info = msg::findType(t.type);
    t.max_size = t.info->size;
    return t;
  }();
  for (auto& in : sc.instances) {
    if (!in.manifest->subscribes_all) continue;
    // every channel: what the host's instances publish, and what they subscribe to that
    // another process or a run-time publisher (a bridge, a player) may publish
    std::map<std::string, const ResolvedTopic*> topics;
    for (auto& other : sc.instances)
      for (auto& t : other.publishes) topics.emplace(t.name, &t);
    for (auto& other : sc.instances)
      if (!other.manifest->subscribes_all)
        for (auto& t : other.subscribes) topics.emplace(t.name, &t);
    std::set<std::string> have;
    for (auto& t : in.subscribes) have.insert(t.name);
    // the specs must outlive the scenario: they live in the instance's manifest
    auto add = [&](const std::string& name, const TopicSpec& spec, uint32_t max_size) {
      if (have.count(name)) return;
      TopicSpec copy = spec;
      copy.name = name;
      copy.queue = in.manifest->subscribes_all;
      copy.per_vehicle = false;
      copy.switch_param.clear();
      // its own queue: a sensor's subscription that the host shares among its instances (the
      // scene's) would hand the recorder's messages to whichever took first
      copy.shared = false;
      in.all_specs.push_back(std::make_shared<TopicSpec>(copy));
      in.subscribes.push_back({name, name, in.all_specs.back().get(), max_size});
      have.insert(name);
    };
    add(kClockTopic, kClock, kClock.max_size);
    for (auto& [name, t] : topics) add(name, *t->spec, t->max_size);
  }
}

// one physics instance: two would each move every car and publish /world/state
void checkPhysics(const Scenario& sc) {
  const InstanceSpec* first = nullptr;
  for (auto& in : sc.instances) {
    if (in.manifest->kind != "physics") continue;
    if (first)
      throw Error(in.origin + ": plugins: " + in.name + " is a second physics plugin (the first is " + first->name +
                  " at " + first->origin + "); a scenario has one");
    first = &in;
  }
}

// what remaps may not do: feed an instance's output back to its own input, put two of its
// outputs on one channel, or write another robot's channels
void checkRemaps(const Scenario& sc) {
  std::set<std::string> robots;
  for (auto& v : sc.vehicles) robots.insert(v.robot);
  for (auto& in : sc.instances) {
    std::map<std::string, const ResolvedTopic*> outs;
    for (auto& p : in.publishes) {
      auto [it, fresh] = outs.emplace(p.name, &p);
      if (!fresh && (p.remapped || it->second->remapped))
        throw Error(in.origin + ": remap: " + in.name + " would publish " + it->second->declared + " and " +
                    p.declared + " on one channel, " + p.name);
      if (p.remapped && !in.robot.empty()) {
        std::string first = p.name.substr(1, p.name.find('/', 1) - 1);
        if (first != in.robot && robots.count(first))
          throw Error(in.origin + ": remap: " + in.name + " (robot " + in.robot + ") would publish " + p.declared +
                      " on " + p.name + ", a channel of robot " + first +
                      "; an instance writes its own robot's channels");
      }
    }
    for (auto& s : in.subscribes) {
      auto it = outs.find(s.name);
      if (it != outs.end() && (s.remapped || it->second->remapped))
        throw Error(in.origin + ": remap: " + in.name + " would read its own output: " + it->second->declared +
                    " and " + s.declared + " are both " + s.name);
    }
  }
}

// an instance wired to a robot's vehicle channels (its ~/cmd_vel, ~/vel: what a plugin
// declares per vehicle) names a vehicle: repeat: 0 of the cars with plugins still naming them
// is refused, not run with commands nothing takes
void checkRobots(const Scenario& sc) {
  std::set<std::string> robots, per_vehicle;  // per_vehicle: "vel" of ~/vel
  for (auto& v : sc.vehicles) robots.insert(v.robot);
  for (auto& in : sc.instances)
    for (auto* list : {&in.manifest->publishes, &in.manifest->subscribes})
      for (auto& t : *list)
        if (t.per_vehicle && t.name.rfind("~/", 0) == 0) per_vehicle.insert(t.name.substr(2));
  for (auto& in : sc.instances) {
    if (in.robot.empty() || robots.count(in.robot)) continue;
    std::string ns = "/" + in.robot + "/";
    for (auto* list : {&in.publishes, &in.subscribes})
      for (auto& t : *list)
        if (t.name.rfind(ns, 0) == 0 && per_vehicle.count(t.name.substr(ns.size())))
          throw Error(
              in.origin + ": plugins: " + in.name + " names robot " + in.robot + ", which no vehicle has (" +
              (robots.empty() ? std::string("the scenario has no vehicles") : "vehicles: " + clip(join(robots), 300)) +
              "), so nothing takes or gives its " + t.name);
  }
}

// outputs: each writable, none named twice, none a file the scenario reads
void checkFiles(const Scenario& sc) {
  struct Use {
    std::string what;  // "record.file (plugins[2] at run.yaml:4:5)"
    std::string path;
  };
  auto key = [](const std::string& p) {
    std::error_code ec;
    auto c = fs::weakly_canonical(fs::absolute(p), ec);
    return ec ? fs::absolute(p).lexically_normal().string() : c.string();
  };
  std::map<std::string, Use> inputs, outputs;
  for (auto& f : sc.files) inputs.emplace(key(f), Use{"the scenario file " + f, f});
  for (auto& v : sc.vehicles)
    for (auto& [k, p] : v.params)
      if (p.type == ParamType::kPath && !p.s.empty() && fs::is_regular_file(p.s))
        inputs.emplace(key(p.s), Use{"vehicle " + v.robot + "'s " + k + " (" + v.origin + ")", p.s});
  for (auto& in : sc.instances)
    for (auto& spec : in.manifest->params) {
      const ParamValue& p = in.params.at(spec.name);
      if (spec.type != ParamType::kPath || p.s.empty()) continue;
      std::string what = in.name + "'s " + spec.name + " (" + in.origin + ")";
      if (!spec.output) {
        if (fs::is_regular_file(p.s)) inputs.emplace(key(p.s), Use{what, p.s});
        continue;
      }
      try {
        checkOutputPath(p.s, *spec.output, in.name + " " + spec.name);
      } catch (const Error& e) {
        throw Error(in.origin + ": " + in.name + ": " + spec.name + ": " + e.what());
      }
      auto [it, fresh] = outputs.emplace(key(p.s), Use{what, p.s});
      if (!fresh)
        throw Error(in.origin + ": " + in.name + ": " + spec.name + ": " + p.s + " is also " + it->second.what +
                    "; two outputs of a run cannot share a file");
    }
  for (auto& [k, out] : outputs) {
    auto it = inputs.find(k);
    if (it != inputs.end())
      throw Error(out.what + ": " + out.path + " would overwrite " + it->second.what + ", which the scenario reads");
  }
}

}  // namespace

void wire(Scenario& sc) {
  if (sc.instances.size() > kMaxInstances)
    throw Error(sc.file + ": the scenario has " + std::to_string(sc.instances.size()) +
                " plugin instances; a scenario may have at most " + std::to_string(kMaxInstances));
  checkPhysics(sc);
  checkRobots(sc);
  checkRemaps(sc);
  interpose(sc);
  subscribeAll(sc);
  checkTopicTypes(sc);
  checkFiles(sc);
}

}  // namespace catsim::core
