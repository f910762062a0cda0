// catsim-host: runs a scenario.
#include "host.hpp"
#include "isolate.hpp"

#include <catsim/strings.hpp>

#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace catsim;
using namespace catsim::core;

namespace {

const char* kUsage =
    "usage: catsim-host SCENARIO [name:=value ...] [options]\n"
    "       catsim-host --describe PLUGIN | --describe SCENARIO.yaml | --plugins | --help\n"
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
    "  --stats            print real-time factor, per-plugin step times and messages per topic\n"
    "  --record FILE.bag  record every topic in lock step (like record: {file: FILE.bag})\n"
    "  --quiet            no progress line, no plugin info messages\n"
    "  --roudi embedded|external\n"
    "                     run the iceoryx broker inside the host (default) or attach to iox-roudi\n"
    "  --isolated         a private IPC world (mount and user namespaces): any number of hosts\n"
    "                     run side by side; tools join with --host PID (the host prints it)\n"
    "  --no-broker        start no iceoryx broker: no tool can attach (a sweep's runs; topics\n"
    "                     declared external still get one)\n"
    "  --describe PLUGIN  print a plugin's manifest: parameters, topics\n"
    "  --describe SCENARIO.yaml  print a scenario's args: defaults, choices, ranges\n"
    "  --plugins          list the plugins on the search path\n"
    "\n"
    "plugins are searched in $CATSIM_PLUGIN_PATH (':'-separated), then next to this program\n";

void onSignal(int sig) {
  if (Host::stop_signal.exchange(sig) != 0) {
    // a second signal: the user insists (a plugin hangs in a hook): leave at once, but
    // leave no broker files behind (unlink is async-signal-safe)
    emergencyCleanup();
    _exit(128 + sig);
  }
}

int usageError(const std::string& msg) {
  std::fprintf(stderr, "catsim-host: %s\n(see catsim-host --help)\n", printable(msg).c_str());
  return 2;
}

int fail(const std::string& msg) {
  std::fprintf(stderr, "catsim-host: error: %s\n", printable(insideText(msg)).c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  // first of all: a signal from now on stops the host cleanly, however early it comes
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  HostOptions opt;
  std::string scenario_file;
  ScenarioOptions sopt;
  bool rtf_given = false;
  try {
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      auto value = [&](const char* what) -> std::string {
        if (i + 1 >= argc) throw Error(a + " needs " + what);
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      } else if (a == "--describe") {
        std::string name = value("a plugin name or a scenario file");
        // a scenario file: its args (roslaunch --ros-args); else a plugin's manifest
        bool scenario = (name.ends_with(".yaml") || name.ends_with(".yml")) && !name.ends_with("manifest.yaml");
        if (scenario) {
          try {
            std::fputs(describeScenario(loadScenario(name, {})).c_str(), stdout);
          } catch (const Error& e) {
            return fail(e.what());
          }
          return 0;
        }
        std::fputs(describeManifest(findPlugin(name, "--describe: ")).c_str(), stdout);
        return 0;
      } else if (a == "--plugins") {
        for (auto& [name, file] : listPlugins()) std::printf("%-24s %s\n", name.c_str(), file.string().c_str());
        return 0;
      } else if (a == "--duration") {
        auto d = parseDouble(value("seconds"));
        if (!d || !(*d > 0 && *d <= kMaxDurationS)) throw Error("--duration needs seconds between 0 and 1e9");
        opt.duration = *d;
      } else if (a == "--rtf") {
        std::string v = value("max or a factor");
        rtf_given = true;
        if (v != "max") {
          auto r = parseDouble(v);
          if (!r || !(*r >= kMinRtf && *r <= kMaxRtf))
            throw Error("--rtf needs 'max' or a factor from 0.001 to 1e6, got '" + v + "'");
          opt.rtf = *r;
        }
      } else if (a == "--seed") {
        auto s = parseInt(value("an integer"));
        if (!s || *s < 0) throw Error("--seed needs a non-negative integer");
        opt.seed = static_cast<uint64_t>(*s);
      } else if (a == "--threads") {
        auto t = parseInt(value("a number of threads"));
        if (!t || *t < 0 || *t > 256) throw Error("--threads needs 0 (the machine's cores) to 256");
        opt.threads = static_cast<int>(*t);
      } else if (a == "--record") {
        // shortcut for a scenario entry record: {file: FILE} (every topic, in lock step)
        std::string f = value("a bag file");
        sopt.entries["record"] = {{"file", f}};
      } else if (a == "--isolated") {
        opt.isolated = true;
      } else if (a == "--no-broker") {
        opt.no_broker = true;
      } else if (a == "--stats") {
        opt.stats = true;
      } else if (a == "--quiet" || a == "-q") {
        opt.quiet = true;
      } else if (a == "--roudi") {
        std::string v = value("embedded or external");
        if (v != "embedded" && v != "external") throw Error("--roudi takes embedded or external, got '" + v + "'");
        opt.external_broker = v == "external";
      } else if (a.rfind("--", 0) == 0) {
        return usageError("unknown option " + a);
      } else if (parseOverride(a, sopt.overrides)) {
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
  if (Host::stop_signal) return 0;
  sopt.stop = &Host::stop_signal;  // a signal while the scenario loads stops the load
  try {
    Scenario sc = loadScenario(scenario_file, sopt);
    if (Host::stop_signal) return 0;  // stopped while the scenario loaded: nothing was started
    if (opt.duration) sc.duration = opt.duration;
    if (!rtf_given && !sc.duration) opt.rtf = 1.0;  // an open-ended run tracks the wall clock
    opt.progress = !opt.quiet && sc.duration && ::isatty(STDERR_FILENO);
    Host host(std::move(sc), opt);
    host.setup();
    StopReason why = host.run();
    if (opt.stats) std::fputs(host.statsReport().c_str(), stdout);
    host.shutdown();
    std::fflush(stdout);
    if (why == StopReason::kPluginError || !host.failure().empty()) return fail(host.failure());
    return 0;
  } catch (const LoadStopped&) {
    return 0;  // a signal while the scenario loaded: nothing was started
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
