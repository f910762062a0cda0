// ROS 1 visualization_msgs: Marker, MarkerArray (what RViz and Foxglove draw a world from).
// Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

namespace catsim::msg {
namespace visualization_msgs {
struct Marker {
  // type
  static constexpr int32_t kCube = 1, kSphere = 2, kCylinder = 3, kLineStrip = 4, kTriangleList = 11;
  // action
  static constexpr int32_t kAdd = 0, kDelete = 2, kDeleteAll = 3;
  std_msgs::Header header;
  String<64> ns;
  int32_t id{0};
  int32_t type{0};
  int32_t action{0};
  geometry_msgs::Pose pose;
  geometry_msgs::Vector3 scale;
  std_msgs::ColorRGBA color;
  Duration lifetime;  ///< 0: forever
  bool frame_locked{false};
  Array<geometry_msgs::Point> points;
  Array<std_msgs::ColorRGBA> colors;
  String<64> text;
  String<64> mesh_resource;
  bool mesh_use_embedded_materials{false};
};
struct MarkerArray {
  Array<Marker> markers;
};
}  // namespace visualization_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(visualization_msgs, Marker), CATSIM_F_(visualization_msgs, Marker, header),
            CATSIM_F_(visualization_msgs, Marker, ns), CATSIM_F_(visualization_msgs, Marker, id),
            CATSIM_F_(visualization_msgs, Marker, type), CATSIM_F_(visualization_msgs, Marker, action),
            CATSIM_F_(visualization_msgs, Marker, pose), CATSIM_F_(visualization_msgs, Marker, scale),
            CATSIM_F_(visualization_msgs, Marker, color), CATSIM_F_(visualization_msgs, Marker, lifetime),
            CATSIM_F_(visualization_msgs, Marker, frame_locked), CATSIM_F_(visualization_msgs, Marker, points),
            CATSIM_F_(visualization_msgs, Marker, colors), CATSIM_F_(visualization_msgs, Marker, text),
            CATSIM_F_(visualization_msgs, Marker, mesh_resource),
            CATSIM_F_(visualization_msgs, Marker, mesh_use_embedded_materials));
CATSIM_DEF_(CATSIM_T_(visualization_msgs, MarkerArray), CATSIM_F_(visualization_msgs, MarkerArray, markers));
