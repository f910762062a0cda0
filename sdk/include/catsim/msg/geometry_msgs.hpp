// ROS 1 geometry_msgs: Vector3, Point, Point32, Quaternion, Pose, PoseStamped, Twist, Wrench, PoseWithCovariance,
// TwistWithCovariance, Transform, TransformStamped. Laid out for zero copy; field names and order follow the ROS
// definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/std_msgs.hpp>

namespace catsim::msg {
namespace geometry_msgs {
struct Vector3 {
  double x{0}, y{0}, z{0};
};
struct Point {
  double x{0}, y{0}, z{0};
};
struct Point32 {
  float x{0}, y{0}, z{0};
};
struct Quaternion {
  double x{0}, y{0}, z{0}, w{1};
};
struct Pose {
  Point position;
  Quaternion orientation;
};
struct PoseStamped {
  std_msgs::Header header;
  Pose pose;
};
struct Twist {
  Vector3 linear;
  Vector3 angular;
};
struct Wrench {
  Vector3 force;
  Vector3 torque;
};
struct PoseWithCovariance {
  Pose pose;
  double covariance[36]{};
};
struct TwistWithCovariance {
  Twist twist;
  double covariance[36]{};
};
/// where frame child_frame_id is in frame header.frame_id (tf)
struct Transform {
  Vector3 translation;
  Quaternion rotation;
};
struct TransformStamped {
  std_msgs::Header header;
  FrameId child_frame_id;
  Transform transform;
};
}  // namespace geometry_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(geometry_msgs, Vector3), CATSIM_F_(geometry_msgs, Vector3, x),
            CATSIM_F_(geometry_msgs, Vector3, y), CATSIM_F_(geometry_msgs, Vector3, z));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Point), CATSIM_F_(geometry_msgs, Point, x), CATSIM_F_(geometry_msgs, Point, y),
            CATSIM_F_(geometry_msgs, Point, z));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Point32), CATSIM_F_(geometry_msgs, Point32, x),
            CATSIM_F_(geometry_msgs, Point32, y), CATSIM_F_(geometry_msgs, Point32, z));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Quaternion), CATSIM_F_(geometry_msgs, Quaternion, x),
            CATSIM_F_(geometry_msgs, Quaternion, y), CATSIM_F_(geometry_msgs, Quaternion, z),
            CATSIM_F_(geometry_msgs, Quaternion, w));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Pose), CATSIM_F_(geometry_msgs, Pose, position),
            CATSIM_F_(geometry_msgs, Pose, orientation));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, PoseStamped), CATSIM_F_(geometry_msgs, PoseStamped, header),
            CATSIM_F_(geometry_msgs, PoseStamped, pose));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Twist), CATSIM_F_(geometry_msgs, Twist, linear),
            CATSIM_F_(geometry_msgs, Twist, angular));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Wrench), CATSIM_F_(geometry_msgs, Wrench, force),
            CATSIM_F_(geometry_msgs, Wrench, torque));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, PoseWithCovariance), CATSIM_F_(geometry_msgs, PoseWithCovariance, pose),
            CATSIM_F_(geometry_msgs, PoseWithCovariance, covariance));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, TwistWithCovariance), CATSIM_F_(geometry_msgs, TwistWithCovariance, twist),
            CATSIM_F_(geometry_msgs, TwistWithCovariance, covariance));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, Transform), CATSIM_F_(geometry_msgs, Transform, translation),
            CATSIM_F_(geometry_msgs, Transform, rotation));
CATSIM_DEF_(CATSIM_T_(geometry_msgs, TransformStamped), CATSIM_F_(geometry_msgs, TransformStamped, header),
            CATSIM_F_(geometry_msgs, TransformStamped, child_frame_id),
            CATSIM_F_(geometry_msgs, TransformStamped, transform));
