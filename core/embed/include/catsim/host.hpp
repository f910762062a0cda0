// The kernel as a library: run a scenario inside your program, as catsim-host does (its main
// is argument parsing on top of this), step it, and take part in it like a plugin through the
// host's own channels (zero-copy, the channels plugins use). The Python module and the plugin
// test fixture stand on it too. Link `catsim::host`.
//
//   catsim::HostOptions o;
//   o.args = {{"r", "3.0"}};                            // name:=value, as on the command line
//   catsim::Host host("configs/paper_velocity_control.yaml", o);
//   auto vel = host.subscribe<catsim::msg::geometry_msgs::Twist>("/ego/vel");
//   while (!host.ended()) {
//     host.step();                                      // one tick
//     if (auto m = vel.takeLatest()) use(m->linear.x, host.time());
//   }
//
// Errors are catsim::Error (one line, file:line:col and the field where there is one).
#pragma once

#include <catsim/channel.hpp>
#include <catsim/error.hpp>
#include <catsim/msg/core.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace catsim {

/// how a Host runs: catsim-host's command-line options, as fields
struct HostOptions {
  /// scenario args (name:=value on the command line)
  std::map<std::string, std::string> args;
  /// extra entries of scenario keys that plugins serve, as parameter maps: `--record F` is
  /// {"record", {{"file", F}}} (a recorder beside the scenario's own)
  std::map<std::string, std::map<std::string, std::string>> keys;
  std::optional<uint64_t> seed;  ///< the scenario's seed, else 0
  std::optional<int> threads;    ///< threads for parallel waves (0: the machine's cores)
  /// every wave worth spreading is spread (else, now and then, ticks on one thread and spread
  /// are timed in turn and the faster way is kept: `--parallel always` against `auto`)
  bool always_parallel{false};
  std::optional<double> duration;  ///< s of sim time, over the scenario's
  /// pace: nullopt: as fast as possible with a duration, at real time without one (as
  /// catsim-host does); 0: as fast as possible; X: X times real time (0.001 to 1e6)
  std::optional<double> rtf;
  bool isolated{false};         ///< a private IPC world (the process must have one thread)
  bool broker{true};            ///< false: no broker, no tool can attach (a sweep's run)
  bool external_broker{false};  ///< attach to a running iox-roudi instead of embedding one
  /// the embedded broker starts with the run (else when a tool first attaches: a run nobody
  /// watches never pays for it)
  bool eager_broker{false};
  bool quiet{false};     ///< no info lines of the host or its plugins
  bool stats{false};     ///< time every plugin call (for statsReport)
  bool progress{false};  ///< a progress line on stderr (a run with a duration)
};

/// why a run ended
enum class EndReason {
  kRunning,      ///< it has not ended
  kDuration,     ///< its duration is over
  kRequested,    ///< a plugin asked (endMessage() says who and why)
  kStopped,      ///< stop() or a signal
  kPluginError,  ///< a plugin failed (failure() has its line)
};

/// one channel of the run
struct TopicInfo {
  std::string name, type;
  std::vector<std::string> publishers, subscribers;  ///< instances
};

/// A run of one scenario in this process. Not copyable; one thread drives it (step, run,
/// subscribe, advertise); stop() may be called from any thread.
class Host {
 public:
  /// loads, checks and starts a scenario file: libraries loaded, plugins configured, ready for
  /// the first tick; throws catsim::Error
  explicit Host(const std::string& scenario_file, HostOptions options = {});
  /// the same from YAML text; `name` stands for the file in errors, and relative paths are
  /// relative to the working directory
  static Host fromText(const std::string& yaml, const std::string& name, HostOptions options = {});
  ~Host();  ///< shuts the run down (shutdown()) if it was not
  Host(Host&&) noexcept;
  Host& operator=(Host&&) noexcept;
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  /// runs `ticks` ticks (fewer when the run ends); throws catsim::Error when a plugin fails
  void step(uint64_t ticks = 1);
  /// runs to the end (its duration, a plugin's request, stop()); throws when a plugin fails
  EndReason run();
  /// runs until `done()` (asked after every tick) or the end; true when `done` stopped it
  bool runUntil(const std::function<bool()>& done);
  /// the run ends after the current tick (any thread; a signal handler: stopOnSignals)
  void stop();
  /// every plugin's shutdown (outputs written), ports and broker released; once
  void shutdown();

  [[nodiscard]] int64_t timeNs() const;  ///< sim time reached
  [[nodiscard]] double time() const { return static_cast<double>(timeNs()) * 1e-9; }
  [[nodiscard]] int64_t stepNs() const;  ///< the base tick
  [[nodiscard]] uint64_t ticks() const;  ///< ticks run so far
  /// paused by /catsim/control (a tool, the viewer) or setPaused: step() then waits
  [[nodiscard]] bool paused() const;
  void setPaused(bool paused);
  [[nodiscard]] bool ended() const { return end_ != EndReason::kRunning; }
  [[nodiscard]] EndReason endReason() const { return end_; }
  /// "leader.profile: the speed profile ended": the instance that ended the run and its words
  [[nodiscard]] std::string endMessage() const;
  [[nodiscard]] std::string failure() const;
  /// the scenario's resolved args, and every channel of the run
  [[nodiscard]] std::map<std::string, std::string> args() const;
  [[nodiscard]] std::vector<TopicInfo> topics() const;
  /// what --stats prints; seconds from construction to the end of the first tick
  [[nodiscard]] std::string statsReport() const;
  [[nodiscard]] double startToFirstTick() const;

  /// a subscriber to a channel some plugin of the run publishes (or /clock); its queue keeps
  /// the newest 256 messages (4 of images and clouds)
  template <msg::Message T>
  sdk::Subscriber<T> subscribe(const std::string& topic) {
    return sdk::Subscriber<T>(api(), open(topic, msg::Traits<T>::info(), false));
  }
  /// a publisher onto a channel some plugin subscribes to; what it publishes between ticks
  /// reaches them in the next tick, as a plugin's message would
  template <msg::Message T>
  sdk::Publisher<T> advertise(const std::string& topic) {
    return sdk::Publisher<T>(api(), open(topic, msg::Traits<T>::info(), true));
  }
  sdk::RawSubscriber subscribeRaw(const std::string& topic, const msg::TypeInfo& type) {
    return sdk::RawSubscriber(api(), open(topic, type, false), &type, topic);
  }
  sdk::RawPublisher advertiseRaw(const std::string& topic, const msg::TypeInfo& type) {
    return sdk::RawPublisher(api(), open(topic, type, true), &type);
  }

  struct Impl;
  /// for the plugin fixture and catsim's own tests: a host made from a loaded scenario, and
  /// what it holds (opaque outside the kernel)
  explicit Host(std::unique_ptr<Impl> impl);
  [[nodiscard]] Impl* impl() { return impl_.get(); }

 private:
  [[nodiscard]] const catsim_host_api_t* api() const;
  void* open(const std::string& topic, const msg::TypeInfo& type, bool publish);
  void finish(int reason);
  std::unique_ptr<Impl> impl_;
  EndReason end_{EndReason::kRunning};
};

/// SIGINT and SIGTERM stop every Host of the process after its current tick (also while it
/// loads, paces or is paused); a second signal leaves at once (exit 128 + signal), still
/// removing the broker's files. catsim-host calls it; an embedding program may.
void stopOnSignals();
/// the signal that stopped the process's hosts (0: none)
int stopSignal();

/// a plugin's manifest as `catsim-host --describe NAME` prints it; throws catsim::Error
std::string describePlugin(const std::string& name);
/// a scenario's doc and args (defaults, choices, ranges); throws catsim::Error
std::string describeScenario(const std::string& file);
/// the plugins on the search path: (name, manifest file)
std::vector<std::pair<std::string, std::string>> listPlugins();

/// a command-line option a plugin's manifest offers (`option:`): `--record FILE` adds the
/// entry {file: FILE} of the scenario key `record` (HostOptions::keys)
struct PluginOption {
  std::string flag, key, param, doc, plugin;
};
/// every such option of the plugins on the search path
std::vector<PluginOption> pluginOptions();

}  // namespace catsim
