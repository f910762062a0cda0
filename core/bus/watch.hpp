// Watching the outside subscribers of the host's channels (tools, other processes):
// one line when one stops taking messages. The pools keep room for what such a
// subscriber can hold (limits.hpp), so the host runs on; the broker reclaims what
// a killed process held.
#pragma once

#include <memory>
#include <set>
#include <string>

namespace catsim::core {

class ToolWatch {
 public:
  /// watches every subscriber port not of `own_runtime` (the host's runtime name)
  explicit ToolWatch(std::string own_runtime);
  ~ToolWatch();
  /// reads the broker's port introspection (it refreshes once a second); prints one line
  /// once per tool and topic whose queue it finds full ("catsim-host: warning: catsim-topic
  /// (pid N) is not taking /world/state ..."), and once per tool the broker dropped for not
  /// answering (suspended, hung)
  void poll();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// "catsim_topic_1234" -> "catsim-topic (pid 1234)", "catsimx_my_controller_99" -> "my_controller
/// (pid 99)"; a name of no catsim tool as it is
std::string describeRuntime(const std::string& runtime_name);

}  // namespace catsim::core
