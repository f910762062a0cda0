// What the host itself publishes, in one place: the reserved topic names, and
// the /catsim/graph protocol (who publishes and subscribes what) with its
// writer (the host) and its reader (the tools).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace catsim::core {

/// simulation time (rosgraph_msgs/Clock), published by the host
inline constexpr const char* kClockTopic = "/clock";
inline constexpr const char* kClockType = "rosgraph_msgs/Clock";
/// the host's graph (std_msgs/String holding YAML), kept for late joiners
inline constexpr const char* kGraphTopic = "/catsim/graph";
inline constexpr const char* kGraphType = "std_msgs/String";
/// the most the graph may take (longer graphs are cut, marked "# (truncated)")
inline constexpr uint32_t kGraphMaxBytes = 64 * 1024;

/// true for a topic only the host may publish
bool isReservedTopic(const std::string& name);

/// one topic of the graph
struct GraphTopic {
  std::string name, type;
  uint32_t max_size{0};  ///< bytes of one message (0: unknown)
  std::vector<std::string> publishers, subscribers;
};

/// the host's graph: which instance publishes and subscribes what
struct Graph {
  int64_t host_pid{0};
  std::string scenario;
  int64_t step_ns{0};
  std::vector<GraphTopic> topics;
};

/// the graph as the text /catsim/graph carries (at most kGraphMaxBytes less the message header)
std::string writeGraph(const Graph& g, size_t max_bytes);
/// the graph from that text; nullopt when it cannot be read
std::optional<Graph> readGraph(const std::string& text);

}  // namespace catsim::core
