#include "scenario.hpp"
#include "plugin_index.hpp"

#include "scenario_loader.hpp"
#include "wire.hpp"

#include "../bus/limits.hpp"
#include "../bus/protocol.hpp"

#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <tuple>

namespace fs = std::filesystem;

namespace catsim::core {

Result<void> checkTopicName(const std::string& n) {
  if (n.empty() || n[0] != '/') return refuse("topic names start with '/'");
  if (n == "/") return refuse("names no topic (a topic is /name or /ns/name)");
  if (n.size() > kMaxNameLength)
    return refuse("is " + std::to_string(n.size()) + " characters long; channels hold at most " +
                  std::to_string(kMaxNameLength));
  if (n.size() > 1 && n.back() == '/') return refuse("ends with '/'");
  bool seg_start = true;
  for (size_t i = 0; i < n.size(); ++i) {
    char c = n[i];
    if (c == '/') {
      if (seg_start && i != 0) return refuse("has an empty segment ('//')");
      seg_start = true;
      continue;
    }
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return refuse("has the character '" + printable(std::string(1, c)) + "' (allowed: A-Z a-z 0-9 _ /)");
    if (seg_start && c >= '0' && c <= '9') return refuse("has a segment starting with a digit");
    seg_start = false;
  }
  return {};
}

Result<void> checkRobotName(const std::string& n) {
  if (n.empty()) return refuse("is empty");
  if (auto r = checkTopicName("/" + n); !r) return r;
  if (n.find('/') != std::string::npos) return refuse("has a '/' (a robot name is one segment)");
  return {};
}

Result<void> checkInstanceName(const std::string& n) {
  if (n.empty()) return refuse("is empty");
  if (n.size() > kMaxNameLength)
    return refuse("is " + std::to_string(n.size()) + " characters long; names hold at most " +
                  std::to_string(kMaxNameLength));
  for (char c : n) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
              c == '-' || c == '/';
    if (!ok) return refuse("has the character '" + printable(std::string(1, c)) + "' (allowed: A-Z a-z 0-9 _ . - /)");
  }
  return {};
}

std::string resolveTopic(const std::string& declared, const std::string& robot, const std::string& where) {
  if (declared.rfind("~/", 0) == 0 || (declared[0] != '/')) {
    std::string rest = declared.rfind("~/", 0) == 0 ? declared.substr(2) : declared;
    if (robot.empty())
      throw Error(where + "topic '" + declared + "' is relative to the robot, but the instance has no robot:");
    return "/" + robot + "/" + rest;
  }
  return declared;
}

bool parseOverride(const std::string& arg, std::map<std::string, std::string>& out) {
  auto p = arg.find(":=");
  if (p == std::string::npos || p == 0) return false;
  out[arg.substr(0, p)] = arg.substr(p + 2);
  return true;
}

Result<void> ArgSpec::check(const std::string& value) const {
  if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end())
    return refuse("'" + printable(clip(value, 100)) + "' is not one of: " + join(choices));
  if (min || max) {
    auto d = parseDouble(value);
    if (!d) return refuse("expected a number, got '" + printable(clip(value, 100)) + "'");
    if ((min && *d < *min) || (max && *d > *max))
      return refuse("value " + clip(value, 60) + " is out of range [" + (min ? msg::formatDouble(*min) : "-inf") +
                    ", " + (max ? msg::formatDouble(*max) : "inf") + "]");
  }
  return {};
}

namespace detail {

const Loader::PluginIndex& Loader::pluginIndex() {
  static const PluginIndex index = [] {
    PluginIndex ix;
    // a broken manifest is reported when a scenario uses that plugin
    for (auto& p : summarizePlugins()) {
      const Manifest& man = p.fields;
      if (!man.scenario_key.empty()) ix.by_key.emplace(man.scenario_key, p.name);
      if (man.per_vehicle_instances && !man.switches.empty()) {
        ix.per_vehicle.emplace(p.name, man.switches);
        for (auto& vp : man.vehicle_params) ix.switch_fields.emplace(vp.name, std::make_pair(vp, p.name));
      }
    }
    return ix;
  }();
  return index;
}

std::string Loader::pluginForKey(const std::string& k) {
  auto& m = keyedPlugins();
  auto it = m.find(k);
  return it == m.end() ? "" : it->second;
}

}  // namespace detail

namespace {
using detail::Loader;

/// the passes in turn: resolve (args, includes, substitutions), expand (entries, vehicles,
/// per-vehicle instances and topics), wire (channels joined, the whole checked)
Scenario loadAny(const std::string& file, const Node* doc, const ScenarioOptions& opt) {
  Loader l;
  l.sc.file = file;
  l.stop = opt.stop;
  std::map<std::string, std::string> notes;
  for (auto& [k, v] : opt.overrides) notes[k] = k + ":=" + v + " on the command line";
  try {
    l.load(file, opt.overrides, notes, true, 0, doc);
  } catch (const Error& e) {
    // a value a name:=value override put there: say so
    const Location& at = e.location();
    std::string nt = at.line ? l.noteAt(at.file, at.line, at.column) : "";
    if (nt.empty()) throw;
    throw Error(std::string(e.what()) + " (the value comes from " + nt + ")", at);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own complaint about a node we did not foresee: in our words, with its place
    int line = e.mark.line >= 0 ? e.mark.line + 1 : 0, col = e.mark.column >= 0 ? e.mark.column + 1 : 0;
    throw Error(where(file, line, col, "", "cannot read this YAML (" + e.msg + ")"), Location{file, line, col});
  }
  for (auto& [k, params] : opt.entries) {
    std::string plugin = Loader::pluginForKey(k);
    if (plugin.empty()) throw Error("--" + k + ": no plugin on the search path serves '" + k + ":'");
    YAML::Node n;
    for (auto& [p, v] : params) n[p] = v;
    // beside the scenario's own entry of that key, under a name of its own
    l.keyed(k, Node{n, "--" + k, ""}, "--" + k, "cli." + k, -1);
  }
  if (l.sc.duration && *l.sc.duration * 1e9 < static_cast<double>(l.sc.step_ns))
    throw Error(file + ": duration: " + msg::formatDouble(*l.sc.duration) + " s is shorter than one step (" +
                msg::formatDouble(static_cast<double>(l.sc.step_ns) * 1e-9) + " s)");
  l.insertPerVehicle();
  detail::finishVehicles(l.sc, l);
  detail::expandVehicleTopics(l.sc);
  wire(l.sc);
  return std::move(l.sc);
}
}  // namespace

std::string describeScenario(const Scenario& sc) {
  std::string o = sc.file + (sc.doc.empty() ? "" : ": " + sc.doc) + "\n";
  o += "args (set with name:=value):\n";
  if (sc.arg_specs.empty()) o += "  (none)\n";
  for (auto& [name, a] : sc.arg_specs) {
    o += "  " + name + " default " + (a.default_text.empty() ? "\"\"" : a.default_text);
    if (!a.choices.empty()) o += "  one of {" + join(a.choices) + "}";
    if (a.min || a.max)
      o += "  range [" + (a.min ? msg::formatDouble(*a.min) : "-inf") + ", " +
           (a.max ? msg::formatDouble(*a.max) : "inf") + "]";
    o += "\n";
    if (!a.doc.empty()) o += "      " + a.doc + "\n";
  }
  return o;
}

Scenario loadScenario(const std::string& file, const ScenarioOptions& opt) {
  return loadAny(file, nullptr, opt);
}

Scenario loadScenario(const Node& doc, const ScenarioOptions& opt) {
  return loadAny(doc.file, &doc, opt);
}

}  // namespace catsim::core
