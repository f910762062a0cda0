// ROS 1 sensor_msgs: LaserScan, PointField, PointCloud2, ChannelFloat32, PointCloud, Image, RegionOfInterest,
// CameraInfo. Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

namespace catsim::msg {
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
}  // namespace catsim::msg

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
