// ROS 1 tf2_msgs: TFMessage (what /tf and /tf_static carry).
// Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/geometry_msgs.hpp>

namespace catsim::msg {
namespace tf2_msgs {
struct TFMessage {
  Array<geometry_msgs::TransformStamped> transforms;
};
}  // namespace tf2_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(tf2_msgs, TFMessage), CATSIM_F_(tf2_msgs, TFMessage, transforms));
