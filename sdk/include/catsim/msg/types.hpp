// Every ROS 1 message type the SDK knows, and lookup by ROS name: for tools,
// recorders and bridges that decode channels whose type they learn at run time.
// A plugin that uses a few types includes just their packages
// (catsim/msg/geometry_msgs.hpp, ...).
#pragma once

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/nav_msgs.hpp>
#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/sensor_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/tf2_msgs.hpp>
#include <catsim/msg/visualization_msgs.hpp>

#include <span>
#include <string_view>

namespace catsim::msg {
/// every SDK message type, for tools that decode channels by type name
inline std::span<const TypeInfo* const> allTypes() {
  static const TypeInfo* const kAll[] = {
      &Traits<std_msgs::Header>::info(),
      &Traits<std_msgs::Float64>::info(),
      &Traits<std_msgs::Float32>::info(),
      &Traits<std_msgs::Bool>::info(),
      &Traits<std_msgs::Int32>::info(),
      &Traits<std_msgs::UInt32>::info(),
      &Traits<std_msgs::String>::info(),
      &Traits<geometry_msgs::Vector3>::info(),
      &Traits<geometry_msgs::Point>::info(),
      &Traits<geometry_msgs::Point32>::info(),
      &Traits<geometry_msgs::Quaternion>::info(),
      &Traits<geometry_msgs::Pose>::info(),
      &Traits<geometry_msgs::PoseStamped>::info(),
      &Traits<geometry_msgs::Twist>::info(),
      &Traits<geometry_msgs::Wrench>::info(),
      &Traits<geometry_msgs::PoseWithCovariance>::info(),
      &Traits<geometry_msgs::TwistWithCovariance>::info(),
      &Traits<nav_msgs::Odometry>::info(),
      &Traits<nav_msgs::Path>::info(),
      &Traits<sensor_msgs::LaserScan>::info(),
      &Traits<sensor_msgs::PointField>::info(),
      &Traits<sensor_msgs::PointCloud2>::info(),
      &Traits<sensor_msgs::ChannelFloat32>::info(),
      &Traits<sensor_msgs::PointCloud>::info(),
      &Traits<sensor_msgs::Image>::info(),
      &Traits<sensor_msgs::RegionOfInterest>::info(),
      &Traits<sensor_msgs::CameraInfo>::info(),
      &Traits<rosgraph_msgs::Clock>::info(),
      &Traits<gazebo_msgs::ModelStates>::info(),
      &Traits<catsim_msgs::Control>::info(),
      &Traits<catsim_msgs::Road>::info(),
      &Traits<catsim_msgs::WorldObject>::info(),
      &Traits<catsim_msgs::Mount>::info(),
      &Traits<catsim_msgs::VehicleModel>::info(),
      &Traits<catsim_msgs::VehicleDescription>::info(),
      &Traits<catsim_msgs::WorldDescription>::info(),
      &Traits<geometry_msgs::Transform>::info(),
      &Traits<geometry_msgs::TransformStamped>::info(),
      &Traits<tf2_msgs::TFMessage>::info(),
      &Traits<std_msgs::ColorRGBA>::info(),
      &Traits<visualization_msgs::Marker>::info(),
      &Traits<visualization_msgs::MarkerArray>::info(),
  };
  return kAll;
}

/// the descriptor for a ROS type name, or nullptr
inline const TypeInfo* findType(std::string_view ros_name) {
  for (const TypeInfo* t : allTypes())
    if (ros_name == t->name) return t;
  return nullptr;
}
}  // namespace catsim::msg
