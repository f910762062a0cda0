// ROS 2's view of catsim's message types, derived from the SDK's type info alone (no per-type
// code): the names DDS and rosidl use, the field layout where ROS 2 differs from ROS 1, and the
// REP-2011 type hash (RIHS01) that Iron and later send in a participant's USER_DATA.
//
// Where ROS 2 differs from ROS 1:
//  - std_msgs/Header has no `seq` (stamp, frame_id);
//  - `time` and `duration` are builtin_interfaces/msg/Time and Duration (int32 sec, uint32 nanosec);
//  - sensor_msgs/CameraInfo names its matrices d, k, r, p (ROS 1: D, K, R, P);
//  - every string is unbounded (catsim's String<N> caps only what it stores);
//  - visualization_msgs/msg/Marker has texture_resource, texture, uv_coordinates (after colors)
//    and mesh_file (after mesh_resource): sent empty, skipped when read.
//
//   const catsim::ros2::Description& d = catsim::ros2::describe(info);
//   d.name;          // "geometry_msgs/msg/Twist"
//   d.dds_name;      // "geometry_msgs::msg::dds_::Twist_"
//   d.hash;          // "RIHS01_9c45bf16..."
#pragma once

#include <catsim/msg/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace catsim::ros2 {

/// rosidl's field type ids (type_description_interfaces/msg/FieldType)
enum TypeId : uint8_t {
  kNested = 1,
  kInt8 = 2,
  kUInt8 = 3,
  kInt16 = 4,
  kUInt16 = 5,
  kInt32 = 6,
  kUInt32 = 7,
  kInt64 = 8,
  kUInt64 = 9,
  kFloat = 10,
  kDouble = 11,
  kBoolean = 15,
  kString = 17,
  kBoundedString = 21,
  kArrayOffset = 48,              ///< T[N]: type id + 48, capacity N
  kUnboundedSequenceOffset = 144  ///< T[]: type id + 144
};

/// one field as ROS 2 declares it
struct Field {
  std::string name;
  uint8_t type_id{0};    ///< TypeId, plus an array offset for T[N] and T[]
  uint64_t capacity{0};  ///< N of T[N]
  std::string nested;    ///< the element type's ROS 2 name ("geometry_msgs/msg/Vector3") for nested ones
  /// where it comes from in catsim's chunk layout: the ROS 1 field (null for a Time's or
  /// Duration's sec and nanosec, which are the two words of catsim's time, and for a field
  /// only ROS 2 has, which goes out empty)
  const msg::Field* from{nullptr};
  uint64_t string_capacity{0};  ///< N of string<=N
};

/// one type as ROS 2 declares it
struct TypeDescription {
  std::string name;  ///< "std_msgs/msg/Header"
  std::vector<Field> fields;
};

/// everything the bridge needs of a type
struct Description {
  std::string name;      ///< "geometry_msgs/msg/Twist"
  std::string dds_name;  ///< "geometry_msgs::msg::dds_::Twist_"
  TypeDescription type;  ///< its own fields
  /// every type it uses, directly or not, sorted by name (rosidl's referenced_type_descriptions)
  std::vector<TypeDescription> referenced;
  std::string hash;  ///< "RIHS01_" + 64 hex digits
};

/// ROS 2's name of a ROS 1 type name: "geometry_msgs/Twist" -> "geometry_msgs/msg/Twist"
std::string ros2Name(const std::string& ros1_name);

/// the ROS 2 description of a catsim type (computed once a type, then kept)
const Description& describe(const msg::TypeInfo& type);

/// rmw_dds_common/msg/ParticipantEntitiesInfo, what a ROS 2 participant publishes on
/// `ros_discovery_info` so `ros2 node list` knows its nodes: a Gid (Iron and later: uint8[16],
/// the entity's DDS GUID; `legacy_gid`: Humble's char[24], the GUID then 8 zero bytes), then
/// NodeEntitiesInfo[] (string<=256 node_namespace, string<=256 node_name, Gid[] readers, Gid[]
/// writers). Its `hash` is Iron's and Jazzy's (REP-2011 covers only the 16-byte Gid)
const Description& participantEntitiesInfo(bool legacy_gid = false);

/// the canonical JSON rosidl hashes (REP-2011: default values left out, Python's separators)
std::string hashInput(const TypeDescription& type, const std::vector<TypeDescription>& referenced);

/// "RIHS01_" + the SHA-256 of hashInput, in lowercase hex
std::string typeHash(const TypeDescription& type, const std::vector<TypeDescription>& referenced);

}  // namespace catsim::ros2

namespace catsim::ros2 {

/// a catsim message (chunk layout) as ROS 2 puts it on the wire: the CDR_LE encapsulation
/// header (00 01 00 00), then XCDR1 little endian in ROS 2's layout (primitives aligned to
/// their size from the end of the header, strings as length with the NUL, then the bytes and
/// the NUL, sequences as a count then the elements)
std::string toCdr(const msg::TypeInfo& type, const void* chunk);

/// the chunk size ROS 2 bytes (encapsulation header first) need once decoded as `type`, or
/// nullopt with the reason in `err` (not CDR_LE, a field the bytes end inside, a string with no
/// NUL or longer than its field holds, a count past the end, bytes left over)
std::optional<size_t> cdrDecodedSize(const msg::TypeInfo& type, const void* bytes, size_t n,
                                     std::string* err = nullptr);

/// decodes ROS 2 bytes into `out` (chunk layout, `capacity` from cdrDecodedSize); fields ROS 2
/// lacks (Header's seq) are 0. False with `err` on malformed input
bool fromCdr(const msg::TypeInfo& type, const void* bytes, size_t n, void* out, size_t capacity,
             std::string* err = nullptr);

}  // namespace catsim::ros2
