// A test fixture for plugin authors: load a plugin in a real host, feed its
// inputs, step it, read its outputs.
//
//   catsim::testing::PluginFixture fx("stepvel", {.robot = "ego", .params = {{"constVel", "2.5"}}});
//   auto cmd = fx.output<catsim::msg::geometry_msgs::Twist>("/ego/cmd_vel");
//   fx.step(100);                        // 100 ticks of the base step
//   auto m = cmd.takeLatest();           // m->linear.x == 2.5
//
// Link `catsim::testing`. The fixture runs the host in-process with its own
// shared-memory broker, so fixtures in one process run one at a time, and
// tests using them must not run alongside another catsim host.
#pragma once

#include <catsim/channel.hpp>
#include <catsim/plugin.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace catsim::testing {

struct FixtureOptions {
  std::string robot;                          ///< the instance's robot ("" for none)
  std::map<std::string, std::string> params;  ///< parameter values, as a scenario writes them
  std::map<std::string, std::string> remap;   ///< declared topic -> channel name
  double step = 0.001;                        ///< base tick, s
  uint64_t seed = 0;                          ///< the run's seed
  std::vector<std::string> extra_plugins;     ///< more plugins to load beside it (same robot),
                                              ///< e.g. "physics_bullet" to drive real cars
  /// parameters of the extra plugins, by plugin name ({"physics_bullet", {{"world", "ring"}}})
  std::map<std::string, std::map<std::string, std::string>> extra_params;
  /// the scenario's vehicles: each a map of field to value ({"robot", "ego"}, {"X", "0"}, ...)
  std::vector<std::map<std::string, std::string>> vehicles;
};

/// One plugin (plus optional companions) in a private host. Plugins are found
/// as the installed catsim-host finds them ($CATSIM_PLUGIN_PATH, then next to
/// libcatsim_core). Throws catsim::Error with the host's one-line message
/// (naming PluginFixture("plugin") and the option at fault) when a plugin
/// cannot be found, validated, loaded or configured.
class PluginFixture {
 public:
  PluginFixture(const std::string& plugin, FixtureOptions options = {});
  ~PluginFixture();
  PluginFixture(const PluginFixture&) = delete;
  PluginFixture& operator=(const PluginFixture&) = delete;

  /// a publisher onto a topic the plugin subscribes to
  template <msg::Message T>
  sdk::Publisher<T> input(const std::string& topic) {
    return context().advertise<T>(topic);
  }
  /// a subscriber to a topic the plugin publishes (or /clock)
  template <msg::Message T>
  sdk::Subscriber<T> output(const std::string& topic) {
    return context().subscribe<T>(topic);
  }
  /// runs `ticks` ticks; throws catsim::Error when a hook fails
  void step(uint64_t ticks = 1);
  /// runs until sim time has advanced by `seconds`
  void run(double seconds);
  /// simulation time reached, ns
  [[nodiscard]] int64_t simTimeNs() const;

 private:
  sdk::Context& context();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catsim::testing
