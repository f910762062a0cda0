// ROS 1 nav_msgs: Odometry, Path.
// Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

namespace catsim::msg {
namespace nav_msgs {
struct Odometry {
  std_msgs::Header header;
  FrameId child_frame_id;
  geometry_msgs::PoseWithCovariance pose;
  geometry_msgs::TwistWithCovariance twist;
};
struct Path {
  std_msgs::Header header;
  Array<geometry_msgs::PoseStamped> poses;
};
}  // namespace nav_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(nav_msgs, Odometry), CATSIM_F_(nav_msgs, Odometry, header),
            CATSIM_F_(nav_msgs, Odometry, child_frame_id), CATSIM_F_(nav_msgs, Odometry, pose),
            CATSIM_F_(nav_msgs, Odometry, twist));
CATSIM_DEF_(CATSIM_T_(nav_msgs, Path), CATSIM_F_(nav_msgs, Path, header), CATSIM_F_(nav_msgs, Path, poses));
