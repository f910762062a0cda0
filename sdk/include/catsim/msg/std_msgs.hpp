// ROS 1 std_msgs: Header, Float64, Float32, Bool, Int32, UInt32, String, ColorRGBA.
// Laid out for zero copy; field names and order follow the ROS definitions.
#pragma once

#include <catsim/msg/detail/define.hpp>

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
/// a colour, each part 0..1 (a: opacity)
struct ColorRGBA {
  float r{0}, g{0}, b{0}, a{0};
};
}  // namespace std_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(std_msgs, Header), CATSIM_F_(std_msgs, Header, seq), CATSIM_F_(std_msgs, Header, stamp),
            CATSIM_F_(std_msgs, Header, frame_id));
CATSIM_DEF_(CATSIM_T_(std_msgs, Float64), CATSIM_F_(std_msgs, Float64, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, Float32), CATSIM_F_(std_msgs, Float32, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, Bool), CATSIM_F_(std_msgs, Bool, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, Int32), CATSIM_F_(std_msgs, Int32, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, UInt32), CATSIM_F_(std_msgs, UInt32, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, String), CATSIM_F_(std_msgs, String, data));
CATSIM_DEF_(CATSIM_T_(std_msgs, ColorRGBA), CATSIM_F_(std_msgs, ColorRGBA, r), CATSIM_F_(std_msgs, ColorRGBA, g),
            CATSIM_F_(std_msgs, ColorRGBA, b), CATSIM_F_(std_msgs, ColorRGBA, a));
