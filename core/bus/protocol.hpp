// What the host itself publishes, in one place: the reserved topic names, and
// the /catsim/graph protocol (who publishes and subscribes what) with its
// writer (the host) and its reader (the tools).
#pragma once

#include "bus.hpp"

#include <catsim/topics.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace catsim::core {

// the names live in the SDK (<catsim/topics.hpp>), the types and the protocol here
using catsim::isReservedTopic;  // /clock, /catsim/graph, /catsim/request
using catsim::kClockTopic;
using catsim::kControlTopic;
using catsim::kGraphTopic;
using catsim::kRequestTopic;
inline constexpr const char* kClockType = "rosgraph_msgs/Clock";
/// the host's graph (std_msgs/String holding YAML), kept for late joiners
inline constexpr const char* kGraphType = "std_msgs/String";
/// the most the graph may take (longer graphs are cut, marked "# (truncated)")
inline constexpr uint32_t kGraphMaxBytes = 64 * 1024;
/// tools ask the host here to offer a local channel to the broker ("offer TOPIC TYPE RUNTIME":
/// the tool subscribes) or to listen on it ("listen TOPIC TYPE RUNTIME": the tool publishes)
inline constexpr const char* kRequestType = "std_msgs/String";
inline constexpr uint32_t kRequestMaxBytes = 512;
/// what the host takes from anyone: pause, resume, step, rtf (catsim_msgs/Control)
inline constexpr const char* kControlType = "catsim_msgs/Control";

/// publishes one request on `requests` (a broker publisher of kRequestTopic); false when it
/// does not fit or the pool is dry
bool sendRequest(Bus::Pub& requests, const std::string& op, const std::string& topic, const std::string& type,
                 const std::string& runtime, uint32_t max_hz = 0);
/// a tool's request, read
struct Request {
  std::string op;  ///< "offer" (the asker subscribes) or "listen" (it publishes)
  std::string topic, type, runtime;
  uint32_t max_hz{0};  ///< an offer's "hz=N": at most N messages per second of wall time (0: all)
};
/// the fields of a request's text, or why it is none
Result<Request> parseRequest(const std::string& text);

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
/// the graph as writeGraph writes it, read without a YAML parser (a 2000-car graph has
/// 12 000 topic lines: yaml-cpp takes most of a second); nullopt for text written otherwise
/// (another version's host: readGraph then reads it as YAML)
std::optional<Graph> readWrittenGraph(const std::string& text);

}  // namespace catsim::core
