#include "manifest.hpp"

#include <cctype>

#include "../bus/limits.hpp"

#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>

namespace fs = std::filesystem;

namespace catsim::core {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    case ParamType::kString:
      return "string";
    case ParamType::kPath:
      return "path";
  }
  return "?";
}

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::kPreStep:
      return "pre_step";
    case Phase::kStep:
      return "step";
    case Phase::kPostStep:
      return "post_step";
  }
  return "?";
}

const ParamSpec* Manifest::param(const std::string& n) const {
  for (auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

const ParamSpec* Manifest::vehicleParam(const std::string& n) const {
  for (auto& p : vehicle_params)
    if (p.name == n) return &p;
  return nullptr;
}

ParamValue parseParamValue(const ParamSpec& spec, const Node& n) {
  ParamValue v;
  v.type = spec.type;
  v.s = n.scalarText();
  switch (spec.type) {
    case ParamType::kBool: {
      auto b = parseBool(v.s);
      if (!b) n.fail("expected bool (true or false), got '" + clip(v.s) + "'");
      v.b = *b;
      break;
    }
    case ParamType::kInt: {
      auto i = parseInt(v.s);
      if (!i) n.fail("expected int, got '" + clip(v.s) + "'");
      v.i = *i;
      v.d = static_cast<double>(*i);
      break;
    }
    case ParamType::kDouble: {
      auto d = parseDouble(v.s);
      if (!d) n.fail("expected double, got '" + clip(v.s) + "'");
      v.d = *d;
      break;
    }
    case ParamType::kString:
    case ParamType::kPath:
      break;
  }
  if (spec.type == ParamType::kInt || spec.type == ParamType::kDouble) {
    auto text = [](double x) { return msg::formatDouble(x); };
    if ((spec.min && v.d < *spec.min) || (spec.max && v.d > *spec.max))
      n.fail("value " + v.s + " is out of range [" + (spec.min ? text(*spec.min) : "-inf") + ", " +
             (spec.max ? text(*spec.max) : "inf") + "]" + (spec.unit.empty() ? "" : " " + spec.unit));
  }
  if (!spec.choices.empty()) {
    if (std::find(spec.choices.begin(), spec.choices.end(), v.s) == spec.choices.end())
      n.fail("'" + clip(v.s) + "' is not one of: " + join(spec.choices));
  }
  if (!spec.extensions.empty() && !v.s.empty()) {
    std::string lower = v.s;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    bool ok = false;
    for (auto& e : spec.extensions)
      ok |= lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0;
    if (!ok)
      n.fail("'" + v.s + "' does not end in " + join(spec.extensions, ", ") + " (the kinds of file it can write)");
  }
  return v;
}

int parsePriority(const Node& n) {
  std::string s = n.scalarText();
  if (s == "first") return kPriorityFirst;
  if (s == "early") return kPriorityEarly;
  if (s == "normal") return kPriorityNormal;
  if (s == "late") return kPriorityLate;
  if (s == "last") return kPriorityLast;
  auto i = parseInt(s);
  if (!i || *i < -kMaxPriority || *i > kMaxPriority)
    n.fail("expected an integer from -1000000 to 1000000 or one of first, early, normal, late, last; got '" + s + "'");
  return static_cast<int>(*i);
}

static std::vector<TopicSpec> parseTopics(const Node& list, bool subscribes) {
  std::vector<TopicSpec> out;
  if (!list.node) return out;
  list.expectList();
  for (size_t i = 0; i < list.node.size(); ++i) {
    Node t = list.at(i);
    if (subscribes)
      t.expectMap({"topic", "type", "max_size", "queue", "history", "per_vehicle", "switch", "max_size_per_vehicle",
                   "shared", "external", "doc"});
    else
      t.expectMap({"topic", "type", "max_size", "queue", "history", "per_vehicle", "switch", "max_size_per_vehicle",
                   "external", "doc"});
    TopicSpec s;
    s.name = t["topic"].str();
    s.type = t["type"].str();
    s.info = msg::findType(s.type);
    if (!s.info) t["type"].fail("unknown message type '" + s.type + "'");
    if (t.has("max_size")) {
      int64_t m = t["max_size"].integer();
      if (m < s.info->size || m > (int64_t{1} << 30))
        t["max_size"].fail("must be between the type's fixed size (" + std::to_string(s.info->size) +
                           " bytes) and 1 GiB");
      s.max_size = static_cast<uint32_t>(m);
    } else if (s.info->isVariable()) {
      t.fail("type " + s.type + " has variable arrays: declare its max_size in bytes");
    } else {
      s.max_size = s.info->size;
    }
    if (t.has("queue")) {
      int64_t q = t["queue"].integer();
      if (q < 1 || q > kMaxQueue)
        t["queue"].fail("must be between 1 and " + std::to_string(kMaxQueue) + " (iceoryx's queue capacity)");
      s.queue = static_cast<uint32_t>(q);
    }
    if (t.has("history")) {
      int64_t h = t["history"].integer();
      if (h < 0 || h > kMaxHistory)
        t["history"].fail("must be between 0 and " + std::to_string(kMaxHistory) + " (iceoryx's history capacity)");
      s.history = static_cast<uint32_t>(h);
    }
    if (t.has("per_vehicle")) s.per_vehicle = t["per_vehicle"].boolean();
    if (t.has("max_size_per_vehicle")) {
      int64_t m = t["max_size_per_vehicle"].integer();
      if (m < 0 || m > (1 << 20)) t["max_size_per_vehicle"].fail("must be between 0 and 1 MiB");
      s.max_size_per_vehicle = static_cast<uint32_t>(m);
    }
    if (t.has("switch")) s.switch_param = t["switch"].str();
    if (t.has("external")) s.external = t["external"].boolean();
    if (t.has("shared")) s.shared = t["shared"].boolean();
    if (t.has("doc")) s.doc = t["doc"].str();
    out.push_back(std::move(s));
  }
  return out;
}

static std::vector<ParamSpec> parseParamSpecs(const Node& ps) {
  std::vector<ParamSpec> out;
  if (!ps.node) return out;
  if (!ps.node.IsMap()) ps.fail("expected a map of parameter name to its declaration");
  for (auto it = ps.node.begin(); it != ps.node.end(); ++it) {
    std::string pname = it->first.as<std::string>();
    Node p{it->second, ps.file, ps.join(pname)};
    p.expectMap({"type", "default", "unit", "range", "choices", "output", "extensions", "doc"});
    ParamSpec s;
    s.name = pname;
    std::string ty = p["type"].str();
    if (ty == "bool")
      s.type = ParamType::kBool;
    else if (ty == "int")
      s.type = ParamType::kInt;
    else if (ty == "double")
      s.type = ParamType::kDouble;
    else if (ty == "string")
      s.type = ParamType::kString;
    else if (ty == "path")
      s.type = ParamType::kPath;
    else
      p["type"].fail("unknown parameter type '" + ty + "' (bool, int, double, string, path)");
    if (p.has("unit")) s.unit = p["unit"].str();
    if (p.has("doc")) s.doc = p["doc"].str();
    if (p.has("range")) {
      Node r = p["range"];
      if (!r.node.IsSequence() || r.node.size() != 2) r.fail("expected [min, max]");
      s.min = r.at(0).num();
      s.max = r.at(1).num();
    }
    if (p.has("choices")) {
      Node c = p["choices"];
      c.expectList();
      for (size_t i = 0; i < c.node.size(); ++i) s.choices.push_back(c.at(i).str());
    }
    if (p.has("output")) {
      if (s.type != ParamType::kPath) p["output"].fail("only a path parameter is an output");
      std::string k = p["output"].str();
      if (k != "file" && k != "folder") p["output"].fail("expected file or folder, got '" + k + "'");
      s.output = k == "file" ? OutputKind::kFile : OutputKind::kFolder;
    }
    if (p.has("extensions")) {
      Node e = p["extensions"];
      if (s.type != ParamType::kPath) e.fail("only a path parameter has extensions");
      e.expectList();
      for (size_t i = 0; i < e.node.size(); ++i) {
        std::string x = e.at(i).str();
        if (x.size() < 2 || x[0] != '.') e.at(i).fail("an extension starts with '.' (as .png)");
        s.extensions.push_back(x);
      }
    }
    if (p.has("default")) s.default_value = parseParamValue(s, p["default"]);
    out.push_back(std::move(s));
  }
  return out;
}

void parseIndexFields(const Node& root, Manifest& m) {
  m.name = root["name"].str();
  m.vehicle_params = parseParamSpecs(root["vehicle_params"]);
  if (root.has("scenario_key")) m.scenario_key = root["scenario_key"].str();
  if (!root.has("per_vehicle")) return;
  Node pv = root["per_vehicle"];
  pv.expectMap({"switch", "switches"});
  m.per_vehicle_instances = true;
  auto field = [&](const Node& at, const std::string& f) {
    const ParamSpec* sw = m.vehicleParam(f);
    if (!sw || sw->type != ParamType::kBool) at.fail("names '" + f + "', which is not a bool field of vehicle_params");
  };
  if (pv.has("switch")) {
    field(pv["switch"], pv["switch"].str());
    m.switches.push_back({pv["switch"].str(), false, {}, {}});
  }
  if (pv.has("switches")) {
    Node ss = pv["switches"];
    if (!ss.node.IsMap()) ss.fail("expected a map of vehicle field to {params: {...}, remap: {...}}");
    for (auto it = ss.node.begin(); it != ss.node.end(); ++it) {
      std::string f = it->first.as<std::string>();
      Node s{it->second, ss.file, ss.join(f)};
      field(s, f);
      Manifest::VehicleSwitch sw{f, true, {}, {}};
      if (!s.node.IsNull()) {
        s.expectMap({"params", "remap"});
        for (const char* what : {"params", "remap"}) {
          if (!s.has(what)) continue;
          Node kv = s[what];
          if (!kv.node.IsMap()) kv.fail("expected a map");
          for (auto i = kv.node.begin(); i != kv.node.end(); ++i)
            (std::string(what) == "params" ? sw.params : sw.remap)[i->first.as<std::string>()] =
                Node{i->second, kv.file, kv.join(i->first.as<std::string>())}.scalarText();
        }
      }
      m.switches.push_back(std::move(sw));
    }
  }
}

Manifest loadManifest(const fs::path& file) {
  return loadManifest(loadYamlFile(file.string(), "manifest"), file);
}

Manifest loadManifest(const Node& root, const fs::path& file) {
  root.expectMap({"name",         "kind",       "library",          "phase",          "priority",    "rate_param",
                  "doc",          "params",     "vehicle_params",   "publishes",      "subscribes",  "subscribes_all",
                  "scenario_key", "option",     "publishes_any",    "subscribes_any", "free_params", "per_vehicle",
                  "runs_on",      "interposes", "parallel_shutdown"});
  Manifest m;
  m.file = file;
  parseIndexFields(root, m);
  m.kind = root["kind"].str();
  static const std::set<std::string> kKinds{"physics", "sensor", "injector", "controller", "recorder", "bridge"};
  if (!kKinds.count(m.kind))
    root["kind"].fail("unknown kind '" + m.kind + "' (physics, sensor, injector, controller, recorder, bridge)");
  m.library = root["library"].str();
  std::string ph = root["phase"].str();
  if (ph == "pre_step")
    m.phase = Phase::kPreStep;
  else if (ph == "step")
    m.phase = Phase::kStep;
  else if (ph == "post_step")
    m.phase = Phase::kPostStep;
  else
    root["phase"].fail("unknown phase '" + ph + "' (pre_step, step, post_step)");
  if (root.has("priority")) m.priority = parsePriority(root["priority"]);
  if (root.has("doc")) m.doc = root["doc"].str();
  m.params = parseParamSpecs(root["params"]);
  if (root.has("rate_param")) {
    m.rate_param = root["rate_param"].str();
    const ParamSpec* rp = m.param(m.rate_param);
    if (!rp || rp->type != ParamType::kDouble)
      root["rate_param"].fail("names '" + m.rate_param + "', which is not a declared double parameter");
  }
  if (root.has("subscribes_all")) {
    int64_t q = root["subscribes_all"].integer();
    if (q < 1 || q > kMaxQueue)
      root["subscribes_all"].fail("the queue depth for every channel: 1 to " + std::to_string(kMaxQueue));
    m.subscribes_all = static_cast<uint32_t>(q);
  }
  if (root.has("parallel_shutdown")) m.parallel_shutdown = root["parallel_shutdown"].boolean();
  if (root.has("option")) {
    Node o = root["option"];
    o.expectMap({"flag", "param", "doc"});
    if (m.scenario_key.empty()) o.fail("an option adds an entry of the plugin's scenario_key: give scenario_key");
    Manifest::Option opt{o["flag"].str(), o["param"].str(), o.has("doc") ? o["doc"].str() : ""};
    if (opt.flag.size() < 3 || opt.flag.rfind("--", 0) != 0 ||
        opt.flag.find_first_not_of("abcdefghijklmnopqrstuvwxyz-", 2) != std::string::npos)
      o["flag"].fail("expected --name (lowercase letters and -), got '" + opt.flag + "'");
    if (!m.param(opt.param)) o["param"].fail("names no parameter of the plugin");
    m.option = opt;
  }
  if (root.has("publishes_any")) {
    Node a = root["publishes_any"];
    a.expectMap({"topics", "max_size"});
    int64_t t = a["topics"].integer(), sz = a["max_size"].integer();
    if (t < 1 || t > 256) a["topics"].fail("1 to 256 channels");
    if (sz < 8 || sz > (1 << 26)) a["max_size"].fail("8 bytes to 64 MiB");
    m.any_topics = static_cast<uint32_t>(t);
    m.any_max_size = static_cast<uint32_t>(sz);
  }
  if (root.has("subscribes_any")) {
    Node a = root["subscribes_any"];
    a.expectMap({"topics", "queue"});
    int64_t t = a["topics"].integer();
    if (t < 1 || t > 256) a["topics"].fail("1 to 256 channels");
    m.sub_any_topics = static_cast<uint32_t>(t);
    if (a.has("queue")) {
      int64_t q = a["queue"].integer();
      if (q < 1 || q > kMaxQueue) a["queue"].fail("the queue depth: 1 to " + std::to_string(kMaxQueue));
      m.sub_any_queue = static_cast<uint32_t>(q);
    }
  }
  if (root.has("free_params")) m.free_params = root["free_params"].boolean();
  m.publishes = parseTopics(root["publishes"], false);
  m.subscribes = parseTopics(root["subscribes"], true);
  for (auto* list : {&m.publishes, &m.subscribes})
    for (auto& t : *list) {
      if (t.switch_param.empty()) continue;
      const ParamSpec* sp = m.param(t.switch_param);
      if (!sp || sp->type != ParamType::kBool)
        throw Error(file.string() + ": topic " + t.name + ": switch '" + t.switch_param +
                    "' is not a declared bool parameter");
    }
  if (root.has("runs_on")) {
    m.runs_on = root["runs_on"].str();
    bool found = false;
    for (auto& t : m.subscribes) found |= t.name == m.runs_on;
    if (!found) root["runs_on"].fail("names '" + m.runs_on + "', which is not a topic under subscribes");
  }
  if (root.has("interposes")) {
    Node ip = root["interposes"];
    ip.expectMap({"topic", "with"});
    Manifest::Interpose x{ip["topic"].str(), ip["with"].str()};
    const TopicSpec *in = nullptr, *out = nullptr;
    for (auto& t : m.subscribes)
      if (t.name == x.topic) in = &t;
    for (auto& t : m.publishes)
      if (t.name == x.with) out = &t;
    if (!in) ip["topic"].fail("names '" + x.topic + "', which is not a topic under subscribes");
    if (!out) ip["with"].fail("names '" + x.with + "', which is not a topic under publishes");
    if (in->type != out->type)
      ip["with"].fail("is " + out->type + " but " + x.topic + " is " + in->type + ": an interposer passes one type on");
    if (in->per_vehicle || out->per_vehicle) ip.fail("an interposer's topics are its own robot's, not per_vehicle");
    m.interposes = x;
  }
  m.library_path = file.parent_path() / ("lib" + m.library + ".so");
  return m;
}

namespace {
std::string priorityName(int p) {
  switch (p) {
    case kPriorityFirst:
      return "first";
    case kPriorityEarly:
      return "early";
    case kPriorityNormal:
      return "normal";
    case kPriorityLate:
      return "late";
    case kPriorityLast:
      return "last";
    default:
      return std::to_string(p);
  }
}

void describeParams(std::ostringstream& o, const std::vector<ParamSpec>& ps) {
  if (ps.empty()) o << "  (none)\n";
  for (auto& p : ps) {
    o << "  " << p.name << " (" << paramTypeName(p.type) << ")";
    if (p.default_value)
      o << " default " << (p.default_value->s.empty() ? "\"\"" : p.default_value->s);
    else
      o << " REQUIRED";
    if (!p.unit.empty()) o << " [" << p.unit << "]";
    if (p.min || p.max)
      o << " range [" << (p.min ? msg::formatDouble(*p.min) : "-inf") << ", "
        << (p.max ? msg::formatDouble(*p.max) : "inf") << "]";
    if (!p.choices.empty()) o << " one of {" << join(p.choices) << "}";
    if (p.output) o << (*p.output == OutputKind::kFile ? " written" : " a folder written into");
    if (!p.extensions.empty()) o << " ending " << join(p.extensions, " | ");
    o << "\n";
    if (!p.doc.empty()) o << "      " << p.doc << "\n";
  }
}

void describeTopics(std::ostringstream& o, const std::vector<TopicSpec>& ts, bool subscribes) {
  if (ts.empty()) o << "  (none)\n";
  for (auto& t : ts) {
    o << "  " << t.name << " [" << t.type << "] max_size " << t.max_size << " B";
    if (t.max_size_per_vehicle) o << " + " << t.max_size_per_vehicle << " B per vehicle";
    if (subscribes) o << ", queue " << t.queue;
    if (t.history) o << ", history " << t.history;
    if (t.per_vehicle) o << ", one per vehicle";
    if (!t.switch_param.empty()) o << " (switch: " + t.switch_param + ")";
    if (t.shared) o << ", shared by the host's instances";
    o << "\n";
    if (!t.doc.empty()) o << "      " << t.doc << "\n";
  }
}
}  // namespace

std::string describeManifest(const Manifest& m) {
  std::ostringstream o;
  o << m.name << " (" << m.kind << " plugin, phase " << phaseName(m.phase) << ", priority " << priorityName(m.priority)
    << ")\n";
  if (!m.doc.empty()) o << "  " << m.doc << "\n";
  o << "  manifest: " << m.file.string() << "\n  library:  " << m.library_path.string() << "\n";
  if (!m.rate_param.empty()) o << "  rate:     parameter " << m.rate_param << " (Hz)\n";
  if (!m.runs_on.empty()) o << "  runs on:  " << m.runs_on << " (in the ticks a message arrives there)\n";
  if (m.interposes)
    o << "  interposes on " << m.interposes->topic << ": what other plugins read there comes through its "
      << m.interposes->with << "\n";
  if (!m.scenario_key.empty()) o << "  scenario key: " << m.scenario_key << ": {parameters...}\n";
  if (m.option)
    o << "  option: catsim-host " << m.option->flag << " " << m.option->param << " (adds " << m.scenario_key << ": {"
      << m.option->param << ": ...})\n";
  if (m.per_vehicle_instances) {
    std::vector<std::string> fields;
    for (auto& s : m.switches) fields.push_back(s.field);
    o << "  one instance per vehicle"
      << (fields.empty() ? ""
                         : ", for each of its fields " + join(fields, " / ") + " that is true (the field inserts it)")
      << "\n";
  }
  o << "\nparameters:\n";
  describeParams(o, m.params);
  if (m.free_params) o << "  (and any other parameter, passed to the plugin as text: free_params)\n";
  if (!m.vehicle_params.empty()) {
    o << "\nvehicle fields (each entry of the scenario's vehicles:):\n";
    describeParams(o, m.vehicle_params);
  }
  o << "\npublishes:\n";
  describeTopics(o, m.publishes, false);
  if (m.any_topics)
    o << "  (and up to " << m.any_topics << " topics chosen at run time, max_size " << m.any_max_size
      << " B each: publishes_any)\n";
  o << "\nsubscribes:\n";
  describeTopics(o, m.subscribes, true);
  if (m.subscribes_all)
    o << "  (and every channel of the scenario, queue " << m.subscribes_all << ": subscribes_all)\n";
  if (m.sub_any_topics)
    o << "  (and up to " << m.sub_any_topics << " channels of the run chosen at run time, queue " << m.sub_any_queue
      << ": subscribes_any)\n";
  return o.str();
}

fs::path coreLibrary() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&coreLibrary), &info) && info.dli_fname)
    return fs::absolute(fs::path(info.dli_fname));
  return {};
}

/// the folder libcatsim_core.so was loaded from (build/lib, or <prefix>/<libdir> once installed):
/// the host, the tools and the test fixture all link it, so they all search alike
static fs::path coreDir() {
  fs::path lib = coreLibrary();
  return lib.empty() ? fs::path(".") : lib.parent_path();
}

std::vector<fs::path> pluginSearchPath() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("CATSIM_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string part;
    while (std::getline(ss, part, ':'))
      if (!part.empty()) out.emplace_back(part);
  }
  fs::path lib = coreDir();
  out.push_back((lib.parent_path() / "plugins").lexically_normal());  // build tree: build/lib -> build/plugins
  out.push_back(lib / "catsim" / "plugins");                          // installed: <libdir>/catsim/plugins
  return out;
}

std::map<std::string, fs::path> listPlugins() {
  std::map<std::string, fs::path> out;
  for (auto& dir : pluginSearchPath()) {
    std::error_code ec;
    for (auto& e : fs::directory_iterator(dir, ec)) {
      fs::path mf = e.path() / "manifest.yaml";
      if (fs::exists(mf, ec)) out.emplace(e.path().filename().string(), mf);
    }
  }
  return out;
}

/// the manifest file a plugin name (or absolute path) names; throws Error listing the search path
static fs::path searchManifest(const std::string& name, const std::string& asked_where) {
  if (!name.empty() && name[0] == '/') {
    fs::path file = fs::is_directory(name) ? fs::path(name) / "manifest.yaml" : fs::path(name);
    if (!fs::exists(file)) throw Error(asked_where + "no plugin manifest at " + file.string());
    return file;
  }
  std::string searched;
  for (auto& dir : pluginSearchPath()) {
    fs::path mf = dir / name / "manifest.yaml";
    if (fs::exists(mf)) return mf;
    searched += (searched.empty() ? "" : ":") + dir.string();
  }
  throw Error(asked_where + "unknown plugin '" + name + "' (searched " + searched +
              "; found: " + joinKeys(listPlugins(), ", ", "none") + ")");
}

namespace {

// a plugin per vehicle asks for the same manifest a thousand times, and a scenario's index reads
// every manifest once: each file is read once, and its instances share it
struct ManifestCache {
  std::mutex m;
  std::map<std::string, std::shared_ptr<const Manifest>> by_file;
  std::map<std::pair<std::string, std::string>, std::string> found;  // (plugin path, name) -> file
};

ManifestCache& manifestCache() {
  static ManifestCache c;
  return c;
}

std::shared_ptr<const Manifest> cachedManifest(const fs::path& file) {
  auto& c = manifestCache();
  {
    std::lock_guard<std::mutex> lock(c.m);
    if (auto it = c.by_file.find(file.string()); it != c.by_file.end()) return it->second;
  }
  auto m = std::make_shared<const Manifest>(loadManifest(file));
  std::lock_guard<std::mutex> lock(c.m);
  return c.by_file.emplace(file.string(), std::move(m)).first->second;  // the first of two readers wins
}

void checkFolder(const Manifest& m, const fs::path& file, const std::string& name) {
  if (m.name != name)
    throw Error(file.string() + ": name: manifest says '" + m.name + "' but lives in folder '" + name + "'");
}

}  // namespace

ManifestRef findPlugin(const std::string& name, const std::string& asked_where) {
  auto& c = manifestCache();
  const char* env = std::getenv("CATSIM_PLUGIN_PATH");
  const std::pair<std::string, std::string> asked{env ? env : "", name};
  fs::path file;
  {
    std::lock_guard<std::mutex> lock(c.m);
    if (auto it = c.found.find(asked); it != c.found.end()) file = it->second;
  }
  if (file.empty()) file = searchManifest(name, asked_where);
  std::shared_ptr<const Manifest> m = cachedManifest(file);
  if (name[0] != '/') checkFolder(*m, file, name);
  std::lock_guard<std::mutex> lock(c.m);
  c.found.emplace(asked, file.string());
  return ManifestRef(std::move(m));
}

ManifestRef keepManifest(const fs::path& file, Manifest m) {
  auto& c = manifestCache();
  auto p = std::make_shared<const Manifest>(std::move(m));
  std::lock_guard<std::mutex> lock(c.m);
  c.by_file[file.string()] = p;  // read since: the newest text wins
  return ManifestRef(std::move(p));
}

}  // namespace catsim::core
