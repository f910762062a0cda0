// catsim-host: runs a scenario. Argument parsing on the embedding face (catsim/host.hpp).
#include <catsim/abi.h>
#include <catsim/host.hpp>
#include <catsim/strings.hpp>

#include <unistd.h>

#if CATSIM_HOST_MIMALLOC
#include <mimalloc.h>
#include <sys/mman.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

using namespace catsim;

namespace {

const char* kUsage =
    "usage: catsim-host SCENARIO [name:=value ...] [options]\n"
    "       catsim-host --describe PLUGIN | --describe SCENARIO.yaml | --plugins | --version | --help\n"
    "\n"
    "Runs a scenario: loads its plugins, connects them through shared-memory\n"
    "channels and steps them in lock step on simulation time.\n"
    "\n"
    "options:\n"
    "  name:=value        set a scenario arg (like roslaunch)\n"
    "  --duration S       simulated seconds to run (default: the scenario's, else until Ctrl-C)\n"
    "  --rtf max|X        pace: as fast as possible, or X times real time\n"
    "                     (default: max with a duration, 1 without)\n"
    "  --seed N           seed for every plugin's random numbers (default: the scenario's, else 0)\n"
    "  --threads N        threads for plugins that can run at once (default: the scenario's, else\n"
    "                     the machine's cores); any N gives the same outputs\n"
    "  --parallel always  spread every wave worth it over the threads (default auto: now and then\n"
    "                     the host times ticks on one thread against spread and keeps the faster)\n"
    "  --stats            print real-time factor, per-plugin step times and messages per topic\n"
    "  --paused           start paused (resume with catsim-topic pub or the viewer's button)\n"
    "  --quiet            no progress line, no plugin info messages\n"
    "  --roudi embedded|eager|external\n"
    "                     run the iceoryx broker inside the host, started when a tool first\n"
    "                     attaches (default) or with the run (eager), or attach to iox-roudi\n"
    "  --isolated         a private IPC world (mount and user namespaces): any number of hosts\n"
    "                     run side by side; tools join with --host PID (the host prints it)\n"
    "  --no-broker        start no iceoryx broker: no tool can attach (a sweep's runs; topics\n"
    "                     declared external still get one)\n"
    "  --describe PLUGIN  print a plugin's manifest: parameters, topics\n"
    "  --describe SCENARIO.yaml  print a scenario's args: defaults, choices, ranges\n"
    "  --plugins          list the plugins on the search path\n"
    "  --version          print catsim's version and the plugin API it offers\n"
    "\n"
    "plugins are searched in $CATSIM_PLUGIN_PATH (':'-separated), then next to this program\n";

/// the usage, with the options plugins offer (--record FILE.bag)
std::string usage() {
  std::string u = kUsage;
  auto options = pluginOptions();
  if (options.empty()) return u;
  u += "\noptions of plugins (each adds a scenario entry of theirs):\n";
  for (auto& o : options) {
    std::string left = "  " + o.flag + " " + o.param;
    left.resize(std::max<size_t>(left.size() + 1, 21), ' ');
    u += left + o.doc + " [" + o.plugin + "]\n";
  }
  return u;
}

int usageError(const std::string& msg) {
  std::fprintf(stderr, "catsim-host: %s\n(see catsim-host --help)\n", printable(msg).c_str());
  return 2;
}

int fail(const std::string& msg) {
  std::fprintf(stderr, "catsim-host: error: %s\n", printable(msg).c_str());
  return 1;
}

/// "name:=value" into `args`; false when `a` is not of that form
bool override(const std::string& a, std::map<std::string, std::string>& args) {
  auto p = a.find(":=");
  if (p == std::string::npos || p == 0) return false;
  args[a.substr(0, p)] = a.substr(p + 2);
  return true;
}

#if CATSIM_HOST_MIMALLOC
/// the allocator's memory from before main (its first segment, which serves most of a set-up)
/// in 2 MiB pages too: every private anonymous mapping of 2 MiB or more is advised so
void hugePagesForEarlyMemory() {
  std::FILE* f = std::fopen("/proc/self/maps", "re");
  if (!f) return;
  char line[512];
  while (std::fgets(line, sizeof line, f)) {
    unsigned long lo = 0, hi = 0, off = 0;
    char perms[5] = {}, dev[12] = {};
    unsigned long inode = 1;
    int path_at = 0;
    if (std::sscanf(line, "%lx-%lx %4s %lx %11s %lu %n", &lo, &hi, perms, &off, dev, &inode, &path_at) < 6) continue;
    const bool named = path_at > 0 && line[path_at] != '\0' && line[path_at] != '\n';
    if (inode != 0 || named || std::string_view(perms) != "rw-p" || hi - lo < (2ul << 20)) continue;
    ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  }
  std::fclose(f);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  // first of all: a signal from now on stops the host cleanly, however early it comes
  stopOnSignals();
#if CATSIM_HOST_MIMALLOC
  // mimalloc's memory in 2 MiB pages (where the kernel grants them: transparent huge pages,
  // madvise): a 220-car ring's set-up took 4080 page faults, 532 so; its whole command 0.36 ->
  // 0.33 s, a 1000-car one's 0.59 -> 0.46 s, for 5-13 MB more resident. MIMALLOC_LARGE_OS_PAGES
  // in the environment has the last word
  if (!std::getenv("MIMALLOC_LARGE_OS_PAGES")) {
    mi_option_set_enabled(mi_option_large_os_pages, true);
    hugePagesForEarlyMemory();
  }
#endif
  HostOptions opt;
  std::string scenario_file;
  bool paused = false;
  try {
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      auto value = [&](const char* what) -> std::string {
        if (i + 1 >= argc) throw Error(a + " needs " + what);
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::fputs(usage().c_str(), stdout);
        return 0;
      } else if (a == "--version") {
        std::printf("catsim-host %s (plugin API %d.%d)\n", CATSIM_VERSION, CATSIM_API_VERSION_MAJOR,
                    CATSIM_API_VERSION_MINOR);
        return 0;
      } else if (a == "--describe") {
        std::string name = value("a plugin name or a scenario file");
        // a scenario file: its args (roslaunch --ros-args); else a plugin's manifest
        bool scenario = (name.ends_with(".yaml") || name.ends_with(".yml")) && !name.ends_with("manifest.yaml");
        try {
          std::fputs((scenario ? describeScenario(name) : describePlugin(name)).c_str(), stdout);
        } catch (const Error& e) {
          return scenario ? fail(e.what()) : usageError(e.what());
        }
        return 0;
      } else if (a == "--plugins") {
        for (auto& [name, file] : listPlugins()) std::printf("%-24s %s\n", name.c_str(), file.c_str());
        return 0;
      } else if (a == "--duration") {
        auto d = parseDouble(value("seconds"));
        if (!d || !(*d > 0 && *d <= 1e9)) throw Error("--duration needs seconds between 0 and 1e9");
        opt.duration = *d;
      } else if (a == "--rtf") {
        std::string v = value("max or a factor");
        auto r = v == "max" ? std::optional<double>(0) : parseDouble(v);
        if (!r || !(*r == 0 || (*r >= 1e-3 && *r <= 1e6)))
          throw Error("--rtf needs 'max' or a factor from 0.001 to 1e6, got '" + clip(v, 60) + "'");
        opt.rtf = *r;
      } else if (a == "--seed") {
        auto s = parseInt(value("an integer"));
        if (!s || *s < 0) throw Error("--seed needs a non-negative integer");
        opt.seed = static_cast<uint64_t>(*s);
      } else if (a == "--threads") {
        auto t = parseInt(value("a number of threads"));
        if (!t || *t < 0 || *t > 256) throw Error("--threads needs 0 (the machine's cores) to 256");
        opt.threads = static_cast<int>(*t);
      } else if (a == "--parallel") {
        std::string v = value("auto or always");
        if (v != "auto" && v != "always") throw Error("--parallel needs auto or always, got '" + clip(v, 40) + "'");
        opt.always_parallel = v == "always";
      } else if (a == "--paused") {
        paused = true;
      } else if (a == "--isolated") {
        opt.isolated = true;
      } else if (a == "--no-broker") {
        opt.broker = false;
      } else if (a == "--stats") {
        opt.stats = true;
      } else if (a == "--quiet" || a == "-q") {
        opt.quiet = true;
      } else if (a == "--roudi") {
        std::string v = value("embedded or external");
        if (v != "embedded" && v != "eager" && v != "external")
          throw Error("--roudi takes embedded, eager or external, got '" + v + "'");
        opt.external_broker = v == "external";
        opt.eager_broker = v == "eager";
      } else if (a.rfind("--", 0) == 0) {
        // an option a plugin's manifest offers (--record FILE): an entry of its scenario key
        bool known = false;
        for (auto& o : pluginOptions())
          if (o.flag == a) {
            opt.keys[o.key][o.param] = value(o.param.c_str());
            known = true;
            break;
          }
        if (!known) return usageError("unknown option " + a);
      } else if (override(a, opt.args)) {
      } else if (scenario_file.empty()) {
        scenario_file = a;
      } else {
        return usageError("unexpected argument '" + a + "' (args are name:=value)");
      }
    }
  } catch (const Error& e) {
    return usageError(e.what());
  }
  if (scenario_file.empty()) return usageError("no scenario given");
  if (stopSignal()) return 0;

  opt.progress = !opt.quiet && ::isatty(STDERR_FILENO);
  try {
    Host host(scenario_file, opt);
    if (paused) host.setPaused(true);
    std::optional<std::string> error;
    try {
      host.run();
    } catch (const Error& e) {
      error = e.what();  // a plugin failed: its figures and the others' outputs still come
    }
    if (opt.stats) std::fputs(host.statsReport().c_str(), stdout);
    std::fflush(stdout);
    try {
      host.shutdown();
    } catch (const Error& e) {
      if (!error) error = e.what();
    }
    return error ? fail(*error) : 0;
  } catch (const Error& e) {
    // a signal while the scenario loaded: nothing was started, nothing to say
    if (stopSignal() && std::string(e.what()).starts_with("stopped by a signal")) return 0;
    return fail(e.what());
  }
}
