// catsim::ros2: ROS 2's names, layout and REP-2011 type hashes of catsim's types. The expected
// hashes are the ones ROS 2 (Iron, Jazzy) publishes for these types in its generated code.
#include <catsim/msg/types.hpp>
#include <catsim/ros2/types.hpp>

#include <catch2/catch.hpp>

using namespace catsim;

namespace {
const ros2::Description& of(const char* ros1_name) {
  const msg::TypeInfo* t = msg::findType(ros1_name);
  REQUIRE(t);
  return ros2::describe(*t);
}

/// the hash of a type another type refers to, from that type's description
std::string referencedHash(const ros2::Description& d, const std::string& name) {
  for (size_t i = 0; i < d.referenced.size(); ++i)
    if (d.referenced[i].name == name) {
      std::vector<ros2::TypeDescription> deeper;
      // rosidl hashes a type with its own references only; the ones here are those of Header
      // (builtin_interfaces/msg/Time) when it is Header, else none
      if (name == "std_msgs/msg/Header")
        for (auto& r : d.referenced)
          if (r.name == "builtin_interfaces/msg/Time") deeper.push_back(r);
      return ros2::typeHash(d.referenced[i], deeper);
    }
  FAIL("no referenced type " << name);
  return {};
}
}  // namespace

TEST_CASE("ros2 types: type hashes are ROS 2's (REP-2011, RIHS01) for Twist, Vector3, Point, Quaternion, Header, Time",
          "[sdk][ros2]") {
  const auto& twist = of("geometry_msgs/Twist");
  CHECK(twist.name == "geometry_msgs/msg/Twist");
  CHECK(twist.dds_name == "geometry_msgs::msg::dds_::Twist_");
  CHECK(twist.hash == "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a");
  CHECK(of("geometry_msgs/Vector3").hash == "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d");
  CHECK(of("geometry_msgs/Point").hash == "RIHS01_6963084842a9b04494d6b2941d11444708d892da2f4b09843b9c43f42a7f6881");
  CHECK(of("std_msgs/ColorRGBA").hash == "RIHS01_77a7a5b9ae477306097665106e0413ba74440245b1f3d0c6d6405fe5c7813fe8");
  CHECK(of("std_msgs/Float32").hash == "RIHS01_7170d3d8f841f7be3172ce5f4f59f3a4d7f63b0447e8b33327601ad64d83d6e2");
  const auto& header = of("std_msgs/Header");
  CHECK(header.hash == "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01");
  const auto& odom = of("nav_msgs/Odometry");
  CHECK(referencedHash(odom, "geometry_msgs/msg/Quaternion") ==
        "RIHS01_8a765f66778c8ff7c8ab94afcc590a2ed5325a1d9a076ffff38fbce36f458684");
  CHECK(referencedHash(odom, "builtin_interfaces/msg/Time") ==
        "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197");
  CHECK(referencedHash(odom, "std_msgs/msg/Header") == header.hash);
}

TEST_CASE("ros2 types: ROS 2's layout where it differs from ROS 1, every referenced type once and sorted",
          "[sdk][ros2]") {
  const auto& header = of("std_msgs/Header");
  REQUIRE(header.type.fields.size() == 2);  // no seq
  CHECK(header.type.fields[0].name == "stamp");
  CHECK(header.type.fields[0].nested == "builtin_interfaces/msg/Time");
  CHECK(header.type.fields[1].type_id == ros2::kString);
  const auto& info = of("sensor_msgs/CameraInfo");
  std::vector<std::string> names;
  for (auto& f : info.type.fields) names.push_back(f.name);
  CHECK(std::find(names.begin(), names.end(), "d") != names.end());
  CHECK(std::find(names.begin(), names.end(), "K") == names.end());
  for (auto& f : info.type.fields)
    if (f.name == "k")
      CHECK((f.type_id == ros2::kDouble + ros2::kArrayOffset && f.capacity == 9));
    else if (f.name == "d")
      CHECK(f.type_id == ros2::kDouble + ros2::kUnboundedSequenceOffset);
  const auto& clock = of("rosgraph_msgs/Clock");
  CHECK(clock.type.fields.at(0).nested == "builtin_interfaces/msg/Time");
  // every catsim type has a description whose references are sorted, unique and complete
  for (const msg::TypeInfo* t : msg::allTypes()) {
    const auto& d = ros2::describe(*t);
    INFO(d.name);
    CHECK(d.hash.size() == 7 + 64);
    for (size_t i = 1; i < d.referenced.size(); ++i) CHECK(d.referenced[i - 1].name < d.referenced[i].name);
    auto known = [&](const std::string& n) {
      for (auto& r : d.referenced)
        if (r.name == n) return true;
      return false;
    };
    for (auto* td : {&d.type})
      for (auto& f : td->fields)
        if (!f.nested.empty()) CHECK(known(f.nested));
    for (auto& r : d.referenced)
      for (auto& f : r.fields)
        if (!f.nested.empty()) CHECK(known(f.nested));
  }
}

TEST_CASE("ros2 types: ros_discovery_info's ParticipantEntitiesInfo, Gid and NodeEntitiesInfo hash as rmw_dds_common's",
          "[sdk][ros2]") {
  const auto& pei = ros2::participantEntitiesInfo();
  // the hashes rosidl generates for rmw_dds_common (Iron and later: a Gid of 16 bytes)
  CHECK(pei.hash == "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e");
  REQUIRE(pei.referenced.size() == 2);
  CHECK(ros2::typeHash(pei.referenced[0], {}) ==
        "RIHS01_ab6f21cfbb0a6dbb837161e1110c2051a2850ed9f9c53944d7115d9bcebedf71");
  CHECK(ros2::typeHash(pei.referenced[1], {pei.referenced[0]}) ==
        "RIHS01_8ffef65ee2d088c63b1e8fcd31e800ba9fc8dbe0ee15ca60d1676de5218087a7");
  CHECK(pei.dds_name == "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_");
  CHECK(ros2::participantEntitiesInfo(true).referenced[0].fields[0].capacity == 24);  // Humble's
}

TEST_CASE("ros2 types: visualization_msgs/msg/Marker has ROS 2's texture and mesh file, and ROS 2's hash",
          "[sdk][ros2]") {
  const auto& marker = of("visualization_msgs/Marker");
  std::vector<std::string> names;
  for (auto& f : marker.type.fields) names.push_back(f.name);
  CHECK(names == std::vector<std::string>{"header", "ns", "id", "type", "action", "pose", "scale", "color", "lifetime",
                                          "frame_locked", "points", "colors", "texture_resource", "texture",
                                          "uv_coordinates", "text", "mesh_resource", "mesh_file",
                                          "mesh_use_embedded_materials"});
  // the hash rosidl generates for visualization_msgs/msg/Marker (Iron, Jazzy)
  CHECK(marker.hash == "RIHS01_45b13ccf791f225962bf74e746f9644518855d783a6f42ba0cc14fde2b4f3ce0");
  CHECK(referencedHash(of("visualization_msgs/MarkerArray"), "visualization_msgs/msg/UVCoordinate") ==
        "RIHS01_f27f7ed21fe360c6066944f856b801a0c0d1e94e815b6886444b42d90b196a26");
}
