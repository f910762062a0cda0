#include "scenario.hpp"

#include "eval.hpp"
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

std::string checkTopicName(const std::string& n) {
  if (n.empty() || n[0] != '/') return "topic names start with '/'";
  if (n == "/") return "names no topic (a topic is /name or /ns/name)";
  if (n.size() > kMaxNameLength)
    return "is " + std::to_string(n.size()) + " characters long; channels hold at most " +
           std::to_string(kMaxNameLength);
  if (n.size() > 1 && n.back() == '/') return "ends with '/'";
  bool seg_start = true;
  for (size_t i = 0; i < n.size(); ++i) {
    char c = n[i];
    if (c == '/') {
      if (seg_start && i != 0) return "has an empty segment ('//')";
      seg_start = true;
      continue;
    }
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return "has the character '" + printable(std::string(1, c)) + "' (allowed: A-Z a-z 0-9 _ /)";
    if (seg_start && c >= '0' && c <= '9') return "has a segment starting with a digit";
    seg_start = false;
  }
  return "";
}

std::string checkRobotName(const std::string& n) {
  if (n.empty()) return "is empty";
  std::string r = checkTopicName("/" + n);
  if (!r.empty()) return r;
  if (n.find('/') != std::string::npos) return "has a '/' (a robot name is one segment)";
  return "";
}

std::string checkInstanceName(const std::string& n) {
  if (n.empty()) return "is empty";
  if (n.size() > kMaxNameLength)
    return "is " + std::to_string(n.size()) + " characters long; names hold at most " + std::to_string(kMaxNameLength);
  for (char c : n) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
              c == '-' || c == '/';
    if (!ok) return "has the character '" + printable(std::string(1, c)) + "' (allowed: A-Z a-z 0-9 _ . - /)";
  }
  return "";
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

std::string ArgSpec::refuse(const std::string& value) const {
  if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end())
    return "'" + printable(clip(value, 100)) + "' is not one of: " + join(choices);
  if (min || max) {
    auto d = parseDouble(value);
    if (!d) return "expected a number, got '" + printable(clip(value, 100)) + "'";
    if ((min && *d < *min) || (max && *d > *max))
      return "value " + clip(value, 60) + " is out of range [" + (min ? msg::formatDouble(*min) : "-inf") + ", " +
             (max ? msg::formatDouble(*max) : "inf") + "]";
  }
  return "";
}

namespace {

/// an args: entry: a bare default, or {default, doc, choices, range}
ArgSpec parseArgSpec(const Node& v) {
  ArgSpec spec;
  if (!v.node.IsMap()) {
    spec.default_text = v.node.IsNull() ? "" : v.scalarText();
    return spec;
  }
  v.expectMap({"default", "doc", "choices", "range"});
  spec.default_text = v.has("default") ? v["default"].scalarText() : "";
  if (v.has("doc")) spec.doc = v["doc"].str();
  if (v.has("choices")) {
    Node c = v["choices"];
    c.expectList();
    if (c.node.size() == 0) c.fail("choices: give at least one value");
    for (size_t i = 0; i < c.node.size(); ++i) spec.choices.push_back(c.at(i).scalarText());
  }
  if (v.has("range")) {
    Node r = v["range"];
    if (!r.node.IsSequence() || r.node.size() != 2) r.fail("expected [min, max]");
    spec.min = r.at(0).num();
    spec.max = r.at(1).num();
    if (*spec.min > *spec.max) r.fail("min is above max");
  }
  return spec;
}

struct Loader {
  Scenario sc;
  const std::atomic<int>* stop{nullptr};
  size_t order = 0;
  size_t files = 0;                // scenario files read, counted each time one is included
  std::set<std::string> set_keys;  // top-level settings already taken
  // scalars whose text came from a command-line override, so an error about them can say so
  struct Noted {
    std::string file;
    int line, col;
    std::string note;  // "speed:=abc on the command line"
  };
  std::vector<Noted> noted;

  [[nodiscard]] std::string noteAt(const std::string& file, int line, int col) const {
    for (auto& n : noted)
      if (n.file == file && n.line == line && n.col == col) return n.note;
    return "";
  }
  [[nodiscard]] std::string noteFor(const Node& n) const {
    return n.node.IsDefined() ? noteAt(n.file, n.line(), n.column()) : "";
  }

  /// the one rule for paths: a relative path (one with a '/' or a '.'; a bare name such as
  /// a world's is kept) is relative to the folder of the file that names it, or to the
  /// working directory when the command line gave it (name:=value, --record)
  void resolvePath(ParamValue& v, const Node& at) const {
    if (v.type != ParamType::kPath || v.s.empty() || v.s[0] == '/') return;
    if (v.s.find('/') == std::string::npos && v.s.find('.') == std::string::npos) return;
    bool from_command_line = !noteFor(at).empty() || at.file.rfind("--", 0) == 0 || !fs::exists(at.file);
    fs::path base = from_command_line ? fs::current_path() : fs::absolute(fs::path(at.file)).parent_path();
    v.s = (base / v.s).lexically_normal().string();
  }

  // replaces $(arg x), $(env X), $(optenv X default), $(dirname), $(cwd), $(eval EXPR) and, inside
  // a repeat: entry, $(index) in every scalar; substitutions nest ($(eval $(arg n) - 1))
  void substitute(YAML::Node n, const Node& ctx, const std::map<std::string, std::string>& args, const std::string& dir,
                  const std::map<std::string, std::string>& notes = {}, std::optional<int64_t> index = {}) {
    if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) substitute(it->second, ctx, args, dir, notes, index);
    } else if (n.IsSequence()) {
      for (size_t i = 0; i < n.size(); ++i) substitute(n[i], ctx, args, dir, notes, index);
    } else if (n.IsScalar()) {
      std::string s = n.Scalar();
      if (s.find("$(") == std::string::npos) return;
      Node here{n, ctx.file, ""};
      n = expand(s, here, ctx, args, dir, notes, index);
    }
  }

  std::string expand(const std::string& s, const Node& here, const Node& ctx,
                     const std::map<std::string, std::string>& args, const std::string& dir,
                     const std::map<std::string, std::string>& notes, std::optional<int64_t> index) {
    std::string out;
    size_t i = 0;
    while (i < s.size()) {
      size_t a = s.find("$(", i);
      if (a == std::string::npos) {
        out += s.substr(i);
        break;
      }
      out += s.substr(i, a - i);
      // the matching ')': parentheses nest, and those inside "..." or '...' do not count
      size_t b = a + 2;
      int depth = 1;
      char quote = 0;
      for (; b < s.size(); ++b) {
        char c = s[b];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '(') {
          ++depth;
        } else if (c == ')' && --depth == 0) {
          break;
        }
      }
      if (b >= s.size()) here.fail("unclosed '$(' in '" + clip(s) + "'");
      std::string expr = expand(s.substr(a + 2, b - a - 2), here, ctx, args, dir, notes, index);
      std::string verb = expr.substr(0, expr.find(' '));
      std::string rest = expr.size() > verb.size() ? expr.substr(verb.size() + 1) : "";
      if (verb == "arg") {
        auto it = args.find(rest);
        if (it == args.end()) {
          here.fail("$(arg " + clip(rest, 100) +
                    "): no such arg (declared: " + clip(joinKeys(args, ", ", "none"), 1000) + ")");
        }
        out += it->second;
        if (auto nt = notes.find(rest); nt != notes.end())
          noted.push_back({ctx.file, here.line(), here.column(), nt->second});
      } else if (verb == "env" || verb == "optenv") {
        std::string var = rest.substr(0, rest.find(' '));
        const char* v = std::getenv(var.c_str());
        if (v)
          out += v;
        else if (verb == "optenv")
          out += rest.size() > var.size() ? rest.substr(var.size() + 1) : "";
        else
          here.fail("$(env " + clip(var, 100) + "): environment variable is not set");
      } else if (verb == "dirname") {
        out += dir;
      } else if (verb == "cwd") {
        out += fs::current_path().string();
      } else if (verb == "index") {
        if (!index) here.fail("$(index) is only known inside a repeat: entry");
        out += std::to_string(*index);
      } else if (verb == "eval") {
        try {
          out += evalExpression(rest, args, index);
        } catch (const Error& e) {
          here.fail("$(eval " + clip(rest) + "): " + e.what());
        }
        // an arg the expression names may come from the command line
        for (auto& [k, note] : notes)
          if (rest.find(k) != std::string::npos) noted.push_back({ctx.file, here.line(), here.column(), note});
      } else {
        here.fail("unknown substitution $(" + clip(verb, 60) +
                  " ...) (known: arg, env, optenv, dirname, cwd, eval, index)");
      }
      i = b + 1;
    }
    return out;
  }

  // a vehicles: or plugins: list with its repeat: entries expanded (`repeat: N` makes N
  // copies of the entry, $(index) 0 to N-1 in each), then substituted
  void substituteList(const std::string& key, const Node& ctx, const std::map<std::string, std::string>& args,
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
      if (ctx.source && copies * ctx.source->size() > (size_t{1} << 28))
        at.fail("repeat: " + std::to_string(copies) + " copies of entries of a " + std::to_string(ctx.source->size()) +
                "-byte file are too many (a repeat parses its file once per copy)");
      for (int64_t k = 0; k < *n; ++k) {
        poll();
        // a fresh parse of the document: the copy keeps the original's lines and columns
        YAML::Node copy = ctx.source ? YAML::Load(*ctx.source)[key][i] : YAML::Clone(e);
        copy.remove("repeat");
        substitute(copy, ctx, args, dir, notes, k);
        out.push_back(copy);
      }
    }
    list = out;
  }

  // false when the entry has an `if:` that is false or an `unless:` that is true
  static bool enabled(const Node& e) {
    if (e.has("if") && !e["if"].boolean()) return false;
    if (e.has("unless") && e["unless"].boolean()) return false;
    return true;
  }

  // given: the args the includer or the command line sets; notes: which of them come from
  // the command line (as "name:=value on the command line")
  // `text`: the document itself (made in code), else it is read from `file`
  /// a signal stops loading here
  void poll() const {
    if (stop && stop->load(std::memory_order_relaxed)) throw LoadStopped{};
  }

  void load(const std::string& file, const std::map<std::string, std::string>& given,
            const std::map<std::string, std::string>& given_notes, bool root, int depth, const Node* text = nullptr) {
    poll();
    if (depth > 16) throw Error(file + ": include: includes nest more than 16 deep (a cycle?)");
    if (++files > kMaxScenarioFiles)
      throw Error(file + ": include: the scenario reads more than " + std::to_string(kMaxScenarioFiles) +
                  " scenario files (includes of includes fan out); a scenario may read at most " +
                  std::to_string(kMaxScenarioFiles));
    Node doc = text ? *text : loadYamlFile(file, "scenario");
    if (!text) sc.files.push_back(file);
    if (doc.node.IsNull()) doc.fail("the scenario is empty");
    if (!doc.node.IsMap())
      doc.fail(std::string("a scenario is a map of keys (doc, args, vehicles, plugins, ...), not a ") +
               (doc.node.IsSequence() ? "list" : "single value"));
    static const std::set<std::string> kCore{"doc",        "args",    "step",    "duration", "seed",
                                             "clock_rate", "threads", "include", "vehicles", "plugins"};
    // a key the core does not know may be served by a plugin (record: -> the recorder)
    std::vector<std::pair<std::string, Node>> served;
    for (auto it = doc.node.begin(); it != doc.node.end(); ++it) {
      std::string k = it->first.as<std::string>();
      if (kCore.count(k)) continue;
      std::string plugin = pluginForKey(k);
      if (plugin.empty()) {
        std::vector<std::string> known(kCore.begin(), kCore.end());
        for (auto& [n, f] : keyedPlugins()) known.push_back(n);
        Node{it->first, file, k}.fail("unknown key '" + k + "' (known: " + join(known) + ")");
      }
      served.emplace_back(k, Node{it->second, file, k});
    }
    std::string dir = text ? fs::current_path().string() : fs::absolute(fs::path(file)).parent_path().string();

    // args: declared defaults, then what the includer or command line gives
    std::map<std::string, std::string> args;
    std::map<std::string, ArgSpec> specs;
    if (doc.has("args")) {
      Node a = doc["args"];
      if (!a.node.IsMap()) a.fail("expected a map of arg name to default");
      substitute(a.node, a, {}, dir);
      for (auto it = a.node.begin(); it != a.node.end(); ++it) {
        std::string k = it->first.as<std::string>();
        Node v{it->second, file, a.join(k)};
        ArgSpec spec = parseArgSpec(v);
        args[k] = spec.default_text;
        specs.emplace(k, std::move(spec));
      }
    }
    for (auto& [k, v] : given) {
      if (!args.count(k)) {
        throw Error(file + ": args: " + (root ? "command line sets" : "include sets") + " arg '" + k +
                    "', which the scenario does not declare (declared: " + joinKeys(args, ", ", "none") + ")");
      }
      args[k] = v;
    }
    std::map<std::string, std::string> notes;
    for (auto& [k, v] : given_notes)
      if (args.count(k)) notes[k] = v;
    // an arg with choices or a range takes only those values, whoever sets it
    for (auto& [k, spec] : specs) {
      std::string why = spec.refuse(args[k]);
      if (why.empty()) continue;
      std::string from = notes.count(k)   ? " (from " + notes[k] + ")"
                         : given.count(k) ? " (from the include that sets it)"
                                          : "";
      Node{doc["args"][k].node, file, "args." + k}.fail(why + from);
    }
    if (root) {
      sc.arg_specs = specs;
      if (doc.has("doc")) sc.doc = doc["doc"].str();
    }
    for (const char* key : {"step", "duration", "seed", "clock_rate", "threads", "include"})
      if (doc.has(key)) substitute(doc.node[key], doc, args, dir, notes);
    for (const char* key : {"vehicles", "plugins"})
      if (doc.has(key)) substituteList(key, doc, args, dir, notes);
    if (root) sc.args = args;

    // the top scenario's settings win; an included scenario's fill in what is still unset
    auto settable = [&](const char* key) {
      if (!doc.has(key)) return false;
      return set_keys.insert(key).second;
    };
    if (settable("step")) {
      double s = doc["step"].num();
      if (!(s >= kMinStepS && s <= kMaxStepS)) doc["step"].fail("physics step must be between 1e-6 and 1 s");
      sc.step_ns = std::llround(s * 1e9);
    }
    if (settable("duration")) {
      double d = doc["duration"].num();
      if (!(d > 0 && d <= kMaxDurationS)) doc["duration"].fail("must be between 0 and 1e9 seconds");
      sc.duration = d;
    }
    if (settable("seed")) {
      int64_t s = doc["seed"].integer();
      if (s < 0) doc["seed"].fail("must be non-negative");
      sc.seed = static_cast<uint64_t>(s);
    }
    if (settable("threads")) {
      int64_t t = doc["threads"].integer();
      if (t < 0 || t > 256) doc["threads"].fail("must be from 0 (the machine's cores) to 256");
      sc.threads = static_cast<int>(t);
    }
    if (settable("clock_rate")) {
      double r = doc["clock_rate"].num();
      // a /clock slower than one message in 10 s leaves a ROS node on sim time waiting
      if (!(r == 0 || (r >= kMinClockRateHz && r <= kMaxRateHz)))
        doc["clock_rate"].fail("must be 0 (every tick) or a rate from 0.1 to 1e9 Hz, got " +
                               clip(doc["clock_rate"].scalarText(), 60));
      sc.clock_rate = r;
    }

    if (doc.has("include")) {
      Node inc = doc["include"];
      inc.expectList();
      for (size_t i = 0; i < inc.node.size(); ++i) {
        Node e = inc.at(i);
        e.expectMap({"file", "args", "if", "unless"});
        if (!enabled(e)) continue;
        fs::path f = e["file"].str();
        if (f.is_relative()) f = fs::path(dir) / f;
        if (!fs::exists(f)) e["file"].fail("no such scenario file: " + f.string());
        std::map<std::string, std::string> iargs, inotes;
        if (e.has("args")) {
          Node a = e["args"];
          if (!a.node.IsMap()) a.fail("expected a map of arg name to value");
          for (auto it = a.node.begin(); it != a.node.end(); ++it) {
            std::string k = it->first.as<std::string>();
            Node v{it->second, file, a.join(k)};
            iargs[k] = v.scalarText();
            if (std::string nt = noteFor(v); !nt.empty()) inotes[k] = nt;
          }
        }
        try {
          load(f.string(), iargs, inotes, false, depth + 1);
        } catch (const Error& err) {
          throw Error(std::string(err.what()) + " (included from " + file + ":" + std::to_string(e.line()) + ")",
                      err.location());
        }
      }
    }

    if (doc.has("vehicles")) {
      Node vs = doc["vehicles"];
      vs.expectList();
      for (size_t i = 0; i < vs.node.size(); ++i) {
        poll();
        Node v = vs.at(i);
        if (!v.node.IsMap()) v.fail("expected a map with at least robot:");
        if (!enabled(v)) continue;
        if (!v.has("robot")) v.fail("a vehicle needs robot: (its unique name)");
        std::string r = v["robot"].str();
        std::string bad = checkRobotName(r);
        if (!bad.empty()) v["robot"].fail("robot name '" + r + "' " + bad);
        std::string origin = file + ":" + std::to_string(v.line());
        for (auto& prev : sc.vehicles)
          if (prev.robot == r) v["robot"].fail("duplicate robot name '" + r + "' (first used at " + prev.origin + ")");
        if (sc.vehicles.size() >= kMaxVehicles)
          v.fail("more than " + std::to_string(kMaxVehicles) + " vehicles; a scenario may have at most " +
                 std::to_string(kMaxVehicles));
        sc.vehicles.push_back(VehicleSpec{r, v, origin, true, {}});
      }
    }

    for (auto& [k, n] : served) {
      substitute(n.node, doc, args, dir, notes);
      for (size_t i = 0; i < (n.node.IsSequence() ? n.node.size() : 1); ++i) {
        Node e = n.node.IsSequence() ? n.at(i) : n;
        if (!e.node.IsMap()) e.fail("expected a map of " + pluginForKey(k) + " parameters");
        keyed(k, e, file, n.node.IsSequence() ? k + std::to_string(i) : k, depth);
      }
    }
    if (doc.has("plugins")) {
      Node ps = doc["plugins"];
      ps.expectList();
      for (size_t i = 0; i < ps.node.size(); ++i) {
        Node e = ps.at(i);
        e.expectMap({"plugin", "name", "robot", "priority", "params", "remap", "if", "unless"});
        if (!enabled(e)) continue;
        instance(e, file);
      }
    }
  }

  // what the plugins on the search path offer a scenario beyond plugins:, read once
  struct PluginIndex {
    std::map<std::string, std::string> by_key;                                // top-level scenario key -> plugin
    std::map<std::string, std::vector<Manifest::VehicleSwitch>> per_vehicle;  // plugin -> the fields that insert it
    // the vehicle fields of those plugins: a switch set to false names a plugin the scenario need not list
    std::map<std::string, std::pair<ParamSpec, std::string>> switch_fields;  // field -> (spec, plugin)
  };
  static const PluginIndex& pluginIndex() {
    static const PluginIndex index = [] {
      PluginIndex ix;
      for (auto& [name, mf] : listPlugins()) {
        try {
          Manifest man = loadManifest(mf);
          if (!man.scenario_key.empty()) ix.by_key.emplace(man.scenario_key, name);
          if (man.per_vehicle_instances && !man.switches.empty()) {
            ix.per_vehicle.emplace(name, man.switches);
            for (auto& vp : man.vehicle_params) ix.switch_fields.emplace(vp.name, std::make_pair(vp, name));
          }
        } catch (const Error&) {
          // a broken manifest is reported when a scenario uses that plugin
        }
      }
      return ix;
    }();
    return index;
  }
  static const std::map<std::string, std::string>& keyedPlugins() { return pluginIndex().by_key; }

  // per-vehicle plugins: a plugins: entry without a robot is the settings of every vehicle's
  // instance; vehicles whose switch field is true get one (unless an entry names their robot)
  struct Template {
    Node entry;  // as written (its marks name the scenario's line in errors)
    std::string file;
  };
  std::map<std::string, Template> templates;

  void insertPerVehicle() {
    std::set<std::string> wanted;  // plugins with a template or a switch
    for (auto& [p, t] : templates) wanted.insert(p);
    for (auto& [p, sw] : pluginIndex().per_vehicle) wanted.insert(p);
    static const std::vector<Manifest::VehicleSwitch> kEvery{{"", false, {}, {}}};  // no switch: every vehicle
    for (auto& v : sc.vehicles)
      for (auto& plugin : wanted) {
        // an entry naming this robot replaces what the switches would insert
        bool have = false;
        for (auto& in : sc.instances) have |= in.manifest.name == plugin && in.robot == v.robot && !in.inserted;
        if (have) continue;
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
  static std::string pluginForKey(const std::string& k) {
    auto& m = keyedPlugins();
    auto it = m.find(k);
    return it == m.end() ? "" : it->second;
  }

  // `record: {file: run.bag}` is the instance {plugin: <the recorder>, name: record, params: {file: run.bag}}.
  // A scenario that includes another and sets the same key changes the included entry: its
  // parameters over the included ones, the instance where the included one was
  std::map<std::string, int> keyed_depth;  // instance name -> the include depth that made it

  void keyed(const std::string& key, const Node& entry, const std::string& file, const std::string& name, int depth) {
    std::optional<InstanceSpec> old;
    size_t at = 0;
    if (auto d = keyed_depth.find(name); d != keyed_depth.end() && d->second > depth)
      for (size_t i = 0; i < sc.instances.size(); ++i)
        if (sc.instances[i].name == name) {
          at = i;
          old = std::move(sc.instances[i]);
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

  // a per-vehicle plugin's instance for one vehicle, inserted by a switch (or for every vehicle)
  struct Inserted {
    std::string robot, name;  // name "": <robot>.<plugin>
    const Manifest::VehicleSwitch* by;
  };

  // `at`: the entry's position when `e` was made for it (a scenario key such as record:);
  // `as`: an inserted per-vehicle instance (the entry names no robot)
  // `inherited`: the values of an included entry this one changes (parameters it does not give)
  void instance(const Node& e, const std::string& file, const Node* at = nullptr, const Inserted* as = nullptr,
                const std::map<std::string, ParamValue>* inherited = nullptr) {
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
      std::string bad = checkRobotName(inst.robot);
      if (!bad.empty()) e["robot"].fail("robot name '" + inst.robot + "' " + bad);
    }
    // a scenario may reorder an instance within its phase (lower runs first)
    if (e.has("priority")) {
      inst.manifest.priority = parsePriority(e["priority"]);
    }
    inst.name = as && !as->name.empty() ? as->name
                : e.has("name") && !as  ? e["name"].str()
                                        : (inst.robot.empty() ? m.name : inst.robot + "." + m.name);
    if (std::string bad = checkInstanceName(inst.name); !bad.empty())
      (e.has("name") ? e["name"] : e).fail("instance name '" + inst.name + "' " + bad);
    for (auto& other : sc.instances)
      if (other.name == inst.name)
        e.fail("two plugin instances are named '" + inst.name + "' (the other at " + other.origin +
               "); give one a name:");

    // parameters: every given one declared and valid, every required one given
    Node given = e["params"];
    if (given.node && !given.node.IsNull() && !given.node.IsMap()) given.fail("expected a map of parameters");
    if (given.node && given.node.IsMap()) {
      for (auto it = given.node.begin(); it != given.node.end(); ++it) {
        std::string k = it->first.as<std::string>();
        Node v{it->second, file, given.join(k)};
        const ParamSpec* spec = m.param(k);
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
        std::string bad = checkTopicName(name);
        if (!bad.empty()) {
          Node at = remap.count(t.name) ? e["remap"][t.name] : e;
          at.fail("topic '" + name + "' " + bad);
        }
        out.push_back({t.name, name, &t, t.max_size, remap.count(t.name) > 0});
      }
    };
    if (sc.instances.size() >= kMaxInstances)
      e.fail("more than " + std::to_string(kMaxInstances) + " plugin instances; a scenario may have at most " +
             std::to_string(kMaxInstances));
    sc.instances.push_back(std::move(inst));
    InstanceSpec& placed = sc.instances.back();
    resolveAll(placed.manifest.publishes, placed.publishes);
    resolveAll(placed.manifest.subscribes, placed.subscribes);
  }
};

// vehicles: every field declared by some plugin's vehicle_params, typed and in range
void finishVehicles(Scenario& sc, const Loader& l) {
  struct Declared {
    const ParamSpec* spec;
    std::string plugin;
  };
  std::map<std::string, Declared> fields;
  for (auto& in : sc.instances)
    for (auto& vp : in.manifest.vehicle_params) {
      auto [it, fresh] = fields.emplace(vp.name, Declared{&vp, in.manifest.name});
      if (!fresh && it->second.spec->type != vp.type)
        throw Error(in.origin + ": plugins: vehicle field '" + vp.name + "' is " + paramTypeName(vp.type) + " for " +
                    in.manifest.name + " but " + paramTypeName(it->second.spec->type) + " for " + it->second.plugin);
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
          std::string bad = checkTopicName(name);
          if (!bad.empty()) v.node["robot"].fail("topic '" + name + "' " + bad);
          out.push_back({t.name, name, &t, t.max_size});
        }
      }
    };
    expand(in.manifest.publishes, in.publishes);
    expand(in.manifest.subscribes, in.subscribes);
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

}  // namespace

namespace {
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
  finishVehicles(l.sc, l);
  expandVehicleTopics(l.sc);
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
