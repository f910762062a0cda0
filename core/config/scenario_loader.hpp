// Inside the scenario loader: one Loader passes over a scenario in turn. resolve.cpp reads
// the files (args, includes, substitutions, top-level settings); expand.cpp makes the
// entries (repeat:, if:/unless:, per-vehicle instances, parameters and topics of each
// instance, keyed entries such as record:) and the vehicles; wire.cpp joins the channels and
// checks the whole; scenario.cpp runs the passes.
#pragma once

#include "scenario.hpp"
#include "wire.hpp"
#include "yaml_doc.hpp"

#include <atomic>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace catsim::core::detail {

/// an args: entry: a bare default, or {default, doc, choices, range}
ArgSpec parseArgSpec(const Node& v);

struct Loader {
  Scenario sc;
  const std::atomic<int>* stop{nullptr};
  size_t order = 0;
  size_t files = 0;                // scenario files read, counted each time one is included
  std::set<std::string> set_keys;  // top-level settings already taken
  // scalars whose text came from a command-line override, so an error about them can say so
  // (file, line, column) -> "speed:=abc on the command line"; the first note of a place
  // counts (a repeat notes the same place once per copy)
  std::map<std::tuple<std::string, int, int>, std::string> noted;
  void note(const std::string& file, int line, int col, const std::string& text) {
    noted.emplace(std::make_tuple(file, line, col), text);
  }

  [[nodiscard]] std::string noteAt(const std::string& file, int line, int col) const;
  [[nodiscard]] std::string noteFor(const Node& n) const;

  /// the one rule for paths: a relative path (one with a '/' or a '.'; a bare name such as
  /// a world's is kept) is relative to the folder of the file that names it, or to the
  /// working directory when the command line gave it (name:=value, --record)
  void resolvePath(ParamValue& v, const Node& at) const;

  // replaces $(arg x), $(env X), $(optenv X default), $(dirname), $(cwd), $(eval EXPR) and, inside
  // a repeat: entry, $(index) in every scalar; substitutions nest ($(eval $(arg n) - 1))
  void substitute(YAML::Node n, const Node& ctx, const std::map<std::string, std::string>& args, const std::string& dir,
                  const std::map<std::string, std::string>& notes = {}, std::optional<int64_t> index = {});

  std::string expand(const std::string& s, const Node& here, const Node& ctx,
                     const std::map<std::string, std::string>& args, const std::string& dir,
                     const std::map<std::string, std::string>& notes, std::optional<int64_t> index);

  // a vehicles: or plugins: list with its repeat: entries expanded (`repeat: N` makes N
  // copies of the entry, $(index) 0 to N-1 in each), then substituted
  void substituteList(const std::string& key, const Node& ctx, const std::map<std::string, std::string>& args,
                      const std::string& dir, const std::map<std::string, std::string>& notes);

  // false when the entry has an `if:` that is false or an `unless:` that is true
  static bool enabled(const Node& e);

  // given: the args the includer or the command line sets; notes: which of them come from
  // the command line (as "name:=value on the command line")
  // `text`: the document itself (made in code), else it is read from `file`
  /// a signal stops loading here
  void poll() const;

  void load(const std::string& file, const std::map<std::string, std::string>& given,
            const std::map<std::string, std::string>& given_notes, bool root, int depth, const Node* text = nullptr);

  // what the plugins on the search path offer a scenario beyond plugins:, read once
  struct PluginIndex {
    std::map<std::string, std::string> by_key;                                // top-level scenario key -> plugin
    std::map<std::string, std::vector<Manifest::VehicleSwitch>> per_vehicle;  // plugin -> the fields that insert it
    // the vehicle fields of those plugins: a switch set to false names a plugin the scenario need not list
    std::map<std::string, std::pair<ParamSpec, std::string>> switch_fields;  // field -> (spec, plugin)
  };
  static const PluginIndex& pluginIndex();
  static const std::map<std::string, std::string>& keyedPlugins() { return pluginIndex().by_key; }

  // per-vehicle plugins: a plugins: entry without a robot is the settings of every vehicle's
  // instance; vehicles whose switch field is true get one (unless an entry names their robot)
  struct Template {
    Node entry;  // as written (its marks name the scenario's line in errors)
    std::string file;
  };
  std::map<std::string, Template> templates;

  void insertPerVehicle();
  static std::string pluginForKey(const std::string& k);

  // `record: {file: run.bag}` is the instance {plugin: <the recorder>, name: record, params: {file: run.bag}}.
  // A scenario that includes another and sets the same key changes the included entry: its
  // parameters over the included ones, the instance where the included one was
  std::map<std::string, int> keyed_depth;  // instance name -> the include depth that made it
  // instance name -> where it was made (its origin), for the two-instances-one-name check
  // without a pass over every instance per instance (thousands of per-vehicle ones)
  std::unordered_map<std::string, std::string> named_at;

  void keyed(const std::string& key, const Node& entry, const std::string& file, const std::string& name, int depth);

  // a per-vehicle plugin's instance for one vehicle, inserted by a switch (or for every vehicle)
  struct Inserted {
    std::string robot, name;  // name "": <robot>.<plugin>
    const Manifest::VehicleSwitch* by;
  };

  // `at`: the entry's position when `e` was made for it (a scenario key such as record:);
  // `as`: an inserted per-vehicle instance (the entry names no robot)
  // `inherited`: the values of an included entry this one changes (parameters it does not give)
  void instance(const Node& e, const std::string& file, const Node* at = nullptr, const Inserted* as = nullptr,
                const std::map<std::string, ParamValue>* inherited = nullptr);
};

/// vehicles: every field declared by some plugin's vehicle_params, typed and in range
void finishVehicles(Scenario& sc, const Loader& l);
/// per-vehicle topics: one channel per vehicle whose topics are on
void expandVehicleTopics(Scenario& sc);

}  // namespace catsim::core::detail
