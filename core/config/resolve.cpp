// The loader's first pass: a scenario file and its includes read, args resolved (defaults,
// the command line, the includer), $(...) substituted, the top-level settings taken.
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

namespace fs = std::filesystem;

namespace catsim::core::detail {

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

std::string Loader::noteAt(const std::string& file, int line, int col) const {
  auto it = noted.find(std::make_tuple(file, line, col));
  return it == noted.end() ? "" : it->second;
}

std::string Loader::noteFor(const Node& n) const {
  return n.node.IsDefined() ? noteAt(n.file, n.line(), n.column()) : "";
}

void Loader::resolvePath(ParamValue& v, const Node& at) const {
  if (v.type != ParamType::kPath || v.s.empty() || v.s[0] == '/') return;
  if (v.s.find('/') == std::string::npos && v.s.find('.') == std::string::npos) return;
  bool from_command_line = !noteFor(at).empty() || at.file.rfind("--", 0) == 0 || !fs::exists(at.file);
  fs::path base = from_command_line ? fs::current_path() : fs::absolute(fs::path(at.file)).parent_path();
  v.s = (base / v.s).lexically_normal().string();
}

void Loader::substitute(YAML::Node n, const Node& ctx, const std::map<std::string, std::string>& args,
                        const std::string& dir, const std::map<std::string, std::string>& notes,
                        std::optional<int64_t> index) {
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

std::string Loader::expand(const std::string& s, const Node& here, const Node& ctx,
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
        here.fail("$(arg " + clip(rest, 100) + "): no such arg (declared: " + clip(joinKeys(args, ", ", "none"), 1000) +
                  ")");
      }
      out += it->second;
      if (auto nt = notes.find(rest); nt != notes.end()) note(ctx.file, here.line(), here.column(), nt->second);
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
        if (rest.find(k) != std::string::npos) this->note(ctx.file, here.line(), here.column(), note);
    } else {
      here.fail("unknown substitution $(" + clip(verb, 60) +
                " ...) (known: arg, env, optenv, dirname, cwd, eval, index)");
    }
    i = b + 1;
  }
  return out;
}

void Loader::poll() const {
  if (stop && stop->load(std::memory_order_relaxed)) throw LoadStopped{};
}

void Loader::load(const std::string& file, const std::map<std::string, std::string>& given,
                  const std::map<std::string, std::string>& given_notes, bool root, int depth, const Node* text) {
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
    auto allowed = spec.check(args[k]);
    if (allowed) continue;
    std::string from = notes.count(k)   ? " (from " + notes[k] + ")"
                       : given.count(k) ? " (from the include that sets it)"
                                        : "";
    Node{doc["args"][k].node, file, "args." + k}.fail(allowed.why() + from);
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
      if (auto ok = checkRobotName(r); !ok) v["robot"].fail("robot name '" + r + "' " + ok.why());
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
      // if: / unless: switch the entry, as they do a plugins: entry (they are no parameters)
      if (!enabled(e)) continue;
      // taken out in place: a copy would lose every value's line and column, and with them what
      // the command line set (out:=runs/x is relative to the working directory, not the file)
      e.node.remove("if");
      e.node.remove("unless");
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

}  // namespace catsim::core::detail
