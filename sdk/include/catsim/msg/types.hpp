// The ROS 1 message types catsim speaks, laid out for zero copy.
//
// Field names and order follow the ROS definitions exactly, so the generic
// codec (codec.hpp) serialises them byte for byte as ROS 1 does. Strings with
// a natural bound (frame ids, encodings, field names) are inline `String<N>`;
// unbounded ROS arrays are `Array<T>` with elements after the fixed part.
#pragma once

#include <catsim/msg/core.hpp>
#include <catsim/msg/ros_definitions.hpp>

namespace catsim::msg {

/// capacity of frame ids (63 characters)
using FrameId = String<64>;

namespace std_msgs {
struct Header {
  uint32_t seq{0};
  Time stamp;
  FrameId frame_id;
};
struct Float64 {
  double data{0};
};
struct Float32 {
  float data{0};
};
struct Bool {
  bool data{false};
};
struct Int32 {
  int32_t data{0};
};
struct UInt32 {
  uint32_t data{0};
};
/// unbounded text (trailing bytes)
struct String {
  VarString data;
};
}  // namespace std_msgs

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
}  // namespace geometry_msgs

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

namespace sensor_msgs {
struct LaserScan {
  std_msgs::Header header;
  float angle_min{0}, angle_max{0}, angle_increment{0}, time_increment{0}, scan_time{0}, range_min{0}, range_max{0};
  Array<float> ranges;
  Array<float> intensities;
};
struct PointField {
  static constexpr uint8_t kInt8 = 1, kUInt8 = 2, kInt16 = 3, kUInt16 = 4, kInt32 = 5, kUInt32 = 6, kFloat32 = 7,
                           kFloat64 = 8;
  String<32> name;
  uint32_t offset{0};
  uint8_t datatype{0};
  uint32_t count{0};
};
struct PointCloud2 {
  std_msgs::Header header;
  uint32_t height{0}, width{0};
  Array<PointField> fields;
  bool is_bigendian{false};
  uint32_t point_step{0}, row_step{0};
  Array<uint8_t> data;
  bool is_dense{false};
};
struct ChannelFloat32 {
  String<32> name;
  Array<float> values;
};
struct PointCloud {
  std_msgs::Header header;
  Array<geometry_msgs::Point32> points;
  Array<ChannelFloat32> channels;
};
struct Image {
  std_msgs::Header header;
  uint32_t height{0}, width{0};
  String<32> encoding;
  uint8_t is_bigendian{0};
  uint32_t step{0};
  Array<uint8_t> data;
};
struct RegionOfInterest {
  uint32_t x_offset{0}, y_offset{0}, height{0}, width{0};
  bool do_rectify{false};
};
struct CameraInfo {
  std_msgs::Header header;
  uint32_t height{0}, width{0};
  String<32> distortion_model;
  Array<double> D;
  double K[9]{};
  double R[9]{};
  double P[12]{};
  uint32_t binning_x{0}, binning_y{0};
  RegionOfInterest roi;
};
}  // namespace sensor_msgs

namespace rosgraph_msgs {
struct Clock {
  Time clock;
};
}  // namespace rosgraph_msgs

namespace gazebo_msgs {
/// every body's pose and velocity in the world frame (/world/state)
struct ModelStates {
  Array<String<64>> name;
  Array<geometry_msgs::Pose> pose;
  Array<geometry_msgs::Twist> twist;
};
}  // namespace gazebo_msgs

}  // namespace catsim::msg

// descriptors: ROS name, MD5, definition, fields in ROS order
#define CATSIM_T_(ns, T) \
  catsim::msg::ns::T, #ns "/" #T, catsim::msg::ros_text::k##ns##_##T##Md5, catsim::msg::ros_text::k##ns##_##T##Def
#define CATSIM_DEF_(...) CATSIM_MSG_TYPE(__VA_ARGS__)
#define CATSIM_F_(ns, T, m) CATSIM_MSG_FIELD(catsim::msg::ns::T, m)

CATSIM_DEF_(CATSIM_T_(std_msgs, Header), CATSIM_F_(std_msgs, Header, seq), CATSIM_F_(std_msgs, Header, stamp),
            CATSIM_F_(std_msgs, Header, frame_id));
CATSIM_DEF_(CATSIM_T_(std_msgs, Float64), CATSIM_F_(std_msgs, Float64, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, Float32), CATSIM_F_(std_msgs, Float32, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, Bool), CATSIM_F_(std_msgs, Bool, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, Int32), CATSIM_F_(std_msgs, Int32, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, UInt32), CATSIM_F_(std_msgs, UInt32, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, String), CATSIM_F_(std_msgs, String, data));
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
CATSIM_DEF_(CATSIM_T_(nav_msgs, Odometry), CATSIM_F_(nav_msgs, Odometry, header),
            CATSIM_F_(nav_msgs, Odometry, child_frame_id), CATSIM_F_(nav_msgs, Odometry, pose),
            CATSIM_F_(nav_msgs, Odometry, twist));
CATSIM_DEF_(CATSIM_T_(nav_msgs, Path), CATSIM_F_(nav_msgs, Path, header), CATSIM_F_(nav_msgs, Path, poses));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, LaserScan), CATSIM_F_(sensor_msgs, LaserScan, header),
            CATSIM_F_(sensor_msgs, LaserScan, angle_min), CATSIM_F_(sensor_msgs, LaserScan, angle_max),
            CATSIM_F_(sensor_msgs, LaserScan, angle_increment), CATSIM_F_(sensor_msgs, LaserScan, time_increment),
            CATSIM_F_(sensor_msgs, LaserScan, scan_time), CATSIM_F_(sensor_msgs, LaserScan, range_min),
            CATSIM_F_(sensor_msgs, LaserScan, range_max), CATSIM_F_(sensor_msgs, LaserScan, ranges),
            CATSIM_F_(sensor_msgs, LaserScan, intensities));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, PointField), CATSIM_F_(sensor_msgs, PointField, name),
            CATSIM_F_(sensor_msgs, PointField, offset), CATSIM_F_(sensor_msgs, PointField, datatype),
            CATSIM_F_(sensor_msgs, PointField, count));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, PointCloud2), CATSIM_F_(sensor_msgs, PointCloud2, header),
            CATSIM_F_(sensor_msgs, PointCloud2, height), CATSIM_F_(sensor_msgs, PointCloud2, width),
            CATSIM_F_(sensor_msgs, PointCloud2, fields), CATSIM_F_(sensor_msgs, PointCloud2, is_bigendian),
            CATSIM_F_(sensor_msgs, PointCloud2, point_step), CATSIM_F_(sensor_msgs, PointCloud2, row_step),
            CATSIM_F_(sensor_msgs, PointCloud2, data), CATSIM_F_(sensor_msgs, PointCloud2, is_dense));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, ChannelFloat32), CATSIM_F_(sensor_msgs, ChannelFloat32, name),
            CATSIM_F_(sensor_msgs, ChannelFloat32, values));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, PointCloud), CATSIM_F_(sensor_msgs, PointCloud, header),
            CATSIM_F_(sensor_msgs, PointCloud, points), CATSIM_F_(sensor_msgs, PointCloud, channels));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, Image), CATSIM_F_(sensor_msgs, Image, header), CATSIM_F_(sensor_msgs, Image, height),
            CATSIM_F_(sensor_msgs, Image, width), CATSIM_F_(sensor_msgs, Image, encoding),
            CATSIM_F_(sensor_msgs, Image, is_bigendian), CATSIM_F_(sensor_msgs, Image, step),
            CATSIM_F_(sensor_msgs, Image, data));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, RegionOfInterest), CATSIM_F_(sensor_msgs, RegionOfInterest, x_offset),
            CATSIM_F_(sensor_msgs, RegionOfInterest, y_offset), CATSIM_F_(sensor_msgs, RegionOfInterest, height),
            CATSIM_F_(sensor_msgs, RegionOfInterest, width), CATSIM_F_(sensor_msgs, RegionOfInterest, do_rectify));
CATSIM_DEF_(CATSIM_T_(sensor_msgs, CameraInfo), CATSIM_F_(sensor_msgs, CameraInfo, header),
            CATSIM_F_(sensor_msgs, CameraInfo, height), CATSIM_F_(sensor_msgs, CameraInfo, width),
            CATSIM_F_(sensor_msgs, CameraInfo, distortion_model), CATSIM_F_(sensor_msgs, CameraInfo, D),
            CATSIM_F_(sensor_msgs, CameraInfo, K), CATSIM_F_(sensor_msgs, CameraInfo, R),
            CATSIM_F_(sensor_msgs, CameraInfo, P), CATSIM_F_(sensor_msgs, CameraInfo, binning_x),
            CATSIM_F_(sensor_msgs, CameraInfo, binning_y), CATSIM_F_(sensor_msgs, CameraInfo, roi));
CATSIM_DEF_(CATSIM_T_(rosgraph_msgs, Clock), CATSIM_F_(rosgraph_msgs, Clock, clock));
CATSIM_DEF_(CATSIM_T_(gazebo_msgs, ModelStates), CATSIM_F_(gazebo_msgs, ModelStates, name),
            CATSIM_F_(gazebo_msgs, ModelStates, pose), CATSIM_F_(gazebo_msgs, ModelStates, twist));

#undef CATSIM_T_
#undef CATSIM_F_
#undef CATSIM_DEF_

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
