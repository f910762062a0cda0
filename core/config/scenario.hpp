// Scenarios: the launch files of catsim. Resolution (args, includes, if:) and
// validation against every manifest happen here, before any library loads.
#pragma once

#include "manifest.hpp"

#include "../result.hpp"
#include "../sched/rate.hpp"

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace catsim::core {

/// every number of a scenario is checked against these before it becomes integer nanoseconds
inline constexpr double kMinStepS = 1e-6, kMaxStepS = 1.0;    ///< the base tick
inline constexpr double kMaxDurationS = 1e9;                  ///< about 31 years of sim time
inline constexpr double kMinRateHz = 1e-6, kMaxRateHz = 1e9;  ///< rates (rate_param, clock_rate)
inline constexpr double kMinClockRateHz = 0.1;                ///< /clock at least every 10 s (or every tick)

/// a topic of one instance after `~` expansion and remapping
struct ResolvedTopic {
  std::string declared;  // as the manifest wrote it
  std::string name;      // the channel name
  const TopicSpec* spec{nullptr};
  uint32_t max_size{0};  // bytes of one message, for this scenario
  bool remapped{false};  // the scenario's remap: named the channel
};

struct InstanceSpec {
  std::string name;
  ManifestRef manifest;           // shared with the plugin's other instances
  int priority{kPriorityNormal};  // the manifest's, or the scenario entry's (lower runs first in its phase)
  std::string robot;
  std::map<std::string, ParamValue> params;  // every declared parameter
  std::vector<ResolvedTopic> publishes, subscribes;
  Rate rate;
  std::string origin;    // "file:line:col" of its scenario entry
  std::string set_by;    // " (parameter x comes from name:=value on the command line)", or ""
  bool inserted{false};  // made per vehicle by a switch field, not written in the scenario
  /// channels an interposer took over: what the instance asks for by the first name it gets
  /// on the second (its ResolvedTopic says the second already)
  std::map<std::string, std::string> redirects;
  /// the same for every instance off the chains (one map for the scenario)
  std::shared_ptr<const std::map<std::string, std::string>> shared_redirects;
  size_t order{0};  // position in the scenario
  // subscribes_all: the specs made for every channel; owned by pointer so their addresses
  // survive moves (a deque's move is not noexcept, so a vector would copy the instance)
  std::vector<std::shared_ptr<TopicSpec>> all_specs;
};

// specs hold pointers into their manifests: moving must never copy
static_assert(std::is_nothrow_move_constructible_v<InstanceSpec>, "InstanceSpec must move without copying");

struct VehicleSpec {
  std::string robot;
  Node node;  // the scenario entry, for error messages
  std::string origin;
  bool topics{true};                         // its per-vehicle channels exist
  std::map<std::string, ParamValue> params;  // every field the plugins declare, validated
};

/// a scenario arg as declared: its default, doc, and the values it may take
struct ArgSpec {
  std::string default_text, doc;
  std::vector<std::string> choices;  // empty: any
  std::optional<double> min, max;    // range: [min, max] (numbers only)
  /// whether `value` is allowed, else why not (one clause)
  [[nodiscard]] Result<void> check(const std::string& value) const;
};

struct Scenario {
  std::string file;
  std::string doc;  // the root's doc: line
  int64_t step_ns{1000000};
  double clock_rate{0};  // Hz of /clock; 0: every tick
  uint64_t seed{0};
  int threads{0};                  // worker threads for parallel waves; 0: the machine's cores
  std::optional<double> duration;  // s
  std::vector<InstanceSpec> instances;
  std::vector<VehicleSpec> vehicles;
  std::map<std::string, std::string> args;   // the root's resolved args
  std::map<std::string, ArgSpec> arg_specs;  // the root's declared args
  std::vector<std::string> files;            // every scenario file read: the root and its includes
};

struct ScenarioOptions {
  std::map<std::string, std::string> overrides;  // name:=value from the command line
  /// extra top-level entries the command line gives, as parameter maps
  /// (--record F: {"record", {{"file", F}}}); relative paths in them are relative to the working directory
  std::map<std::string, std::map<std::string, std::string>> entries;
  /// non-zero (a signal): loading stops at the next entry, include or copy by throwing
  /// LoadStopped, however big the scenario
  const std::atomic<int>* stop{nullptr};
};

/// thrown by loadScenario when ScenarioOptions::stop was set while it loaded
struct LoadStopped {};

/// the most scenario files one load reads (the root and every include, counted each time it
/// is included): an include fan-out is refused when it passes this
inline constexpr size_t kMaxScenarioFiles = 1000;

/// loads, resolves and validates a scenario: catsim::Error (file:line:col) on any problem
Scenario loadScenario(const std::string& file, const ScenarioOptions& opt);
/// the same for a document made in code (doc.file names it in errors; relative paths are
/// relative to the working directory)
Scenario loadScenario(const Node& doc, const ScenarioOptions& opt);

/// what `catsim-host --describe SCENARIO` prints: the scenario's doc and every arg with its
/// default, choices or range and doc
std::string describeScenario(const Scenario& sc);

/// parses "ns:=value" arguments; returns false when `arg` is not of that form
bool parseOverride(const std::string& arg, std::map<std::string, std::string>& out);

/// checks a ROS-style topic name ("/a/b_c"); the reason when it is refused
Result<void> checkTopicName(const std::string& name);
/// checks a robot name (one ROS name segment)
Result<void> checkRobotName(const std::string& name);
/// checks a plugin instance's name (A-Z a-z 0-9 _ . - /, at most 100 characters)
Result<void> checkInstanceName(const std::string& name);
/// "~/x" -> "/<robot>/x"; throws Error (with `where`) when it cannot
std::string resolveTopic(const std::string& declared, const std::string& robot, const std::string& where);

}  // namespace catsim::core
