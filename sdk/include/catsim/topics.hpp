// The topics the host keeps for itself: simulation time, its graph, the tools' requests and
// its control. No plugin or player publishes them (the host refuses), and a bag player
// leaves them out of "all".
#pragma once

#include <string_view>

namespace catsim {

/// simulation time (rosgraph_msgs/Clock), published by the host
inline constexpr const char* kClockTopic = "/clock";
/// the host's graph (std_msgs/String holding YAML): who publishes and subscribes what
inline constexpr const char* kGraphTopic = "/catsim/graph";
/// tools' requests to the host (std_msgs/String)
inline constexpr const char* kRequestTopic = "/catsim/request";
/// what the host takes from anyone: pause, resume, step, rtf (catsim_msgs/Control)
inline constexpr const char* kControlTopic = "/catsim/control";

/// true for a topic the host publishes or takes itself: no plugin may publish it
inline bool isReservedTopic(std::string_view name) {
  return name == kClockTopic || name == kGraphTopic || name == kRequestTopic;
}

}  // namespace catsim
