// A plugin's manifest: what it is, what it takes, what it publishes.
#pragma once

#include "yaml_doc.hpp"

#include <catsim/msg/core.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <catsim/files.hpp>

namespace catsim::core {

/// kPath: a string naming a file; a relative one is resolved against the file that sets it
enum class ParamType { kBool, kInt, kDouble, kString, kPath };
const char* paramTypeName(ParamType t);

/// a typed parameter value
struct ParamValue {
  ParamType type{ParamType::kString};
  bool b{false};
  int64_t i{0};
  double d{0};
  std::string s;  // always the text form, for every type
  bool operator==(const ParamValue&) const = default;
};

struct ParamSpec {
  std::string name;
  ParamType type{ParamType::kDouble};
  std::optional<ParamValue> default_value;  // absent: required
  std::optional<double> min, max;
  std::vector<std::string> choices;
  std::string unit, doc;
  /// a path the plugin writes (output: file | folder), checked before the run; a path
  /// parameter without it is one the plugin reads
  std::optional<OutputKind> output;
  std::vector<std::string> extensions;  // a path's allowed endings (".png"), any case; empty: any
  bool operator==(const ParamSpec&) const = default;
};

enum class Phase { kPreStep = 0, kStep = 1, kPostStep = 2 };
const char* phaseName(Phase p);

/// named priorities (lower runs first within a phase); any integer within kMaxPriority too
inline constexpr int kPriorityFirst = -1000, kPriorityEarly = -100, kPriorityNormal = 0, kPriorityLate = 100,
                     kPriorityLast = 1000;
inline constexpr int64_t kMaxPriority = 1000000;
/// a priority: an integer within kMaxPriority or first, early, normal, late, last
int parsePriority(const Node& n);

struct TopicSpec {
  std::string name;  // as declared: "~/vel", "/clock"
  std::string type;  // ROS type name
  const msg::TypeInfo* info{nullptr};
  uint32_t max_size{0};              // bytes of one message in its chunk
  uint32_t max_size_per_vehicle{0};  // added to max_size for each vehicle of the scenario
  uint32_t queue{16};                // subscriber queue depth
  uint32_t history{0};               // publisher history kept for late joiners
  bool per_vehicle{false};           // one channel per scenario vehicle ("~" = the vehicle's robot)
  std::string switch_param;          // a bool parameter that turns the per-vehicle channels on
  bool shared{false};                // subscribes: one subscription for every instance of the host asking
  bool external{false};              // another process publishes it in lock step: read the broker every tick
  std::string doc;
};

struct Manifest {
  std::string name, kind, library, doc;
  Phase phase{Phase::kPreStep};
  int priority{kPriorityNormal};
  std::string rate_param;  // a parameter holding the rate in Hz, or ""
  // a subscription (as declared) whose messages run the hook: it runs only in ticks when
  // something arrived there (like a ROS callback), on top of its rate if it has one
  std::string runs_on;
  // interposes: the plugin sits on a channel: it subscribes `topic` and publishes `with`, and
  // every other instance of the scenario that subscribes `topic`'s channel reads `with`'s
  // instead (the obstacle stopper between a controller and the drive)
  struct Interpose {
    std::string topic, with;  // as declared
  };
  std::optional<Interpose> interposes;
  std::vector<ParamSpec> params;
  std::vector<ParamSpec> vehicle_params;  // the fields a scenario's vehicles may set
  uint32_t subscribes_all{0};             // > 0: subscribes to every channel of the scenario, with this queue depth
  bool parallel_shutdown{false};          // its shutdown may run on a thread of its own beside the others'
  std::string scenario_key;               // a top-level scenario key this plugin serves ("record": record: {...})
  // option: a catsim-host option that adds an entry of the scenario key (--FLAG VALUE sets
  // parameter `param` of a new instance beside the scenario's own)
  struct Option {
    std::string flag, param, doc;
  };
  std::optional<Option> option;
  // per_vehicle: one instance per scenario vehicle (its robot): for every vehicle, or for
  // each switch (a bool vehicle field) that is true, with the switch's parameters and remaps
  bool per_vehicle_instances{false};
  struct VehicleSwitch {
    std::string field;
    bool named_by_field{false};                 // the instance is <robot>.<field> (else <robot>.<plugin>)
    std::map<std::string, std::string> params;  // parameters the switch sets (text, as a scenario writes them)
    std::map<std::string, std::string> remap;   // declared topic -> channel
    bool operator==(const VehicleSwitch&) const = default;
  };
  std::vector<VehicleSwitch> switches;
  // publishes_any: may advertise topics known only at run time (a bag player), up to
  // `any_topics` channels of at most `any_max_size` bytes, each of a type the SDK knows
  uint32_t any_topics{0}, any_max_size{0};
  // subscribes_any: may subscribe at configure to up to `sub_any_topics` channels known only at
  // run time (a channel some instance of the run publishes, or /clock), each with queue
  // `sub_any_queue`: a Python controller
  uint32_t sub_any_topics{0}, sub_any_queue{16};
  // free_params: a scenario entry may set parameters the manifest does not declare; they reach
  // the plugin as strings (a Python controller's own parameters)
  bool free_params{false};
  std::vector<TopicSpec> publishes, subscribes;
  std::filesystem::path file;  // manifest.yaml
  std::filesystem::path library_path;

  [[nodiscard]] const ParamSpec* param(const std::string& n) const;
  [[nodiscard]] const ParamSpec* vehicleParam(const std::string& n) const;
};

/// a plugin's manifest as its instances hold it: one read-only copy for all of them (a
/// plugin per vehicle has a thousand instances)
class ManifestRef {
 public:
  ManifestRef() : m_(std::make_shared<const Manifest>()) {}
  explicit ManifestRef(std::shared_ptr<const Manifest> m) : m_(std::move(m)) {}
  const Manifest* operator->() const { return m_.get(); }
  const Manifest& operator*() const { return *m_; }
  operator const Manifest&() const { return *m_; }  // NOLINT: a reference to the one copy

 private:
  std::shared_ptr<const Manifest> m_;
};

/// reads and checks a manifest file
Manifest loadManifest(const std::filesystem::path& file);
/// checks a manifest already read (`root`, from `file`)
Manifest loadManifest(const Node& root, const std::filesystem::path& file);
/// the fields of a manifest a scenario's index of every plugin needs (name, scenario_key,
/// vehicle_params, per_vehicle), read into `m` and checked as loadManifest does
void parseIndexFields(const Node& root, Manifest& m);
/// reads a scalar as a parameter of `spec`, checking type, range and choices
ParamValue parseParamValue(const ParamSpec& spec, const Node& n);
/// the manifest as a user reads it (for --describe)
std::string describeManifest(const Manifest& m);

/// the file of the libcatsim_core.so this process runs (empty when it cannot be told)
std::filesystem::path coreLibrary();
/// where plugins are searched: CATSIM_PLUGIN_PATH, then next to the running host
std::vector<std::filesystem::path> pluginSearchPath();
/// finds a plugin's manifest by name or absolute path; throws Error listing the search path
ManifestRef findPlugin(const std::string& name_or_path, const std::string& asked_where);
/// every plugin on the search path (name -> manifest file), first match wins
std::map<std::string, std::filesystem::path> listPlugins();

/// `m` (just read from `file`) kept as findPlugin's copy of that file, in place of any older one
ManifestRef keepManifest(const std::filesystem::path& file, Manifest m);

}  // namespace catsim::core
