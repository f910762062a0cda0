// ROS 1 rosgraph_msgs: Clock (simulation time, /clock).
// Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>

namespace catsim::msg {
namespace rosgraph_msgs {
struct Clock {
  Time clock;
};
}  // namespace rosgraph_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(rosgraph_msgs, Clock), CATSIM_F_(rosgraph_msgs, Clock, clock));
