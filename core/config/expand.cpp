// The loader's second pass: the entries made (repeat: copies, if:/unless:, per-vehicle
// instances), every instance's parameters checked and its topics named, the vehicles' fields.
#include "scenario_loader.hpp"

#include "eval.hpp"

#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;

namespace catsim::core::detail {

void Loader::substituteList(const std::string& key, const Node& ctx, const std::map<std::string, std::string>& args,
                            const std::string& dir, const std::map<std::string, std::string>& notes) {
  YAML::Node list = ctx.node[key];
  if (!list.IsSequence()) return substitute(list, ctx, args, dir, notes);
  bool any = false;
  for (size_t i = 0; i < list.size(); ++i) any |= list[i].IsMap() && list[i]["repeat"];
  if (!any) return substitute(list, ctx, args, dir, notes);
  YAML::Node out(YAML::NodeType::Sequence);
  size_t copies = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    poll();
    YAML::Node e = list[i];
    if (!(e.IsMap() && e["repeat"])) {
      substitute(e, ctx, args, dir, notes);
      out.push_back(e);
      continue;
    }
    YAML::Node count = YAML::Clone(e["repeat"]);
    Node at{e["repeat"], ctx.file, ""};
    if (!count.IsScalar()) at.fail("repeat: expected a count");
    substitute(count, ctx, args, dir, notes);
    auto n = parseInt(count.Scalar());
    if (!n) {
      // $(eval ...) gives whole numbers as "21"; allow "21.0" too
      auto d = parseDouble(count.Scalar());
      if (d && *d == std::floor(*d) && std::abs(*d) < 1e9) n = static_cast<int64_t>(*d);
    }
    const size_t most = key == "vehicles" ? kMaxVehicles : kMaxInstances;
    if (!n || *n < 0 || static_cast<uint64_t>(*n) > most)
      at.fail("repeat: expected a count from 0 to " + std::to_string(most) + " (the most " + key +
              " a scenario may have), got '" + clip(count.Scalar(), 60) + "'");
    copies += static_cast<size_t>(*n);
    if (copies > most)
      at.fail("repeat: " + std::to_string(copies) + " copies in all; a scenario may have at most " +
              std::to_string(most) + " " + key);
    // each copy keeps the original's lines and columns: a clone of the entry as parsed afresh
    // from the document's text (the list in hand may have been substituted already), marks and all
    YAML::Node original;
    if (ctx.source) original = YAML::Load(*ctx.source)[key][i];
    for (int64_t k = 0; k < *n; ++k) {
      poll();
      YAML::Node copy = ctx.source ? cloneWithMarks(original) : YAML::Clone(e);
      copy.remove("repeat");
      substitute(copy, ctx, args, dir, notes, k);
      out.push_back(copy);
    }
  }
  list = out;
}

bool Loader::enabled(const Node& e) {
  if (e.has("if") && !e["if"].boolean()) return false;
  if (e.has("unless") && e["unless"].boolean()) return false;
  return true;
}

void Loader::insertPerVehicle() {
  std::set<std::string> wanted;  // plugins with a template or a switch
  for (auto& [p, t] : templates) wanted.insert(p);
  for (auto& [p, sw] : pluginIndex().per_vehicle) wanted.insert(p);
  static const std::vector<Manifest::VehicleSwitch> kEvery{{"", false, {}, {}}};  // no switch: every vehicle
  // an entry naming a robot replaces what the switches would insert for it (looked up once:
  // what is inserted below never counts)
  std::set<std::pair<std::string, std::string>> named;
  for (auto& in : sc.instances)
    if (!in.inserted) named.emplace(in.manifest->name, in.robot);
  for (auto& v : sc.vehicles) {
    poll();
    for (auto& plugin : wanted) {
      if (named.count({plugin, v.robot})) continue;
      auto sw = pluginIndex().per_vehicle.find(plugin);
      for (auto& s : sw == pluginIndex().per_vehicle.end() ? kEvery : sw->second) {
        if (!s.field.empty() && !(v.node.has(s.field) && v.node[s.field].boolean())) continue;
        Inserted as{v.robot, s.named_by_field ? v.robot + "." + s.field : "", &s};
        auto t = templates.find(plugin);
        if (t != templates.end()) {
          instance(t->second.entry, t->second.file, nullptr, &as);
        } else {
          YAML::Node e;
          e["plugin"] = plugin;
          instance(Node{e, v.node.file, v.node.path}, v.node.file, &v.node, &as);
        }
      }
    }
  }
}

void Loader::keyed(const std::string& key, const Node& entry, const std::string& file, const std::string& name,
                   int depth) {
  std::optional<InstanceSpec> old;
  size_t at = 0;
  if (auto d = keyed_depth.find(name); d != keyed_depth.end() && d->second > depth)
    for (size_t i = 0; i < sc.instances.size(); ++i)
      if (sc.instances[i].name == name) {
        at = i;
        old = std::move(sc.instances[i]);
        named_at.erase(name);
        sc.instances.erase(sc.instances.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      }
  YAML::Node synth;
  synth["plugin"] = pluginForKey(key);
  synth["name"] = name;
  synth["params"] = entry.node;
  Node e{synth, file, key};
  instance(e, file, &entry, nullptr, old ? &old->params : nullptr);
  keyed_depth[name] = depth;
  if (old) {
    // back where the included entry was, with its place in the scenario's order
    std::rotate(sc.instances.begin() + static_cast<std::ptrdiff_t>(at), sc.instances.end() - 1, sc.instances.end());
    sc.instances[at].order = old->order;
    --order;
  }
}

void Loader::instance(const Node& e, const std::string& file, const Node* at, const Inserted* as,
                      const std::map<std::string, ParamValue>* inherited) {
  poll();
  const Node& pos = at ? *at : e;
  std::string origin =
      where(file, pos.node.IsDefined() ? pos.line() : 0, pos.node.IsDefined() ? pos.column() : 0, "", "");
  origin = origin.substr(0, origin.size() - 2);  // "file:line:col" without the ": "
  std::string pname = e["plugin"].str();
  InstanceSpec inst;
  inst.origin = origin;
  inst.order = order++;
  inst.manifest = findPlugin(pname, where(file, e["plugin"].line(), e["plugin"].column(), e["plugin"].path, ""));
  const Manifest& m = inst.manifest;
  inst.priority = m.priority;
  if (m.per_vehicle_instances && !e.has("robot") && !as) {
    // the settings for every vehicle's instance, made once the vehicles are known
    if (templates.count(m.name)) e.fail("plugin " + m.name + " is listed twice without a robot");
    if (e.has("name")) e["name"].fail("a per-vehicle plugin's instances are named <robot>." + m.name);
    templates.emplace(m.name, Template{e, file});
    --order;
    return;
  }
  if (as) {
    inst.robot = as->robot;
    inst.inserted = true;
  } else if (e.has("robot")) {
    inst.robot = e["robot"].str();
    if (auto ok = checkRobotName(inst.robot); !ok) e["robot"].fail("robot name '" + inst.robot + "' " + ok.why());
  }
  // a scenario may reorder an instance within its phase (lower runs first)
  if (e.has("priority")) {
    inst.priority = parsePriority(e["priority"]);
  }
  inst.name = as && !as->name.empty() ? as->name
              : e.has("name") && !as  ? e["name"].str()
                                      : (inst.robot.empty() ? m.name : inst.robot + "." + m.name);
  if (auto ok = checkInstanceName(inst.name); !ok)
    (e.has("name") ? e["name"] : e).fail("instance name '" + inst.name + "' " + ok.why());
  if (auto other = named_at.find(inst.name); other != named_at.end())
    e.fail("two plugin instances are named '" + inst.name + "' (the other at " + other->second + "); give one a name:");

  // parameters: every given one declared and valid, every required one given
  Node given = e["params"];
  if (given.node && !given.node.IsNull() && !given.node.IsMap()) given.fail("expected a map of parameters");
  if (given.node && given.node.IsMap()) {
    for (auto it = given.node.begin(); it != given.node.end(); ++it) {
      std::string k = it->first.as<std::string>();
      Node v{it->second, file, given.join(k)};
      const ParamSpec* spec = m.param(k);
      if (!spec && m.free_params) {
        // a parameter of the plugin's own code (a Python controller's): text, read as it asks
        if (!v.node.IsScalar()) v.fail("plugin " + m.name + ": parameter '" + k + "' must be one value");
        ParamValue pv;
        pv.type = ParamType::kString;
        pv.s = v.scalarText();
        inst.params[k] = pv;
        continue;
      }
      if (!spec) {
        std::vector<std::string> known;
        for (auto& p : m.params) known.push_back(p.name);
        v.fail("plugin " + m.name + " has no parameter '" + k + "' (parameters: " + join(known, ", ", "none") + ")");
      }
      inst.params[k] = parseParamValue(*spec, v);
      resolvePath(inst.params[k], v);
      if (std::string nt = noteFor(v); !nt.empty())
        inst.set_by += std::string(inst.set_by.empty() ? " (" : "; ") + "parameter " + k + " comes from " + nt;
    }
  }
  if (!inst.set_by.empty()) inst.set_by += ")";
  // what the switch that inserted the instance sets wins over the entry's settings
  if (as && as->by)
    for (auto& [k, text] : as->by->params) {
      const ParamSpec* spec = m.param(k);
      if (!spec) throw Error(m.file.string() + ": per_vehicle: a switch sets '" + k + "', which is no parameter");
      YAML::Node n(text);
      inst.params[k] = parseParamValue(*spec, Node{n, m.file.string(), "per_vehicle." + as->by->field + "." + k});
    }
  for (auto& p : m.params) {
    if (inst.params.count(p.name)) continue;
    if (inherited && inherited->count(p.name)) {
      inst.params[p.name] = inherited->at(p.name);
      continue;
    }
    if (!p.default_value)
      e.fail("plugin " + m.name + " requires parameter '" + p.name + "' (" + paramTypeName(p.type) +
             (p.unit.empty() ? "" : ", " + p.unit) + ")");
    inst.params[p.name] = *p.default_value;
  }
  if (!m.rate_param.empty()) {
    double hz = inst.params[m.rate_param].d;
    Node at = given.has(m.rate_param) ? given[m.rate_param] : e;
    if (!(hz >= kMinRateHz && hz <= kMaxRateHz)) at.fail(m.rate_param + " must be a rate from 1e-6 to 1e9 Hz");
    inst.rate = Rate::fromHz(hz);
  }

  // topics: expand ~, apply remaps, check names
  std::map<std::string, std::string> remap;
  if (as && as->by) remap = as->by->remap;
  if (e.has("remap")) {
    Node r = e["remap"];
    if (!r.node.IsMap()) r.fail("expected a map of declared topic to new name");
    for (auto it = r.node.begin(); it != r.node.end(); ++it) {
      std::string from = it->first.as<std::string>();
      Node to{it->second, file, r.join(from)};
      bool known = false;
      for (auto* list : {&m.publishes, &m.subscribes})
        for (auto& t : *list) known |= t.name == from;
      if (!known) to.fail("plugin " + m.name + " declares no topic '" + from + "'");
      remap[from] = to.str();
    }
  }
  auto resolveAll = [&](const std::vector<TopicSpec>& specs, std::vector<ResolvedTopic>& out) {
    for (auto& t : specs) {
      if (t.per_vehicle) continue;  // expanded once every vehicle is known
      if (!t.switch_param.empty() && !sc.instances.back().params.at(t.switch_param).b) continue;  // switched off
      std::string declared = remap.count(t.name) ? remap[t.name] : t.name;
      std::string name = resolveTopic(declared, sc.instances.back().robot, origin + ": " + e.path + ": ");
      if (auto ok = checkTopicName(name); !ok) {
        Node at = remap.count(t.name) ? e["remap"][t.name] : e;
        at.fail("topic '" + name + "' " + ok.why());
      }
      out.push_back({t.name, name, &t, t.max_size, remap.count(t.name) > 0});
    }
  };
  if (sc.instances.size() >= kMaxInstances)
    e.fail("more than " + std::to_string(kMaxInstances) + " plugin instances; a scenario may have at most " +
           std::to_string(kMaxInstances));
  named_at.emplace(inst.name, inst.origin);
  sc.instances.push_back(std::move(inst));
  InstanceSpec& placed = sc.instances.back();
  resolveAll(placed.manifest->publishes, placed.publishes);
  resolveAll(placed.manifest->subscribes, placed.subscribes);
}

void finishVehicles(Scenario& sc, const Loader& l) {
  struct Declared {
    const ParamSpec* spec;
    std::string plugin;
  };
  std::map<std::string, Declared> fields;
  for (auto& in : sc.instances)
    for (auto& vp : in.manifest->vehicle_params) {
      auto [it, fresh] = fields.emplace(vp.name, Declared{&vp, in.manifest->name});
      if (!fresh && it->second.spec->type != vp.type)
        throw Error(in.origin + ": plugins: vehicle field '" + vp.name + "' is " + paramTypeName(vp.type) + " for " +
                    in.manifest->name + " but " + paramTypeName(it->second.spec->type) + " for " + it->second.plugin);
    }
  if (!sc.vehicles.empty() && fields.empty())
    sc.vehicles[0].node.fail("no plugin in this scenario takes vehicles (add a physics plugin)");
  for (auto& v : sc.vehicles) {
    for (auto it = v.node.node.begin(); it != v.node.node.end(); ++it) {
      std::string k = it->first.as<std::string>();
      Node value{it->second, v.node.file, v.node.join(k)};
      if (k == "robot" || k == "if" || k == "unless") continue;
      if (k == "topics") {
        v.topics = value.boolean();
        continue;
      }
      auto f = fields.find(k);
      if (f == fields.end()) {
        // a field of a switched plugin the scenario does not use (switched off here)
        auto sw = Loader::pluginIndex().switch_fields.find(k);
        if (sw != Loader::pluginIndex().switch_fields.end()) {
          v.params[k] = parseParamValue(sw->second.first, value);
          continue;
        }
        std::string known = "robot, topics";
        for (auto& [n, d] : fields) known += ", " + n;
        value.fail("unknown vehicle field '" + k + "' (fields: " + known + ")");
      }
      v.params[k] = parseParamValue(*f->second.spec, value);
      l.resolvePath(v.params[k], value);
    }
    for (auto& [n, d] : fields) {
      if (v.params.count(n)) continue;
      if (!d.spec->default_value)
        v.node.fail("vehicle '" + v.robot + "' needs field '" + n + "' (" + paramTypeName(d.spec->type) + ")");
      v.params[n] = *d.spec->default_value;
    }
  }
}

// per-vehicle topics: one channel per vehicle whose topics are on
void expandVehicleTopics(Scenario& sc) {
  for (auto& in : sc.instances) {
    auto expand = [&](const std::vector<TopicSpec>& specs, std::vector<ResolvedTopic>& out) {
      for (auto& t : specs) {
        if (!t.per_vehicle) continue;
        if (!t.switch_param.empty() && !in.params.at(t.switch_param).b) continue;
        for (auto& v : sc.vehicles) {
          if (!v.topics) continue;
          std::string name = resolveTopic(t.name, v.robot, v.origin + ": ");
          if (auto ok = checkTopicName(name); !ok) v.node["robot"].fail("topic '" + name + "' " + ok.why());
          out.push_back({t.name, name, &t, t.max_size});
        }
      }
    };
    expand(in.manifest->publishes, in.publishes);
    expand(in.manifest->subscribes, in.subscribes);
    // topics whose size grows with the fleet (/world/state)
    for (auto* list : {&in.publishes, &in.subscribes})
      for (auto& t : *list) {
        uint64_t m = uint64_t{t.spec->max_size} + uint64_t{t.spec->max_size_per_vehicle} * sc.vehicles.size();
        if (m > (uint64_t{1} << 30))
          throw Error(in.origin + ": topic " + t.name + " would need " + std::to_string(m >> 20) +
                      " MiB per message for " + std::to_string(sc.vehicles.size()) + " vehicles (at most 1024)");
        t.max_size = static_cast<uint32_t>(m);
      }
  }
}

}  // namespace catsim::core::detail
