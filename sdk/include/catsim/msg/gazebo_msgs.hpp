// ROS 1 gazebo_msgs: ModelStates (every body of the world, /world/state).
// Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/geometry_msgs.hpp>

namespace catsim::msg {
namespace gazebo_msgs {
/// every body's pose and velocity in the world frame (/world/state)
struct ModelStates {
  Array<String<64>> name;
  Array<geometry_msgs::Pose> pose;
  Array<geometry_msgs::Twist> twist;
};
}  // namespace gazebo_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(gazebo_msgs, ModelStates), CATSIM_F_(gazebo_msgs, ModelStates, name),
            CATSIM_F_(gazebo_msgs, ModelStates, pose), CATSIM_F_(gazebo_msgs, ModelStates, twist));
